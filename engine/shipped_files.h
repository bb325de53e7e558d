// Files compiled into the binary from the source tree (models/assets/*: the shipped scenarios'
// meshes and the built-in models' assets), so that `vtr` runs every shipped scenario without
// the source tree. A scenario names one as "shipped:models/assets/ramp.obj"; a shipped
// scenario's relative paths resolve among them.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace vtr {

/// Prefix of a path that names a shipped file.
inline constexpr std::string_view kShippedPrefix = "shipped:";

/// One compiled-in file.
struct ShippedFile {
  const char* path;           ///< relative to the source tree, e.g. "models/assets/ramp.obj"
  const unsigned char* data;  ///< its bytes
  std::size_t size;           ///< bytes
  /// The bytes as a string view.
  std::string_view bytes() const { return {reinterpret_cast<const char*>(data), size}; }
};

/// Every shipped file, sorted by path.
const std::vector<ShippedFile>& shipped_files();

/// True when `path` starts with kShippedPrefix.
bool is_shipped_path(const std::string& path);

/// The shipped file that `path` ("shipped:models/assets/ramp.obj") names, or nullptr.
const ShippedFile* find_shipped_file(const std::string& path);

/// `relative` ("../models/assets/ramp.obj") resolved against the shipped folder `base`
/// ("shipped:scenarios"), lexically: "shipped:models/assets/ramp.obj". Returns "" when
/// `relative` is absolute or climbs above the source tree's root.
std::string resolve_shipped_path(const std::string& base, const std::string& relative);

}  // namespace vtr
