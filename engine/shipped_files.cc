#include "engine/shipped_files.h"

#include <filesystem>

namespace vtr {

bool is_shipped_path(const std::string& path) {
  return path.compare(0, kShippedPrefix.size(), kShippedPrefix) == 0;
}

const ShippedFile* find_shipped_file(const std::string& path) {
  if (!is_shipped_path(path)) return nullptr;
  const std::string name = path.substr(kShippedPrefix.size());
  for (const ShippedFile& file : shipped_files())
    if (name == file.path) return &file;
  return nullptr;
}

std::string resolve_shipped_path(const std::string& base, const std::string& relative) {
  const std::filesystem::path rel(relative);
  if (rel.empty() || rel.is_absolute() || !is_shipped_path(base)) return "";
  const std::filesystem::path joined =
      (std::filesystem::path(base.substr(kShippedPrefix.size())) / rel).lexically_normal();
  if (joined.empty() || joined.is_absolute() || *joined.begin() == "..") return "";
  return std::string(kShippedPrefix) + joined.generic_string();
}

}  // namespace vtr
