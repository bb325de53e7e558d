// Finding the scenario a command names: a file path, or the name of a shipped scenario.
#pragma once

#include <string>

#include "engine/extensions.h"
#include "engine/scenario_loader.h"

namespace vtr {

/// Loads `argument` as a YAML file if such a file exists, else as a shipped scenario name; an
/// empty argument means the default shipped scenario. Throws InputError.
Scenario load_named_scenario(const std::string& argument, const ScenarioOverrides& overrides,
                             const Extensions& extensions);

/// Every extension built into this binary (models, sensors, pipelines).
Extensions builtin_extensions();

}  // namespace vtr
