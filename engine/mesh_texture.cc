#include "engine/mesh_texture.h"

#include <stb/stb_image.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>

#include "engine/input_error.h"

namespace vtr {
namespace {

[[noreturn]] void texture_error(const std::string& path, const std::string& key_path,
                                const MeshTexture& texture, const std::string& why) {
  SourceLocation loc;
  loc.file = path;
  throw InputError(loc, key_path, "glTF base-colour texture " + texture.name + ": " + why);
}

}  // namespace

Eigen::Vector3f texel_linear_rgb(const MeshTexture& texture, int col, int row) {
  const std::size_t i = 3 * (static_cast<std::size_t>(row) * texture.width + col);
  return {srgb_to_linear(texture.srgb_rgb[i]), srgb_to_linear(texture.srgb_rgb[i + 1]),
          srgb_to_linear(texture.srgb_rgb[i + 2])};
}

void decode_mesh_texture(const unsigned char* bytes, std::size_t size, std::size_t texel_budget,
                         MeshTexture& texture, const std::string& path,
                         const std::string& key_path) {
  if (bytes == nullptr || size == 0) texture_error(path, key_path, texture, "the image is empty");
  if (size > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    texture_error(path, key_path, texture, "the image file is larger than 2 GiB");
  const int length = static_cast<int>(size);
  int width = 0, height = 0, channels = 0;
  if (stbi_info_from_memory(bytes, length, &width, &height, &channels) == 0) {
    texture_error(path, key_path, texture,
                  std::string("not an image stb_image can read (") + stbi_failure_reason() + ")");
  }
  if (width < 1 || height < 1 || width > kMaxTextureSide || height > kMaxTextureSide) {
    texture_error(path, key_path, texture,
                  "the image is " + std::to_string(width) + " x " + std::to_string(height) +
                      " texels; each side must be 1 to " + std::to_string(kMaxTextureSide));
  }
  const std::size_t texels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (texels > texel_budget) {
    texture_error(path, key_path, texture,
                  "the image is " + std::to_string(width) + " x " + std::to_string(height) +
                      " texels, more than the " + std::to_string(texel_budget) +
                      " left of the mesh's budget of " + std::to_string(kMaxMeshTexels));
  }
  int w = 0, h = 0, c = 0;
  const std::unique_ptr<stbi_uc, void (*)(void*)> pixels(
      stbi_load_from_memory(bytes, length, &w, &h, &c, 3), &stbi_image_free);
  if (pixels == nullptr || w != width || h != height) {
    texture_error(path, key_path, texture,
                  std::string("the image does not decode (") +
                      (pixels == nullptr ? stbi_failure_reason() : "size changed") + ")");
  }
  texture.width = width;
  texture.height = height;
  texture.srgb_rgb.assign(pixels.get(), pixels.get() + texels * 3);
}

}  // namespace vtr
