// The base colours of a glTF's primitives (pbrMetallicRoughness.baseColorFactor and
// baseColorTexture) as TriangleMesh materials and textures, for the mesh loader.
#pragma once

#include <cstddef>
#include <map>
#include <string>
#include <utility>

#include "engine/mesh.h"

namespace tinygltf {
class Model;
struct Image;
}  // namespace tinygltf

namespace vtr {

/// tinygltf's image callback: keeps the encoded bytes (Image::as_is) so that only the images a
/// base-colour texture uses are decoded, once their size has been checked. `user` points at the
/// tinygltf::Model being loaded: a bufferView image is taken only when its view lies inside its
/// buffer. Returns false (with `error`) otherwise.
bool keep_encoded_gltf_image(tinygltf::Image* image, int image_index, std::string* error,
                             std::string* warning, int width, int height,
                             const unsigned char* bytes, int size, void* user);

/// Builds TriangleMesh::materials and ::textures from a loaded glTF, one material per (glTF
/// material, textured or not) and one decoded texture per (image, sampler), on first use.
class GltfMaterials {
 public:
  /// `model` must outlive this; `path` and `key_path` name the file and YAML key in errors.
  GltfMaterials(const tinygltf::Model& model, const std::string& path, const std::string& key_path);

  /// The TEXCOORD_n set that material `gltf_material`'s base-colour texture reads, or -1 when it
  /// has none (or `gltf_material` is -1, no material). Throws InputError for an index that is
  /// out of range.
  int texcoord_set(int gltf_material) const;

  /// Index into mesh.materials of `gltf_material` (-1: the glTF default material, white), with
  /// its base-colour texture when `textured` (the primitive has the texture's TEXCOORD set);
  /// adds the material, and decodes its texture into mesh.textures, on first use. Throws
  /// InputError naming the material, texture or image that is missing, unreadable, undecodable
  /// or too large (kMaxTextureSide, kMaxMeshTexels).
  std::size_t material(int gltf_material, bool textured, TriangleMesh& mesh);

 private:
  int texture(int gltf_texture, TriangleMesh& mesh);

  const tinygltf::Model& model_;
  const std::string& path_;
  const std::string& key_path_;
  std::map<std::pair<int, bool>, std::size_t> materials_;  ///< (glTF material, textured) -> index
  std::map<std::pair<int, int>, int> textures_;            ///< (image, sampler) -> index
  std::size_t texels_ = 0;                                 ///< decoded so far
};

}  // namespace vtr
