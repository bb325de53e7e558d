// Loading and validating scenario YAML into an immutable Scenario with every default resolved.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/extensions.h"
#include "engine/scenario.h"
#include "engine/shipped_scenarios.h"

namespace vtr {

/// Command-line changes applied before validation.
struct ScenarioOverrides {
  std::vector<std::string> set;       ///< "dotted.path=YAML value" (see apply_overrides)
  std::optional<std::uint64_t> seed;  ///< replaces the scenario's seed
};

/// Reads, overrides and validates a scenario file. Relative mesh paths resolve against the file's
/// folder. Throws InputError naming file, line:column, key path and what was expected.
Scenario load_scenario_file(const std::string& path, const ScenarioOverrides& overrides,
                            const Extensions& extensions);

/// Same, from text. `file_label` is used in messages; `base_dir` resolves relative paths (a
/// "shipped:" folder resolves them among the shipped files).
Scenario load_scenario_text(const std::string& text, const std::string& file_label,
                            const std::string& base_dir, const ScenarioOverrides& overrides,
                            const Extensions& extensions);

/// Same, for a scenario compiled into vtr: messages name it "NAME.yaml (shipped)", relative mesh
/// paths resolve among the shipped files (engine/shipped_files.h), not on disk.
Scenario load_shipped_scenario(const ShippedScenario& shipped, const ScenarioOverrides& overrides,
                               const Extensions& extensions);

/// Parses `text` as a choice among `options` (with a did-you-mean on failure).
std::string parse_choice(const ConfigNode& node, const std::vector<std::string>& options);

}  // namespace vtr
