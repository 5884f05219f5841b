#include "launcher/experiment_spec.h"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include "common/io/config.h"
#include "launcher/figures/figures.h"
#include "uav_agent/planners/registry.h"

namespace skyweave {
namespace {

// Names become file names and run ids: no '/', no spaces, nothing a shell would interpret.
bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  return std::all_of(s.begin(), s.end(), [](char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
           c == '.' || c == '-';
  });
}

class Reader {
 public:
  explicit Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const YAML::Node& node, const std::string& key,
                         const std::string& what) const {
    std::string where = source_;
    if (node.IsDefined() && node.Mark().line >= 0)
      where += ":" + std::to_string(node.Mark().line + 1);
    throw ConfigError("experiment error: " + where + ": " + key + ": " + what);
  }

  void only_keys(const YAML::Node& map, const std::string& prefix,
                 const std::set<std::string>& allowed) const {
    for (const auto& kv : map) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.contains(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(kv.first, prefix + key, "unknown key (allowed: " + list + ")");
      }
    }
  }

  std::string string(const YAML::Node& node, const std::string& key) const {
    if (!node.IsScalar()) fail(node, key, "must be a string");
    return node.as<std::string>();
  }

  int integer(const YAML::Node& node, const std::string& key, int min) const {
    int v = 0;
    if (!node.IsScalar() || !YAML::convert<int>::decode(node, v)) {
      fail(node, key, "must be an integer (allowed: >= " + std::to_string(min) + ")");
    }
    if (v < min) {
      fail(node, key,
           std::to_string(v) + " is out of range (allowed: >= " + std::to_string(min) + ")");
    }
    return v;
  }

  std::vector<std::string> sets(const YAML::Node& node, const std::string& key) const {
    if (!node.IsSequence()) fail(node, key, "must be a list of KEY=VALUE");
    std::vector<std::string> out;
    for (std::size_t i = 0; i < node.size(); ++i) {
      const std::string item_key = key + "[" + std::to_string(i) + "]";
      const std::string s = string(node[i], item_key);
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0)
        fail(node[i], item_key, "'" + s + "' is not KEY=VALUE");
      out.push_back(s);
    }
    return out;
  }

 private:
  std::string source_;
};

// One `grid` key: the config key and each value as --set would take it, with its name part.
struct GridAxis {
  std::string key;
  std::vector<std::pair<std::string, std::string>> values;  // (YAML text, name part)
};

// A value as a variant-name part: [1500, 1500] -> 1500_1500; what a name may not hold is dropped.
std::string name_part(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == ',' || c == ' ') {
      if (!out.empty() && out.back() != '_') out += '_';
    } else if (valid_name(std::string(1, c))) {
      out += c;
    }
  }
  return out;
}

std::vector<GridAxis> read_grid(const Reader& r, const YAML::Node& g, const std::string& name) {
  if (!g.IsMap() || g.size() == 0) r.fail(g, name, "must be a map of KEY: [values, ...]");
  std::vector<GridAxis> axes;
  for (const auto& kv : g) {
    GridAxis axis;
    axis.key = kv.first.as<std::string>();
    const std::string key = name + "." + axis.key;
    if (!kv.second.IsSequence() || kv.second.size() == 0) {
      r.fail(kv.second, key, "must be a non-empty list of values");
    }
    for (const auto& value : kv.second) {
      YAML::Emitter e;
      e << YAML::Flow << value;
      const std::string text = e.c_str();
      if (name_part(text).empty()) r.fail(value, key, "'" + text + "' cannot name a variant");
      axis.values.push_back({text, name_part(text)});
    }
    axes.push_back(std::move(axis));
  }
  return axes;
}

// Every variant times every combination of the grid, the first key varying slowest: the name
// VARIANT-V1-V2-..., the sets the variant's then KEY=V for each key.
std::vector<ExperimentVariant> crossed(const std::vector<ExperimentVariant>& variants,
                                       const std::vector<GridAxis>& axes) {
  std::vector<ExperimentVariant> out = variants;
  for (const GridAxis& axis : axes) {
    std::vector<ExperimentVariant> next;
    for (const ExperimentVariant& v : out) {
      for (const auto& [text, part] : axis.values) {
        ExperimentVariant c = v;
        c.name += "-" + part;
        c.sets.push_back(axis.key + "=" + text);
        next.push_back(std::move(c));
      }
    }
    out = std::move(next);
  }
  return out;
}

}  // namespace

ExperimentSpec parse_experiment(const std::string& yaml_text, const std::string& source,
                                const std::string& name, const std::filesystem::path& base_dir) {
  const Reader r(source);
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw ConfigError("experiment error: " + source + ":" + std::to_string(e.mark.line + 1) +
                      ": not YAML: " + e.msg);
  }
  if (!root.IsMap()) r.fail(root, "(top level)", "must be a map of keys");
  ExperimentSpec spec;
  spec.name = name;
  spec.source = source;
  if (!valid_name(name)) {
    r.fail(root, "(file name)", "'" + name + "' must be letters, digits, '_', '.' or '-'");
  }
  r.only_keys(root, "",
              {"description", "config", "set", "episodes", "eval_every", "eval_episodes", "seeds",
               "quick", "runs", "figures", "grid", "jobs"});
  if (!root["description"]) r.fail(root, "description", "missing (a one-line description)");
  spec.description = r.string(root["description"], "description");
  if (spec.description.empty() || spec.description.find('\n') != std::string::npos) {
    r.fail(root["description"], "description", "must be one non-empty line");
  }
  if (root["config"]) {
    const std::filesystem::path p = r.string(root["config"], "config");
    spec.config = (p.is_absolute() ? p : (base_dir / p).lexically_normal()).string();
  }
  if (root["set"]) spec.sets = r.sets(root["set"], "set");
  if (!root["episodes"]) r.fail(root, "episodes", "missing (training episodes per run)");
  spec.episodes = r.integer(root["episodes"], "episodes", 1);
  if (root["eval_every"]) spec.eval_every = r.integer(root["eval_every"], "eval_every", 0);
  if (root["eval_episodes"])
    spec.eval_episodes = r.integer(root["eval_episodes"], "eval_episodes", 1);
  if (root["seeds"]) spec.seeds = r.integer(root["seeds"], "seeds", 1);
  if (root["jobs"]) spec.jobs = r.integer(root["jobs"], "jobs", 1);

  if (const YAML::Node q = root["quick"]) {
    if (!q.IsMap()) r.fail(q, "quick", "must be a map");
    r.only_keys(q, "quick.", {"episodes", "seeds", "eval_every", "eval_episodes", "set", "grid"});
    if (q["episodes"]) spec.quick.episodes = r.integer(q["episodes"], "quick.episodes", 1);
    if (q["seeds"]) spec.quick.seeds = r.integer(q["seeds"], "quick.seeds", 1);
    if (q["eval_every"]) spec.quick.eval_every = r.integer(q["eval_every"], "quick.eval_every", 0);
    if (q["eval_episodes"]) {
      spec.quick.eval_episodes = r.integer(q["eval_episodes"], "quick.eval_episodes", 1);
    }
    if (q["set"]) spec.quick.sets = r.sets(q["set"], "quick.set");
  }

  if (const YAML::Node f = root["figures"]) {
    if (!f.IsSequence()) r.fail(f, "figures", "must be a list of figure names");
    for (std::size_t i = 0; i < f.size(); ++i) {
      const std::string key = "figures[" + std::to_string(i) + "]";
      const std::string figure = r.string(f[i], key);
      const auto& known = figure_names();
      if (std::find(known.begin(), known.end(), figure) == known.end()) {
        std::string list;
        for (const auto& k : known) list += (list.empty() ? "" : ", ") + k;
        r.fail(f[i], key, "unknown figure '" + figure + "' (allowed: " + list + ")");
      }
      spec.figures.push_back(figure);
    }
  }

  const YAML::Node runs = root["runs"];
  if (!runs) r.fail(root, "runs", "missing (a list of variants, each with a name)");
  if (!runs.IsSequence() || runs.size() == 0) r.fail(runs, "runs", "must be a non-empty list");
  std::set<std::string> names;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    const YAML::Node v = runs[i];
    const std::string key = "runs[" + std::to_string(i) + "]";
    if (!v.IsMap()) r.fail(v, key, "must be a map with a name");
    r.only_keys(v, key + ".", {"name", "command", "algo", "policy", "episodes", "set"});
    if (!v["name"]) r.fail(v, key + ".name", "missing");
    ExperimentVariant variant;
    variant.name = r.string(v["name"], key + ".name");
    if (!valid_name(variant.name)) {
      r.fail(v["name"], key + ".name",
             "'" + variant.name + "' must be letters, digits, '_', '.' or '-'");
    }
    if (!names.insert(variant.name).second) {
      r.fail(v["name"], key + ".name", "'" + variant.name + "' is used by an earlier run");
    }
    if (v["command"]) {
      const std::string c = r.string(v["command"], key + ".command");
      if (c == "swarm") {
        variant.command = RunCommand::kSwarm;
      } else if (c != "sim") {
        r.fail(v["command"], key + ".command", "unknown command '" + c + "' (allowed: sim, swarm)");
      }
    }
    if (v["episodes"]) variant.episodes = r.integer(v["episodes"], key + ".episodes", 1);
    if (v["algo"]) variant.algo = r.string(v["algo"], key + ".algo");
    if (v["policy"]) {
      variant.policy = r.string(v["policy"], key + ".policy");
      const auto names = scripted_policy_names();
      if (std::find(names.begin(), names.end(), *variant.policy) == names.end()) {
        std::string list;
        for (const auto& n : names) list += (list.empty() ? "" : ", ") + n;
        r.fail(v["policy"], key + ".policy",
               "unknown policy '" + *variant.policy + "' (allowed: " + list + ")");
      }
    }
    if (v["set"]) variant.sets = r.sets(v["set"], key + ".set");
    spec.variants.push_back(std::move(variant));
  }
  // The runs as written, crossed with the grid (and, for --quick, with quick's grid instead).
  const std::vector<ExperimentVariant> entries = spec.variants;
  auto grid = [&](const YAML::Node& g, const std::string& key) {
    std::vector<ExperimentVariant> out = crossed(entries, read_grid(r, g, key));
    std::set<std::string> crossed_names;
    for (const auto& v : out) {
      if (!crossed_names.insert(v.name).second) {
        r.fail(g, key, "two combinations give the variant name '" + v.name + "'");
      }
    }
    return out;
  };
  if (const YAML::Node g = root["grid"]) spec.variants = grid(g, "grid");
  if (root["quick"] && root["quick"]["grid"]) {
    spec.quick.variants = grid(root["quick"]["grid"], "quick.grid");
  }
  return spec;
}

ExperimentSpec load_experiment(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw ConfigError("experiment error: " + file.string() + ": cannot read the file");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_experiment(text.str(), file.string(), file.stem().string(), file.parent_path());
}

std::vector<ExperimentSpec> load_experiments(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) {
    throw ConfigError("experiment error: " + dir.string() + ": not a folder of experiments");
  }
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(dir)) {
    if (entry.is_regular_file() && entry.path().extension() == ".yaml") {
      files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  std::vector<ExperimentSpec> out;
  for (const auto& f : files) out.push_back(load_experiment(f));
  return out;
}

const std::vector<ExperimentVariant>& variants_of(const ExperimentSpec& spec, bool quick) {
  return quick && spec.quick.variants ? *spec.quick.variants : spec.variants;
}

std::vector<ExperimentRun> expand(const ExperimentSpec& spec, const ExpandOptions& options,
                                  const std::filesystem::path& out) {
  const ExperimentQuick none;
  const ExperimentQuick& q = options.quick ? spec.quick : none;
  const int seeds = options.seeds.value_or(q.seeds.value_or(spec.seeds));
  std::vector<ExperimentRun> runs;
  for (int seed = 1; seed <= seeds; ++seed) {
    for (const ExperimentVariant& v : variants_of(spec, options.quick)) {
      ExperimentRun run;
      run.id = v.name + "-s" + std::to_string(seed);
      run.variant = v.name;
      run.command = v.command;
      run.seed = static_cast<std::uint64_t>(seed);
      run.config = spec.config;
      run.sets = spec.sets;
      run.sets.insert(run.sets.end(), q.sets.begin(), q.sets.end());
      run.sets.insert(run.sets.end(), v.sets.begin(), v.sets.end());
      run.algo = v.algo;
      run.policy = v.policy;
      run.episodes = q.episodes.value_or(v.episodes.value_or(spec.episodes));
      run.eval_every = q.eval_every ? q.eval_every : spec.eval_every;
      run.eval_episodes = q.eval_episodes ? q.eval_episodes : spec.eval_episodes;
      run.out = out / spec.name / run.id;
      runs.push_back(std::move(run));
    }
  }
  return runs;
}

const char* command_name(RunCommand c) { return c == RunCommand::kSwarm ? "swarm" : "sim"; }

std::vector<std::string> run_arguments(const ExperimentRun& run) {
  std::vector<std::string> a{command_name(run.command)};
  if (!run.config.empty()) a.insert(a.end(), {"--config", run.config});
  for (const auto& s : run.sets) a.insert(a.end(), {"--set", s});
  if (run.algo) a.insert(a.end(), {"--algo", *run.algo});
  if (run.policy) a.insert(a.end(), {"--policy", *run.policy});
  a.insert(a.end(), {"--episodes", std::to_string(run.episodes)});
  if (run.eval_every) a.insert(a.end(), {"--eval-every", std::to_string(*run.eval_every)});
  if (run.eval_episodes) a.insert(a.end(), {"--eval-episodes", std::to_string(*run.eval_episodes)});
  a.insert(a.end(), {"--seed", std::to_string(run.seed), "--out", run.out.string()});
  return a;
}

std::string shell_command(const std::string& program, const std::vector<std::string>& args) {
  auto quote = [](const std::string& s) {
    const bool plain = !s.empty() && std::all_of(s.begin(), s.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) ||
             std::string_view("_-.,/=:+@%").find(c) != std::string_view::npos;
    });
    if (plain) return s;
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
  };
  std::string line = quote(program);
  for (const auto& a : args) line += " " + quote(a);
  return line;
}

}  // namespace skyweave
