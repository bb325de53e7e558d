#include "tests/test_support.h"

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "engine/input_error.h"
#include "engine/spawn.h"
#include "models/builtin_models.h"
#include "pipelines/builtin_pipelines.h"
#include "sensors/builtin_sensors.h"
#include "tests/sensors/laser_range_finder.h"

namespace vtr::test {

const Extensions& extensions() {
  static const Extensions all = [] {
    Extensions e;
    register_builtin_models(e);
    register_builtin_sensors(e);
    register_builtin_pipelines(e);
    register_laser_range_finder(e);  // a test-only sensor
    return e;
  }();
  return all;
}

Scenario load_text(const std::string& yaml, const ScenarioOverrides& overrides) {
  return load_scenario_text(yaml, "test.yaml", VTR_TEST_DATA_DIR, overrides, extensions());
}

std::string load_error(const std::string& yaml, const ScenarioOverrides& overrides) {
  try {
    load_text(yaml, overrides);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

RunSummary run_in_temp_dir(const Scenario& scenario, const std::string& tag, std::string* run_dir) {
  RunOptions options;
  options.run_dir = make_temp_dir(tag);
  if (run_dir != nullptr) *run_dir = options.run_dir;
  return run_scenario(scenario, extensions(), options);
}

std::string make_temp_dir(const std::string& tag) {
  namespace fs = std::filesystem;
  const fs::path dir =
      fs::temp_directory_path() / ("vtr-test-" + tag + "-" + std::to_string(::getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir.string();
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

int run_shell(const std::string& command, std::string* out) {
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return -1;
  std::string text;
  char buffer[4096];
  std::size_t n;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) text.append(buffer, n);
  const int status = ::pclose(pipe);
  if (out != nullptr) *out = text;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

SpawnedScenario spawn_text(const std::string& yaml) {
  SpawnedScenario out{load_text(yaml), nullptr};
  out.world = std::make_unique<World>(out.scenario.physics);
  spawn_entities(out.scenario, extensions(), *out.world);
  return out;
}

void dotted_keys(const YAML::Node& node, const std::string& prefix, std::set<std::string>& out) {
  for (auto it = node.begin(); it != node.end(); ++it) {
    const std::string key = prefix + it->first.Scalar();
    out.insert(key);
    if (it->second.IsMap()) dotted_keys(it->second, key + ".", out);
  }
}

YAML::Node node_at_path(const YAML::Node& node, const std::string& dotted) {
  // Const lookups: no key is added, and assigning a YAML::Node handle would overwrite the node
  // it refers to.
  const std::size_t dot = dotted.find('.');
  const YAML::Node child = node[dotted.substr(0, dot)];
  if (dot == std::string::npos || !child.IsDefined()) return child;
  return node_at_path(child, dotted.substr(dot + 1));
}

}  // namespace vtr::test
