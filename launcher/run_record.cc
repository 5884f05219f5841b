#include "launcher/run_record.h"

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <thread>
#include <vector>

#include "common/version/version.h"

namespace skyweave {
namespace {

// The launcher's arguments after the program name, as the kernel holds them: every command
// records them without each one passing argv down.
std::vector<std::string> command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::vector<std::string> args;
  for (std::string arg; std::getline(in, arg, '\0');) args.push_back(arg);
  if (!args.empty()) args.erase(args.begin());
  return args;
}

nlohmann::ordered_json text_or_null(const std::string& text) {
  return text.empty() ? nlohmann::ordered_json(nullptr) : nlohmann::ordered_json(text);
}

nlohmann::ordered_json build_json() {
  const BuildInfo& b = build_info();
  return {{"version", std::string(b.version)},
          {"commit", std::string(b.commit)},
          {"compiler", std::string(b.compiler)},
          {"build_type", std::string(b.build_type)},
          {"march", text_or_null(std::string(b.march))},
          {"march_native", text_or_null(std::string(b.march_native))},
          {"cxx_flags", std::string(b.cxx_flags)}};
}

// How this invocation ran: everything of the record but the episodes.
nlohmann::ordered_json invocation_json(const Config& config, const RunRecord& r) {
  nlohmann::ordered_json j;
  j["command"] = r.command;
  j["args"] = command_line();
  j["run_id"] = r.run_id;
  j["algo"] = algo_name(config.learn.algo);
  j["policy"] = config.learn.algo == Algo::kNone ? text_or_null(r.policy) : nullptr;
  if (r.dds) {
    const char* env_profiles = std::getenv("FASTRTPS_DEFAULT_PROFILES_FILE");
    const std::string& profile = r.dds->profile_file;
    j["dds"] = {{"domain", r.dds->domain},
                {"discovery", r.dds->discovery},
                {"transport", config.dds.transport},
                {"discovery_server", text_or_null(config.dds.discovery_server)},
                {"profile_file",
                 text_or_null(profile.empty() ? "" : std::filesystem::absolute(profile).string())},
                {"profiles_env", text_or_null(env_profiles ? env_profiles : "")},
                {"security_dir", text_or_null(config.dds.security_dir)}};
  } else {
    j["dds"] = nullptr;
  }
  j["build"] = build_json();
  j["host"] = {{"cpu", cpu_model()}, {"cores", std::thread::hardware_concurrency()}};
  return j;
}

}  // namespace

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("model name", 0) != 0) continue;
    const auto colon = line.find(':');
    if (colon == std::string::npos) continue;
    const auto start = line.find_first_not_of(" \t", colon + 1);
    if (start != std::string::npos) return line.substr(start);
  }
  return "unknown";
}

nlohmann::ordered_json run_record_json(const Config& config, const RunRecord& record) {
  nlohmann::ordered_json j;
  j["episodes"] = record.episodes;
  j.update(invocation_json(config, record));
  return j;
}

void write_run_file(const RunDirectory& run, const Config& config, const RunRecord& record) {
  run.write_file("run.json", run_record_json(config, record).dump(2) + "\n");
}

void record_resume(const RunDirectory& run, const Config& config, const RunRecord& record,
                   int train_episodes) {
  nlohmann::ordered_json j;
  {
    std::ifstream in(run.path() / "run.json");
    // --resume read it already unless --episodes was given; a file it cannot parse is replaced.
    j = nlohmann::ordered_json::parse(in, nullptr, /*allow_exceptions=*/false);
  }
  if (!j.is_object()) j = nlohmann::ordered_json::object();
  j["episodes"] = record.episodes;
  nlohmann::ordered_json resume = invocation_json(config, record);
  resume["from_episode"] = train_episodes;
  j["resumed"].push_back(std::move(resume));
  run.write_file("run.json", j.dump(2) + "\n");
}

void record_run(const RunDirectory& run, const Config& config, const RunRecord& record,
                std::optional<int> resumed_from) {
  if (resumed_from) {
    record_resume(run, config, record, *resumed_from);
  } else {
    write_run_file(run, config, record);
  }
}

}  // namespace skyweave
