// YAML trees as JSON (for meta.json files and dataset cards).
#pragma once

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>

namespace vtr {

/// The node as JSON: mappings -> objects, sequences -> arrays, "true"/"false" -> booleans,
/// numeric scalars -> numbers, other scalars -> strings.
nlohmann::json yaml_to_json(const YAML::Node& node);

}  // namespace vtr
