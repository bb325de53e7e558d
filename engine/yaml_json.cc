#include "engine/yaml_json.h"

#include <charconv>
#include <cstdint>

namespace vtr {
namespace {

// "128", "-4", "+7": an optional sign and decimal digits that fit 64 bits.
bool integer_text(const std::string& s, std::int64_t& value) {
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin == end || (begin != s.data() && *begin == '-')) return false;  // "+-5" is text
  const auto [stop, error] = std::from_chars(begin, end, value);
  return error == std::errc() && stop == end;
}

}  // namespace

nlohmann::json yaml_to_json(const YAML::Node& node) {
  if (node.IsMap()) {
    nlohmann::json j = nlohmann::json::object();
    for (auto it = node.begin(); it != node.end(); ++it)
      j[it->first.Scalar()] = yaml_to_json(it->second);
    return j;
  }
  if (node.IsSequence()) {
    nlohmann::json j = nlohmann::json::array();
    for (const auto& item : node) j.push_back(yaml_to_json(item));
    return j;
  }
  const std::string& s = node.Scalar();
  if (node.Tag() == "!") return s;  // quoted in the YAML text: a string, whatever it reads
  if (s == "true" || s == "false") return s == "true";
  std::int64_t integer = 0;
  if (integer_text(s, integer)) return integer;
  double value = 0.0;
  if (YAML::convert<double>::decode(node, value)) return value;
  return s;
}

nlohmann::json yaml_text_to_json(const std::string& text) {
  try {
    return yaml_to_json(YAML::Load(text));
  } catch (const YAML::Exception&) {
    return text;
  }
}

}  // namespace vtr
