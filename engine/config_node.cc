#include "engine/config_node.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "engine/did_you_mean.h"

namespace vtr {
namespace {

std::string describe(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing (null)";
  if (node.IsSequence()) return "a list of " + std::to_string(node.size()) + " items";
  if (node.IsMap()) return "a mapping";
  return "'" + node.Scalar() + "'";
}

}  // namespace

ConfigNode::ConfigNode(YAML::Node node, std::string path,
                       std::shared_ptr<const ConfigDocument> document)
    : node_(std::move(node)),
      path_(std::move(path)),
      document_(std::move(document)),
      known_keys_(std::make_shared<std::vector<std::string>>()) {}

std::string ConfigNode::child_path(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

SourceLocation ConfigNode::location() const {
  SourceLocation loc;
  loc.file = document_->file;
  // A value set on the command line has no place in the file: name the --set instead. The most
  // specific overridden path that contains this node explains where the value came from.
  std::size_t best_length = 0;
  for (const auto& [overridden, origin] : document_->origins) {
    const bool inside = path_ == overridden || path_.rfind(overridden + ".", 0) == 0 ||
                        path_.rfind(overridden + "[", 0) == 0;
    if (inside && overridden.size() >= best_length) {
      best_length = overridden.size();
      loc.origin = origin;
    }
  }
  const YAML::Mark mark = node_.IsDefined() ? node_.Mark() : YAML::Mark::null_mark();
  if (loc.origin.empty() && !mark.is_null()) {
    loc.line = mark.line + 1;
    loc.column = mark.column + 1;
  }
  return loc;
}

void ConfigNode::fail(const std::string& message) const {
  throw InputError(location(), path_, message);
}

bool ConfigNode::has(const std::string& key) const {
  known_keys_->push_back(key);
  if (!node_.IsMap()) return false;
  const YAML::Node value = node_[key];
  return value.IsDefined() && !value.IsNull();
}

ConfigNode ConfigNode::child_or_null(const std::string& key) const {
  known_keys_->push_back(key);
  if (node_.IsMap()) {
    YAML::Node value = node_[key];
    if (value.IsDefined()) return ConfigNode(value, child_path(key), document_);
  }
  return ConfigNode(YAML::Node(YAML::NodeType::Null), child_path(key), document_);
}

ConfigNode ConfigNode::child(const std::string& key) const {
  expect_map();
  if (!has(key)) fail("missing required key '" + key + "'");
  return child_or_null(key);
}

void ConfigNode::expect_map() const {
  if (is_null() || node_.IsMap()) return;
  fail("expected a mapping of keys, got " + describe(node_));
}

std::vector<ConfigNode> ConfigNode::items() const {
  std::vector<ConfigNode> out;
  if (is_null()) return out;
  if (!node_.IsSequence()) fail("expected a list, got " + describe(node_));
  for (std::size_t i = 0; i < node_.size(); ++i) {
    const YAML::Node item = node_[i];
    std::string item_path = path_ + "[" + std::to_string(i) + "]";
    const bool plain_name = item.IsMap() && item["name"] && item["name"].IsScalar() &&
                            !item["name"].Scalar().empty() &&
                            item["name"].Scalar().find_first_of(" .[]") == std::string::npos;
    if (plain_name) {
      item_path = child_path(item["name"].Scalar());
    }
    out.emplace_back(item, item_path, document_);
  }
  return out;
}

std::vector<std::pair<std::string, ConfigNode>> ConfigNode::entries() const {
  std::vector<std::pair<std::string, ConfigNode>> out;
  expect_map();
  if (is_null()) return out;
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    if (!it->first.IsScalar()) {
      ConfigNode(it->first, path_, document_).fail("mapping keys must be plain names");
    }
    const std::string key = it->first.Scalar();
    for (const auto& [previous, unused] : out) {
      if (previous == key) {
        ConfigNode(it->first, child_path(key), document_).fail("duplicate key '" + key + "'");
      }
    }
    out.emplace_back(key, ConfigNode(it->second, child_path(key), document_));
  }
  return out;
}

double ConfigNode::as_number() const {
  if (!node_.IsScalar()) fail("expected a number, got " + describe(node_));
  double value = 0.0;
  if (!YAML::convert<double>::decode(node_, value)) {
    fail("expected a number, got " + describe(node_));
  }
  if (!std::isfinite(value)) fail("expected a finite number, got " + describe(node_));
  return value;
}

std::int64_t ConfigNode::as_integer() const {
  std::int64_t value = 0;
  if (!node_.IsScalar() || !YAML::convert<std::int64_t>::decode(node_, value)) {
    fail("expected a whole number, got " + describe(node_));
  }
  return value;
}

std::uint64_t ConfigNode::as_seed() const {
  std::uint64_t value = 0;
  if (!node_.IsScalar() || node_.Scalar().starts_with("-") ||
      !YAML::convert<std::uint64_t>::decode(node_, value)) {
    fail("expected a non-negative whole number, got " + describe(node_));
  }
  return value;
}

bool ConfigNode::as_bool() const {
  bool value = false;
  if (!node_.IsScalar() || !YAML::convert<bool>::decode(node_, value)) {
    fail("expected true or false, got " + describe(node_));
  }
  return value;
}

std::string ConfigNode::as_string() const {
  if (!node_.IsScalar()) fail("expected a text value, got " + describe(node_));
  return node_.Scalar();
}

std::vector<double> ConfigNode::as_number_list() const {
  if (!node_.IsSequence()) fail("expected a list of numbers, got " + describe(node_));
  std::vector<double> out;
  for (std::size_t i = 0; i < node_.size(); ++i) {
    out.push_back(
        ConfigNode(node_[i], path_ + "[" + std::to_string(i) + "]", document_).as_number());
  }
  return out;
}

Eigen::Vector3d ConfigNode::as_vector3() const {
  if (!node_.IsSequence() || node_.size() != 3) {
    fail("expected a list of three numbers [x, y, z], got " + describe(node_));
  }
  const std::vector<double> v = as_number_list();
  return {v[0], v[1], v[2]};
}

template <>
double ConfigNode::convert<double>() const {
  return as_number();
}
template <>
std::int64_t ConfigNode::convert<std::int64_t>() const {
  return as_integer();
}
template <>
std::uint64_t ConfigNode::convert<std::uint64_t>() const {
  return as_seed();
}
template <>
bool ConfigNode::convert<bool>() const {
  return as_bool();
}
template <>
std::string ConfigNode::convert<std::string>() const {
  return as_string();
}
template <>
Eigen::Vector3d ConfigNode::convert<Eigen::Vector3d>() const {
  return as_vector3();
}
template <>
std::vector<double> ConfigNode::convert<std::vector<double>>() const {
  return as_number_list();
}

template <class T>
T ConfigNode::get(const std::string& key, const T& fallback) const {
  expect_map();
  if (!has(key)) return fallback;
  return child_or_null(key).convert<T>();
}

template <class T>
T ConfigNode::require(const std::string& key) const {
  return child(key).convert<T>();
}

template double ConfigNode::get<double>(const std::string&, const double&) const;
template std::int64_t ConfigNode::get<std::int64_t>(const std::string&, const std::int64_t&) const;
template std::uint64_t ConfigNode::get<std::uint64_t>(const std::string&,
                                                      const std::uint64_t&) const;
template bool ConfigNode::get<bool>(const std::string&, const bool&) const;
template std::string ConfigNode::get<std::string>(const std::string&, const std::string&) const;
template Eigen::Vector3d ConfigNode::get<Eigen::Vector3d>(const std::string&,
                                                          const Eigen::Vector3d&) const;
template std::vector<double> ConfigNode::get<std::vector<double>>(const std::string&,
                                                                  const std::vector<double>&) const;
template double ConfigNode::require<double>(const std::string&) const;
template std::int64_t ConfigNode::require<std::int64_t>(const std::string&) const;
template std::string ConfigNode::require<std::string>(const std::string&) const;
template Eigen::Vector3d ConfigNode::require<Eigen::Vector3d>(const std::string&) const;
template std::vector<double> ConfigNode::require<std::vector<double>>(const std::string&) const;

void ConfigNode::check(bool ok, const std::string& key, const std::string& message) const {
  if (!ok) child_or_null(key).fail(message);
}

void ConfigNode::allow_keys(const std::vector<std::string>& keys) const {
  known_keys_->insert(known_keys_->end(), keys.begin(), keys.end());
}

void ConfigNode::reject_unknown_keys() const {
  if (!node_.IsMap()) return;
  std::vector<std::string> known = *known_keys_;
  std::sort(known.begin(), known.end());
  known.erase(std::unique(known.begin(), known.end()), known.end());
  entries();  // rejects duplicate keys
  for (auto it = node_.begin(); it != node_.end(); ++it) {
    const std::string key = it->first.Scalar();
    if (std::binary_search(known.begin(), known.end(), key)) continue;
    std::string expected;
    for (const auto& k : known) expected += (expected.empty() ? "" : ", ") + k;
    ConfigNode(it->first, child_path(key), document_)
        .fail("unknown key '" + key + "'" + did_you_mean(key, known) +
              "; expected one of: " + expected);
  }
}

std::string read_input_file(const std::string& path, const std::string& what) {
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  if (!in || std::filesystem::is_directory(path, ec)) {
    SourceLocation loc;
    loc.file = path;
    throw InputError(loc, "",
                     std::filesystem::exists(path, ec) ? "cannot read the " + what + " file"
                                                       : what + " file not found");
  }
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

namespace {

// Length of the UTF-8 sequence at text[i], or 0 when it is not valid UTF-8 (overlong forms,
// surrogates and code points past U+10FFFF included).
std::size_t utf8_length(const std::string& text, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(text[k]); };
  const unsigned char c = byte(i);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned lo = 0x80, hi = 0xBF;  // the range of the second byte
  if (c >= 0xC2 && c <= 0xDF)
    n = 2;
  else if (c == 0xE0)
    n = 3, lo = 0xA0;
  else if (c >= 0xE1 && c <= 0xEC)
    n = 3;
  else if (c == 0xED)
    n = 3, hi = 0x9F;
  else if (c >= 0xEE && c <= 0xEF)
    n = 3;
  else if (c == 0xF0)
    n = 4, lo = 0x90;
  else if (c >= 0xF1 && c <= 0xF3)
    n = 4;
  else if (c == 0xF4)
    n = 4, hi = 0x8F;
  else
    return 0;
  if (i + n > text.size() || byte(i + 1) < lo || byte(i + 1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (byte(i + k) < 0x80 || byte(i + k) > 0xBF) return 0;
  return n;
}

}  // namespace

YAML::Node parse_yaml_text(const std::string& text, const std::string& file) {
  // YAML files are printable UTF-8 text (YAML 1.2 Sec. 5.1: no control characters but tab and
  // line breaks). yaml-cpp passes other bytes into names and values (and turns a NUL into a
  // broken UTF-8 sequence), which fail only later, where they are written as JSON (manifest.json,
  // summary.json).
  int line = 1, column = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    const bool control = (c < 0x20 && c != '\t' && c != '\n' && c != '\r') || c == 0x7F;
    const std::size_t n = control ? 0 : utf8_length(text, i);
    if (n == 0) {
      SourceLocation loc;
      loc.file = file;
      loc.line = line;
      loc.column = column;
      char hex[8];
      std::snprintf(hex, sizeof hex, "0x%02X", c);
      throw InputError(loc, "",
                       std::string(control ? "control character " : "not UTF-8 text: byte ") + hex +
                           " (YAML files are printable UTF-8 text)");
    }
    if (text[i] == '\n') ++line, column = 0;
    i += n;
    ++column;
  }
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceLocation loc;
    loc.file = file;
    if (!e.mark.is_null()) {
      loc.line = e.mark.line + 1;
      loc.column = e.mark.column + 1;
    }
    throw InputError(loc, "", "YAML syntax error: " + e.msg);
  }
}

}  // namespace vtr
