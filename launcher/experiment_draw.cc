#include "launcher/experiment_draw.h"

#include <fmt/format.h>

#include <algorithm>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <iostream>

#include "launcher/experiment_runner.h"
#include "launcher/figures/figures.h"
#include "launcher/python.h"

namespace skyweave {
namespace {

void write_text(const std::filesystem::path& file, const std::string& text) {
  const std::filesystem::path tmp = file.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + tmp.string());
  }
  std::filesystem::rename(tmp, file);
}

}  // namespace

std::string draw_script() {
  const char* overridden = std::getenv("SKYWEAVE_DRAW_SCRIPT");
  return overridden && *overridden ? overridden : SKYWEAVE_DRAW_SCRIPT;
}

int draw_experiment(const ExperimentSpec& spec, const std::vector<ExperimentRun>& runs,
                    const std::filesystem::path& out, const DrawOptions& options) {
  if (spec.figures.empty()) return 0;
  const std::filesystem::path root = out / spec.name;
  FigureInput in;
  in.experiment = spec.name;
  // The run list's variants (the quick version's may differ from the file's), in its order.
  for (const ExperimentRun& run : runs) {
    if (std::find(in.variants.begin(), in.variants.end(), run.variant) == in.variants.end()) {
      in.variants.push_back(run.variant);
    }
  }
  in.tables = root / "tables";
  for (const ExperimentRun& run : runs) {
    const RunState state = run_state(run.out, run.episodes);
    if (state == RunState::kFinished) {
      in.runs.push_back({run.variant, run.seed, run.out});
    } else if (state == RunState::kPartial || state == RunState::kRunning) {
      // Its files end where it stopped (or where it is now): drawing them would mix lengths.
      std::cerr << fmt::format("skyweave experiment draw {}: {}: left out\n", spec.name,
                               run_state_text(run.out));
    }
  }
  std::cerr << fmt::format("skyweave experiment draw {}: {} of {} runs finished\n", spec.name,
                           in.runs.size(), runs.size());
  if (in.runs.empty()) return 0;
  std::filesystem::create_directories(in.tables);

  std::vector<std::string> report = {
      "# " + spec.name,
      "",
      spec.description,
      "",
      fmt::format("Drawn from {} of {} runs ({} seeds x {} variants planned). Intervals: 95 % "
                  "Student t over seeds.",
                  in.runs.size(), runs.size(), runs.size() / in.variants.size(),
                  in.variants.size()),
      ""};
  std::vector<ComparisonResult> claims;
  int status = 0;
  for (const std::string& figure : spec.figures) {
    report.push_back("## " + figure);
    report.push_back("");
    try {
      FigureOutput f = analyse_figure(figure, in);
      report.push_back(fmt::format("![{0}](figures/{0}.png)", figure));
      report.push_back("");
      std::string tables;
      for (const auto& t : f.tables) tables += (tables.empty() ? "" : ", ") + ("tables/" + t);
      report.push_back("Tables: " + tables + ".");
      for (const auto& n : f.notes) report.push_back(n);
      report.push_back("");
      claims.insert(claims.end(), f.claims.begin(), f.claims.end());
    } catch (const std::exception& e) {
      std::cerr << "skyweave experiment draw " << spec.name << ": " << figure << ": " << e.what()
                << "\n";
      report.push_back("Not drawn: " + std::string(e.what()));
      report.push_back("");
      status = 1;
    }
  }
  if (!claims.empty()) {
    write_claims(claims, (in.tables / "claims.csv").string());
    report.push_back("## Claims");
    report.push_back("");
    for (const auto& line : claims_markdown(claims)) report.push_back(line);
  }
  std::string text;
  for (const auto& line : report) text += line + "\n";
  write_text(root / "report.md", text);

  if (!options.pictures) return status;
  std::vector<std::string> args = {draw_script(), root.string()};
  args.insert(args.end(), spec.figures.begin(), spec.figures.end());
  const int drawn = run_python("skyweave experiment draw", args);
  return drawn != 0 ? 1 : status;
}

}  // namespace skyweave
