#include "engine/gltf_uris.h"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>

#include "engine/input_error.h"

namespace vtr {
namespace {

std::string percent_decoded(const std::string& uri) {
  std::string out;
  for (std::size_t i = 0; i < uri.size(); ++i) {
    const auto hex = [](char c) {
      if (c >= '0' && c <= '9') return c - '0';
      if (c >= 'a' && c <= 'f') return c - 'a' + 10;
      if (c >= 'A' && c <= 'F') return c - 'A' + 10;
      return -1;
    };
    if (uri[i] == '%' && i + 2 < uri.size() && hex(uri[i + 1]) >= 0 && hex(uri[i + 2]) >= 0) {
      out.push_back(static_cast<char>(hex(uri[i + 1]) * 16 + hex(uri[i + 2])));
      i += 2;
    } else {
      out.push_back(uri[i]);
    }
  }
  return out;
}

// The JSON part of a .gltf (the whole file) or a .glb (its first chunk), or "".
std::string gltf_json_text(const std::string& bytes) {
  if (bytes.size() >= 20 && std::memcmp(bytes.data(), "glTF", 4) == 0) {
    std::uint32_t chunk_length = 0;
    std::memcpy(&chunk_length, bytes.data() + 12, 4);  // GLB is little-endian, as x86 is
    if (std::memcmp(bytes.data() + 16, "JSON", 4) != 0 || chunk_length > bytes.size() - 20)
      return "";
    return bytes.substr(20, chunk_length);
  }
  return bytes;
}

}  // namespace

std::string confined_gltf_uri(const std::string& uri) {
  if (uri.rfind("data:", 0) == 0) return uri;
  const std::string decoded = percent_decoded(uri);
  if (decoded.empty() || decoded.front() == '/' || decoded.front() == '\\') return "";
  const std::size_t colon = decoded.find(':');
  if (colon != std::string::npos && decoded.find('/') > colon) return "";  // file:, http:, C:
  const std::filesystem::path normal = std::filesystem::path(decoded).lexically_normal();
  if (normal.empty() || normal.is_absolute() || *normal.begin() == "..") return "";
  return decoded;
}

void check_gltf_uris(const std::string& bytes, const std::string& path,
                     const std::string& key_path) {
  const nlohmann::json gltf = nlohmann::json::parse(gltf_json_text(bytes), nullptr, false);
  if (gltf.is_discarded() || !gltf.is_object()) return;
  for (const char* group : {"buffers", "images"}) {
    const auto list = gltf.find(group);
    if (list == gltf.end() || !list->is_array()) continue;
    for (std::size_t i = 0; i < list->size(); ++i) {
      const nlohmann::json& item = (*list)[i];
      if (!item.is_object() || !item.contains("uri") || !item["uri"].is_string()) continue;
      const std::string uri = item["uri"].get<std::string>();
      if (!confined_gltf_uri(uri).empty()) continue;
      SourceLocation loc;
      loc.file = path;
      throw InputError(loc, key_path,
                       std::string("glTF ") + group + "[" + std::to_string(i) + "] URI '" + uri +
                           "' is absolute or leaves the glTF's folder; vtr reads only files "
                           "beside the glTF or below it");
    }
  }
}

}  // namespace vtr
