// Scenarios compiled into the binary (from scenarios/*.yaml) so `vtr run` needs no files.
#pragma once

#include <string>
#include <vector>

namespace vtr {

/// One shipped scenario.
struct ShippedScenario {
  const char* name;         ///< file stem, e.g. "falling_bodies"
  const char* source_path;  ///< path of the YAML in the source tree (used in messages, and as the
                            ///< folder that relative mesh paths resolve against)
  const char* text;         ///< the YAML text
};

/// All shipped scenarios, sorted by name.
const std::vector<ShippedScenario>& shipped_scenarios();

/// Name of the scenario `vtr run` runs without arguments.
const char* default_scenario_name();

/// The shipped scenario with this name, or nullptr.
const ShippedScenario* find_shipped_scenario(const std::string& name);

/// First line of the scenario's `description` (for `vtr scenarios`).
std::string shipped_scenario_summary(const ShippedScenario& scenario);

}  // namespace vtr
