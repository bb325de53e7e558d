// Scenarios compiled into the binary (from scenarios/*.yaml) so `vtr run` needs no files.
#pragma once

#include <string>
#include <vector>

namespace vtr {

/// One shipped scenario.
struct ShippedScenario {
  const char* name;  ///< file stem, e.g. "falling_bodies"
  const char* path;  ///< the YAML's path relative to the source tree ("scenarios/NAME.yaml")
  const char* text;  ///< the YAML text
};

/// All shipped scenarios, sorted by name.
const std::vector<ShippedScenario>& shipped_scenarios();

/// Name of the scenario `vtr run` runs without arguments.
const char* default_scenario_name();

/// The shipped scenario with this name, or nullptr.
const ShippedScenario* find_shipped_scenario(const std::string& name);

/// How messages name it: "NAME.yaml (shipped)" (never a path of the machine that built vtr).
std::string shipped_scenario_label(const ShippedScenario& scenario);

/// The shipped folder its relative paths resolve against: "shipped:scenarios" (see
/// engine/shipped_files.h).
std::string shipped_scenario_base_dir(const ShippedScenario& scenario);

/// First line of the scenario's `description` (for `vtr scenarios`).
std::string shipped_scenario_summary(const ShippedScenario& scenario);

}  // namespace vtr
