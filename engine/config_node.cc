#include "engine/config_node.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "engine/did_you_mean.h"
#include "engine/yaml_checks.h"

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
  SourceLocation loc;
  loc.file = path;
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (!std::filesystem::exists(status)) throw InputError(loc, "", what + " file not found");
  // /dev/zero, a FIFO or a terminal would be read forever; a directory is not a file.
  if (!std::filesystem::is_regular_file(status))
    throw InputError(loc, "", "the " + what + " file is not a regular file");
  const auto size = std::filesystem::file_size(path, ec);
  if (!ec && size > kMaxInputFileBytes) {
    throw InputError(loc, "",
                     "the " + what + " file is " + std::to_string(size) + " bytes, over the " +
                         std::to_string(kMaxInputFileBytes >> 20) + " MiB limit of input files");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(loc, "", "cannot read the " + what + " file");
  // Read at most one byte past the limit, in case the file grew after the size was taken.
  std::string text(static_cast<std::size_t>(ec ? 0 : size), '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  text.resize(static_cast<std::size_t>(in.gcount()));
  char extra[4096];
  while (in.read(extra, sizeof extra) || in.gcount() > 0) {
    text.append(extra, static_cast<std::size_t>(in.gcount()));
    if (text.size() > kMaxInputFileBytes)
      throw InputError(loc, "",
                       "the " + what + " file grows past the " +
                           std::to_string(kMaxInputFileBytes >> 20) + " MiB limit");
  }
  if (in.bad()) throw InputError(loc, "", "cannot read the " + what + " file");
  return text;
}

YAML::Node parse_yaml_text(const std::string& text, const std::string& file) {
  check_utf8(text, file);
  // The documents are counted from the parser's events, not by YAML::LoadAll, which never returns
  // on some inputs (engine/yaml_checks.h); the alias budget is checked in the same pass.
  YAML::Node root;
  try {
    const YamlDocuments documents = scan_yaml_events(text, file);
    // A second document that does not start at '---' was started by a stray flow indicator
    // after the first node ("[1]\n,"), not written as one.
    const auto second_at = static_cast<std::size_t>(std::max(0, documents.second_start.pos));
    const bool stray_second =
        documents.count > 1 && (second_at >= text.size() || text.compare(second_at, 3, "---") != 0);
    if (documents.stalled || stray_second) {
      const YAML::Mark& at = documents.stalled ? documents.stall : documents.second_start;
      SourceLocation loc;
      loc.file = file;
      loc.line = at.line + 1;
      loc.column = at.column + 1;
      throw InputError(loc, "",
                       "YAML syntax error: the text cannot be read past this point (a ',' or "
                       "another flow indicator outside [ ] or { }?)");
    }
    if (documents.count > 1) {
      SourceLocation loc;
      loc.file = file;
      loc.line = documents.second_root.line + 1;
      loc.column = documents.second_root.column + 1;
      throw InputError(loc, "",
                       "a second YAML document starts here (after '---'); a vtr file holds one");
    }
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    SourceLocation loc;
    loc.file = file;
    if (!e.mark.is_null()) {
      loc.line = e.mark.line + 1;
      loc.column = e.mark.column + 1;
    }
    throw InputError(loc, "", "YAML syntax error: " + e.msg);
  }
  check_yaml_tree(root, text, file);
  return root;
}

}  // namespace vtr
