// Shared helpers for the test suite.
#pragma once

#include <memory>
#include <set>
#include <string>

#include <yaml-cpp/yaml.h>

#include "engine/extensions.h"
#include "engine/runner.h"
#include "engine/scenario.h"
#include "engine/scenario_loader.h"
#include "engine/world.h"

namespace vtr::test {

/// Extensions with every built-in model registered.
const Extensions& extensions();

/// Loads scenario YAML text labelled "test.yaml" (relative paths resolve to the test data dir).
Scenario load_text(const std::string& yaml, const ScenarioOverrides& overrides = {});

/// The message of the InputError that loading `yaml` throws, or "" if it loads.
std::string load_error(const std::string& yaml, const ScenarioOverrides& overrides = {});

/// Runs `scenario` into a fresh temp run directory named after `tag`; *run_dir receives its path.
RunSummary run_in_temp_dir(const Scenario& scenario, const std::string& tag, std::string* run_dir);

/// A fresh, empty directory under the system temp dir.
std::string make_temp_dir(const std::string& tag);

/// Whole file as a string ("" if missing).
std::string read_file(const std::string& path);

/// A scenario loaded from text (load_text) and spawned into a world of its own.
struct SpawnedScenario {
  Scenario scenario;             ///< the loaded scenario
  std::unique_ptr<World> world;  ///< its world, entities spawned
};
/// Loads `yaml` and spawns its entities with the built-in extensions.
SpawnedScenario spawn_text(const std::string& yaml);

/// Dotted paths of every key below `node` (a group's own path too), each prefixed.
void dotted_keys(const YAML::Node& node, const std::string& prefix, std::set<std::string>& out);
/// The node at a dotted path, without adding keys (an undefined node when a part is missing).
YAML::Node node_at_path(const YAML::Node& node, const std::string& dotted);

/// Runs a shell command, returns its exit status and captures stdout into *out (if non-null).
int run_shell(const std::string& command, std::string* out = nullptr);

}  // namespace vtr::test
