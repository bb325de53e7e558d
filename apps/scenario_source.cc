#include "apps/scenario_source.h"

#include <filesystem>

#include "engine/did_you_mean.h"
#include "engine/shipped_scenarios.h"
#include "models/builtin_models.h"
#include "pipelines/builtin_pipelines.h"
#include "sensors/builtin_sensors.h"

namespace vtr {

Extensions builtin_extensions() {
  Extensions extensions;
  register_builtin_models(extensions);
  register_builtin_sensors(extensions);
  register_builtin_pipelines(extensions);
  return extensions;
}

Scenario load_named_scenario(const std::string& argument, const ScenarioOverrides& overrides,
                             const Extensions& extensions) {
  const std::string name = argument.empty() ? default_scenario_name() : argument;
  std::error_code ec;
  if (std::filesystem::exists(name, ec)) return load_scenario_file(name, overrides, extensions);
  if (const ShippedScenario* shipped = find_shipped_scenario(name))
    return load_shipped_scenario(*shipped, overrides, extensions);
  std::vector<std::string> names;
  for (const auto& s : shipped_scenarios()) names.push_back(s.name);
  SourceLocation loc;
  loc.file = name;
  throw InputError(loc, "",
                   "scenario file not found, and no shipped scenario has that name" +
                       did_you_mean(name, names) + " (see `vtr scenarios`)");
}

}  // namespace vtr
