// A checked view of one YAML node: typed getters that report the file, line:column and key
// path of every problem, and a record of the keys read so unknown keys can be rejected.
#pragma once

#include <yaml-cpp/yaml.h>

#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/input_error.h"

namespace vtr {

/// Shared facts about the document a ConfigNode belongs to.
struct ConfigDocument {
  std::string file;                            ///< shown in messages
  std::map<std::string, std::string> origins;  ///< key path -> "--set ..." for overridden values
};

/// Typed, location-aware access to a YAML mapping, sequence or scalar.
class ConfigNode {
 public:
  /// node: the YAML node; path: its dotted key path ("" for the root).
  ConfigNode(YAML::Node node, std::string path, std::shared_ptr<const ConfigDocument> document);

  const YAML::Node& yaml() const { return node_; }
  const std::string& path() const { return path_; }
  /// Path of a child key of this node.
  std::string child_path(const std::string& key) const;

  bool is_null() const { return !node_.IsDefined() || node_.IsNull(); }

  /// True if the key is present (and not null). Marks the key as known.
  bool has(const std::string& key) const;
  /// The child at `key`; fails with "missing required key" if absent.
  ConfigNode child(const std::string& key) const;
  /// The child at `key`, or a null node (with the right path) if absent. Marks the key as known.
  ConfigNode child_or_null(const std::string& key) const;

  /// Requires this node to be a mapping (null counts as empty).
  void expect_map() const;
  /// Items of a sequence (null counts as empty). An item whose `name` is a string gets the path
  /// "PARENT.NAME" (the --set addressing), otherwise "PARENT[i]".
  std::vector<ConfigNode> items() const;
  /// Entries of a mapping in document order, as (key, value node).
  std::vector<std::pair<std::string, ConfigNode>> entries() const;

  /// Value conversions of this node; each fails with "expected ..." on a type mismatch.
  double as_number() const;                    ///< finite real number
  std::int64_t as_integer() const;             ///< whole number
  std::uint64_t as_seed() const;               ///< non-negative whole number below 2^64
  bool as_bool() const;                        ///< true/false
  std::string as_string() const;               ///< scalar text
  Eigen::Vector3d as_vector3() const;          ///< sequence of exactly three finite numbers
  std::vector<double> as_number_list() const;  ///< sequence of finite numbers

  /// Typed getter with a default: T in {double, std::int64_t, std::uint64_t, bool, std::string,
  /// Eigen::Vector3d, std::vector<double>}.
  template <class T>
  T get(const std::string& key, const T& fallback) const;
  /// Typed getter for a required key.
  template <class T>
  T require(const std::string& key) const;

  /// Fails at this node's location with `message` (key path = this node's path).
  [[noreturn]] void fail(const std::string& message) const;
  /// Fails at `key`'s value when `ok` is false.
  void check(bool ok, const std::string& key, const std::string& message) const;
  /// Fails on the first key of this mapping that no getter asked for, with a did-you-mean.
  void reject_unknown_keys() const;
  /// Marks keys as known without reading them (keys handled by someone else).
  void allow_keys(const std::vector<std::string>& keys) const;

  /// Location of this node in the source document.
  SourceLocation location() const;

 private:
  template <class T>
  T convert() const;

  YAML::Node node_;
  std::string path_;
  std::shared_ptr<const ConfigDocument> document_;
  std::shared_ptr<std::vector<std::string>> known_keys_;
};

/// Largest input file read, bytes: 64 MiB of YAML is about 700k entities and 8 GB once parsed.
inline constexpr std::uintmax_t kMaxInputFileBytes = 64ull << 20;

/// The whole of a user's input file. Throws InputError naming the file: "WHAT file not found",
/// "... not a regular file" (a device or FIFO such as /dev/zero, a directory), over
/// kMaxInputFileBytes, or "cannot read the WHAT file" (WHAT: "scenario", "sweep", ...).
std::string read_input_file(const std::string& path, const std::string& what);

/// Parses YAML text; syntax errors become InputError with the parser's line:column.
YAML::Node parse_yaml_text(const std::string& text, const std::string& file);

}  // namespace vtr
