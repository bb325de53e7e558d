#include "engine/gltf_materials.h"

#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>

#include "engine/input_error.h"
#include "engine/mesh_texture.h"

namespace vtr {
namespace {

[[noreturn]] void material_error(const std::string& path, const std::string& key_path,
                                 const std::string& message) {
  SourceLocation loc;
  loc.file = path;
  throw InputError(loc, key_path, message);
}

bool is_wrap(int mode) {
  return mode == kTextureWrapRepeat || mode == kTextureWrapClampToEdge ||
         mode == kTextureWrapMirroredRepeat;
}

bool is_min_filter(int filter) {
  return filter == kTextureFilterNearest || filter == kTextureFilterLinear ||
         (filter >= kTextureFilterNearestMipmapNearest &&
          filter <= kTextureFilterLinearMipmapLinear);
}

// "image N ('URI')", "image N ('name')" or "image N (bufferView B)" for messages.
std::string image_label(const tinygltf::Image& image, int index) {
  std::string label = "image " + std::to_string(index);
  if (!image.uri.empty() && image.uri.rfind("data:", 0) != 0)
    return label + " ('" + image.uri + "')";
  if (!image.name.empty()) return label + " ('" + image.name + "')";
  if (image.bufferView >= 0)
    return label + " (bufferView " + std::to_string(image.bufferView) + ")";
  return label + " (data: URI)";
}

}  // namespace

bool keep_encoded_gltf_image(tinygltf::Image* image, int image_index, std::string* error,
                             std::string*, int, int, const unsigned char* bytes, int size,
                             void* user) {
  if (image->bufferView >= 0) {
    // tinygltf hands over &buffer.data[byteOffset] and byteLength without checking them.
    const auto& model = *static_cast<const tinygltf::Model*>(user);
    const tinygltf::BufferView& view =
        model.bufferViews[static_cast<std::size_t>(image->bufferView)];
    const std::size_t buffer_size =
        model.buffers[static_cast<std::size_t>(view.buffer)].data.size();
    if (view.byteOffset > buffer_size || view.byteLength > buffer_size - view.byteOffset) {
      if (error != nullptr) {
        *error += "image[" + std::to_string(image_index) + "] bufferView " +
                  std::to_string(image->bufferView) + " reads past the end of its buffer\n";
      }
      return false;
    }
  }
  image->as_is = true;
  if (bytes != nullptr && size > 0) image->image.assign(bytes, bytes + size);
  return true;
}

GltfMaterials::GltfMaterials(const tinygltf::Model& model, const std::string& path,
                             const std::string& key_path)
    : model_(model), path_(path), key_path_(key_path) {}

int GltfMaterials::texcoord_set(int gltf_material) const {
  if (gltf_material < 0) return -1;
  if (gltf_material >= static_cast<int>(model_.materials.size()))
    material_error(path_, key_path_,
                   "a glTF primitive refers to material " + std::to_string(gltf_material) +
                       ", which does not exist");
  const tinygltf::TextureInfo& info = model_.materials[static_cast<std::size_t>(gltf_material)]
                                          .pbrMetallicRoughness.baseColorTexture;
  if (info.index < 0) return -1;
  if (info.texCoord < 0)
    material_error(path_, key_path_,
                   "glTF material " + std::to_string(gltf_material) +
                       ": baseColorTexture.texCoord must be >= 0");
  return info.texCoord;
}

std::size_t GltfMaterials::material(int gltf_material, bool textured, TriangleMesh& mesh) {
  textured = textured && texcoord_set(gltf_material) >= 0;
  const auto key = std::make_pair(gltf_material, textured);
  const auto found = materials_.find(key);
  if (found != materials_.end()) return found->second;
  MeshMaterial m;
  if (gltf_material >= 0) {
    const tinygltf::PbrMetallicRoughness& pbr =
        model_.materials[static_cast<std::size_t>(gltf_material)].pbrMetallicRoughness;
    if (pbr.baseColorFactor.size() >= 3) {
      for (int k = 0; k < 3; ++k) {
        const double f = pbr.baseColorFactor[static_cast<std::size_t>(k)];
        if (!std::isfinite(f) || f < 0.0 || f > 1.0)
          material_error(path_, key_path_,
                         "glTF material " + std::to_string(gltf_material) +
                             ": baseColorFactor components must lie in [0, 1]");
        m.base_color_factor[k] = static_cast<float>(f);
      }
    }
    if (textured) m.base_color_texture = texture(pbr.baseColorTexture.index, mesh);
  }
  mesh.materials.push_back(m);
  materials_.emplace(key, mesh.materials.size() - 1);
  return mesh.materials.size() - 1;
}

int GltfMaterials::texture(int gltf_texture, TriangleMesh& mesh) {
  if (gltf_texture >= static_cast<int>(model_.textures.size()))
    material_error(path_, key_path_,
                   "glTF baseColorTexture " + std::to_string(gltf_texture) + " does not exist");
  const tinygltf::Texture& t = model_.textures[static_cast<std::size_t>(gltf_texture)];
  if (t.source < 0 || t.source >= static_cast<int>(model_.images.size()))
    material_error(path_, key_path_,
                   "glTF texture " + std::to_string(gltf_texture) +
                       " (a base-colour texture) has no image vtr can read (source " +
                       std::to_string(t.source) + ")");
  if (t.sampler >= static_cast<int>(model_.samplers.size()))
    material_error(path_, key_path_,
                   "glTF texture " + std::to_string(gltf_texture) + " refers to sampler " +
                       std::to_string(t.sampler) + ", which does not exist");
  const auto key = std::make_pair(t.source, t.sampler);
  const auto found = textures_.find(key);
  if (found != textures_.end()) return found->second;
  const tinygltf::Image& image = model_.images[static_cast<std::size_t>(t.source)];
  MeshTexture texture;
  texture.name = image_label(image, t.source);
  if (t.sampler >= 0) {
    const tinygltf::Sampler& s = model_.samplers[static_cast<std::size_t>(t.sampler)];
    if (is_wrap(s.wrapS)) texture.wrap_s = s.wrapS;
    if (is_wrap(s.wrapT)) texture.wrap_t = s.wrapT;
    if (s.magFilter == kTextureFilterNearest) texture.mag_filter = kTextureFilterNearest;
    if (is_min_filter(s.minFilter)) texture.min_filter = s.minFilter;
  }
  if (image.image.empty()) {
    material_error(path_, key_path_,
                   "glTF base-colour texture " + texture.name +
                       ": the image cannot be read (a missing file, or an empty one?)");
  }
  decode_mesh_texture(image.image.data(), image.image.size(), kMaxMeshTexels - texels_, texture,
                      path_, key_path_);
  texels_ += static_cast<std::size_t>(texture.width) * static_cast<std::size_t>(texture.height);
  mesh.textures.push_back(std::move(texture));
  const int index = static_cast<int>(mesh.textures.size()) - 1;
  textures_.emplace(key, index);
  return index;
}

}  // namespace vtr
