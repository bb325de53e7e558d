// Pieces shared by the drogue pipelines' configuration: the Sec. 3.4 estimator settings, checked
// numbers and entity references.
#pragma once

#include <yaml-cpp/yaml.h>
#include <nlohmann/json.hpp>

#include <optional>

#include <string>
#include <vector>

#include "engine/config_node.h"
#include "engine/scenario.h"
#include "perception/drogue_centre.h"

namespace vtr {

/// Reads `key` (default: the value already in `value`) from `node`, checks it is > 0, stores it
/// in `value` and in `out[key]`.
void positive_param(const ConfigNode& node, const char* key, double& value, YAML::Node& out);

/// Validates a `perception:` mapping (seed 000 Sec. 3.4 estimator) into `params`; returns it
/// resolved.
YAML::Node resolve_drogue_perception(const ConfigNode& node, DrogueCentreParams& params);

/// Reads a resolved `perception:` mapping back.
DrogueCentreParams drogue_perception_from_yaml(const YAML::Node& node);

/// The entity that `key` of `item` names; fails unless it exists (above) and is one of `models`.
std::string require_entity(const ConfigNode& item, const char* key,
                           const std::vector<std::string>& models, const Scenario& scenario);

/// Mean of a sample; 0 for an empty one.
double mean_of(const std::vector<double>& values);
/// 95th percentile (nearest rank) of a sample; 0 for an empty one.
double p95_of(std::vector<double> values);
/// The value as JSON, or null when unset.
nlohmann::json number_or_null(const std::optional<double>& value);

}  // namespace vtr
