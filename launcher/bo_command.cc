#include "launcher/bo_command.h"

#include <CLI/CLI.hpp>
#include <cmath>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>

#include "common/bo/ei_maximizer.h"
#include "common/bo/expected_improvement.h"
#include "common/bo/gp.h"
#include "common/util/rng.h"

namespace skyweave {
namespace {

using nlohmann::json;

std::invalid_argument bad(const std::string& file, const std::string& what) {
  return std::invalid_argument("bo data error: " + file + ": " + what);
}

bo::Points read_points(const json& j, const std::string& key, const std::string& file) {
  if (!j.contains(key) || !j[key].is_array()) throw bad(file, key + ": missing or not a list");
  bo::Points p(static_cast<Eigen::Index>(j[key].size()), 2);
  for (std::size_t i = 0; i < j[key].size(); ++i) {
    const json& row = j[key][i];
    if (!row.is_array() || row.size() != 2 || !row[0].is_number() || !row[1].is_number()) {
      throw bad(file, key + "[" + std::to_string(i) + "]: not an [x, y] pair of numbers");
    }
    p(static_cast<Eigen::Index>(i), 0) = row[0].get<double>();
    p(static_cast<Eigen::Index>(i), 1) = row[1].get<double>();
    if (!std::isfinite(p(i, 0)) || !std::isfinite(p(i, 1))) {
      throw bad(file, key + "[" + std::to_string(i) + "]: not finite");
    }
  }
  return p;
}

double read_positive(const json& j, const std::string& key, double fallback,
                     const std::string& file) {
  if (!j.contains(key)) return fallback;
  if (!j[key].is_number() || !(j[key].get<double>() > 0))
    throw bad(file, key + ": must be a number > 0");
  return j[key].get<double>();
}

struct Data {
  bo::GaussianProcess gp;
  bo::Points query;
};

Data load(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw bad(file, "cannot read file");
  json j;
  try {
    j = json::parse(in);
  } catch (const json::parse_error& e) {
    throw bad(file, std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) throw bad(file, "the top level is not an object");
  for (const auto& [key, value] : j.items()) {
    if (key != "X" && key != "y" && key != "noise" && key != "length_scale" && key != "query") {
      throw bad(file, key + ": unknown key (allowed: X, y, noise, length_scale, query)");
    }
  }
  const bo::Points x = read_points(j, "X", file);
  if (!j.contains("y") || !j["y"].is_array() ||
      j["y"].size() != static_cast<std::size_t>(x.rows())) {
    throw bad(file, "y: missing or not a list of " + std::to_string(x.rows()) + " numbers");
  }
  Eigen::VectorXd y(x.rows());
  for (Eigen::Index i = 0; i < x.rows(); ++i) {
    const json& v = j["y"][static_cast<std::size_t>(i)];
    if (!v.is_number() || !std::isfinite(v.get<double>())) {
      throw bad(file, "y[" + std::to_string(i) + "]: not a finite number");
    }
    y[i] = v.get<double>();
  }
  bo::GpParams params;
  params.noise = read_positive(j, "noise", params.noise, file);
  params.length_scale = read_positive(j, "length_scale", params.length_scale, file);
  Data d{bo::GaussianProcess(params, x, y),
         j.contains("query") ? read_points(j, "query", file) : bo::Points(0, 2)};
  return d;
}

}  // namespace

void bo_eval(const std::string& file) {
  const Data d = load(file);
  json mean = json::array(), var = json::array(), ei = json::array();
  for (Eigen::Index i = 0; i < d.query.rows(); ++i) {
    const Eigen::Vector2d q = d.query.row(i).transpose();
    const bo::Prediction p = d.gp.predict(q);
    mean.push_back(p.mean);
    var.push_back(p.var);
    ei.push_back(bo::expected_improvement(p.mean, p.var, d.gp.best_y()));
  }
  std::cout << json{{"mean", mean}, {"var", var}, {"ei", ei}}.dump() << std::endl;
}

void bo_next(const std::string& file, const std::string& center, double radius) {
  const Data d = load(file);
  double cx = 0, cy = 0;
  char comma = 0;
  std::istringstream c(center);
  if (!(c >> cx >> comma >> cy) || comma != ',' || !std::isfinite(cx) || !std::isfinite(cy)) {
    throw std::invalid_argument("--center: '" + center + "' is not X,Y");
  }
  if (!(radius > 0)) throw std::invalid_argument("--radius: must be > 0");
  const bo::Box area;  // normalized service area [-1, 1]^2
  const bo::Disk disk{Eigen::Vector2d(cx, cy), radius};
  if (!area.contains(disk.centre)) throw std::invalid_argument("--center: outside [-1, 1]^2");
  Rng rng(1);  // the random starts: fixed, so the answer is repeatable
  const bo::Maximum m = bo::maximize_ei(d.gp, disk, area, bo::EiMaximizerSettings{}, rng);
  std::cout << json{{"point", {m.point.x(), m.point.y()}}, {"ei", m.value}}.dump() << std::endl;
}

void add_bo(CLI::App& app, Commands& commands) {
  struct Args {
    std::string data, center;
    double radius = 0.0;
  };
  auto a = std::make_shared<Args>();
  CLI::App* bo = app.add_subcommand("bo", "Gaussian-process and expected-improvement tools");
  bo->require_subcommand(1);
  CLI::App* eval = bo->add_subcommand("eval", "posterior mean, variance and EI at query points");
  eval->add_option("--data", a->data, "JSON {X, y, noise, length_scale, query}")->required();
  commands.add(eval, [a] {
    bo_eval(a->data);
    return 0;
  });
  CLI::App* next = bo->add_subcommand("next", "the EI-maximizing point in a disk");
  next->add_option("--data", a->data, "JSON {X, y, noise, length_scale}")->required();
  next->add_option("--center", a->center, "disk centre X,Y (normalized)")->required();
  // Required: the variable's initial value is no default to show.
  next->add_option("--radius", a->radius, "disk radius (normalized)")->required()->default_str("");
  commands.add(next, [a] {
    bo_next(a->data, a->center, a->radius);
    return 0;
  });
}

}  // namespace skyweave
