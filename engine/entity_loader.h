// Validation of the `entities` list (shapes, models, poses, motions).
#pragma once

#include <string>

#include "engine/config_node.h"
#include "engine/extensions.h"
#include "engine/scenario.h"

namespace vtr {

/// Reads one entity item into `scenario.entities` (materials must already be loaded).
/// base_dir resolves relative mesh paths. Throws InputError.
void load_entity(const ConfigNode& item, const std::string& base_dir, const Extensions& extensions,
                 Scenario& scenario);

/// Reads a pose mapping {xyz_m, rpy_deg}; both default to zero.
PoseSpec load_pose(const ConfigNode& node);

/// Fails at `key` of `node` unless `name` is a material of the scenario (with a did-you-mean).
void require_material(const ConfigNode& node, const std::string& key, const std::string& name,
                      const Scenario& scenario);

/// Checks a user-chosen name: non-empty, letters, digits, '_' and '-' only (it becomes a CSV
/// column prefix and a --set path segment).
void check_identifier(const ConfigNode& item, const std::string& key, const std::string& name);

}  // namespace vtr
