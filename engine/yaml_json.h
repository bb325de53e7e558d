// YAML trees as JSON (for meta.json files, dataset labels and dataset cards).
#pragma once

#include <yaml-cpp/yaml.h>

#include <nlohmann/json.hpp>
#include <string>

namespace vtr {

/// The node as JSON: mappings -> objects, sequences -> arrays, "true"/"false" -> booleans,
/// integers written without a point or exponent ("128") -> JSON integers, other numeric
/// scalars -> JSON floating-point numbers, quoted and other scalars -> strings.
nlohmann::json yaml_to_json(const YAML::Node& node);

/// yaml_to_json of YAML text such as a sweep or randomisation value ("0.05", "[1, 2]", "fov30");
/// text that is not one YAML document stays a JSON string.
nlohmann::json yaml_text_to_json(const std::string& text);

}  // namespace vtr
