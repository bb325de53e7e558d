// The one triangle-mesh type shared by physics collision shapes and the renderer.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vtr {

/// Texture wrap modes, numbered as glTF samplers (and GL) number them.
inline constexpr int kTextureWrapRepeat = 10497;          ///< GL_REPEAT (glTF default)
inline constexpr int kTextureWrapClampToEdge = 33071;     ///< GL_CLAMP_TO_EDGE
inline constexpr int kTextureWrapMirroredRepeat = 33648;  ///< GL_MIRRORED_REPEAT
/// Texture filters, numbered as glTF samplers (and GL) number them.
inline constexpr int kTextureFilterNearest = 9728;               ///< GL_NEAREST
inline constexpr int kTextureFilterLinear = 9729;                ///< GL_LINEAR
inline constexpr int kTextureFilterNearestMipmapNearest = 9984;  ///< GL_NEAREST_MIPMAP_NEAREST
inline constexpr int kTextureFilterLinearMipmapNearest = 9985;   ///< GL_LINEAR_MIPMAP_NEAREST
inline constexpr int kTextureFilterNearestMipmapLinear = 9986;   ///< GL_NEAREST_MIPMAP_LINEAR
inline constexpr int kTextureFilterLinearMipmapLinear = 9987;    ///< GL_LINEAR_MIPMAP_LINEAR

/// A decoded base-colour image with its sampler. Texels are 8-bit sRGB-encoded RGB as the file
/// holds them (glTF base-colour textures are sRGB); the renderer turns them into linear values
/// before filtering and shading (engine/mesh_texture.h: srgb_to_linear, texel_linear_rgb).
struct MeshTexture {
  std::string name;                       ///< "image N ('URI or name')", for messages
  int width = 0;                          ///< texels, 1..kMaxTextureSide
  int height = 0;                         ///< texels, 1..kMaxTextureSide
  std::vector<std::uint8_t> srgb_rgb;     ///< width * height * 3 bytes, row-major, row 0 at v = 0
  int wrap_s = kTextureWrapRepeat;        ///< along u: a kTextureWrap* value
  int wrap_t = kTextureWrapRepeat;        ///< along v: a kTextureWrap* value
  int mag_filter = kTextureFilterLinear;  ///< kTextureFilterNearest or ..Linear
  int min_filter = kTextureFilterLinearMipmapLinear;  ///< a kTextureFilter* value
};

/// The base colour of a part of a mesh (glTF pbrMetallicRoughness): factor * texture(uv).
struct MeshMaterial {
  Eigen::Vector3f base_color_factor{1.0f, 1.0f, 1.0f};  ///< linear RGB multiplier, 0..1 each
  int base_color_texture = -1;  ///< index into TriangleMesh::textures; -1 = the factor alone
};

/// A run of consecutive triangles that share one MeshMaterial (a glTF primitive).
struct MeshPart {
  std::size_t first_triangle = 0;  ///< index into TriangleMesh::triangles
  std::size_t triangle_count = 0;  ///< triangles in the run
  std::size_t material = 0;        ///< index into TriangleMesh::materials
};

/// Longest side of a mesh texture, texels (checked before the image is decoded).
inline constexpr int kMaxTextureSide = 8192;
/// Most texels all textures of one mesh may hold together: 64M, about 192 MB of RGB.
inline constexpr std::size_t kMaxMeshTexels = 64u << 20;

/// Indexed triangle mesh in the body frame (x forward, y left, z up), metres. A textured mesh
/// (a glTF with a base-colour texture) also has uvs, textures, materials and parts; for any
/// other mesh those four are empty and the renderer shades it with its RenderMaterial alone.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions_m;             ///< vertex positions, metres
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise vertex indices
  std::vector<std::string> load_warnings;  ///< what the loader reported but could read past
  /// Textured mesh: texture coordinates per vertex (glTF convention: u to the right, v down the
  /// image, (0, 0) the top-left corner of the first texel row), one per position; else empty.
  std::vector<Eigen::Vector2f> uvs;
  std::vector<MeshTexture> textures;    ///< textured mesh: the decoded base-colour images
  std::vector<MeshMaterial> materials;  ///< textured mesh: base colours, indexed by MeshPart
  /// Textured mesh: runs that cover `triangles` in order, each with its material; else empty.
  std::vector<MeshPart> parts;

  /// Axis-aligned lower bound of the vertices, metres; zero for an empty mesh.
  Eigen::Vector3f bounds_min() const {
    if (positions_m.empty()) return Eigen::Vector3f::Zero();
    Eigen::Vector3f lo = positions_m.front();
    for (const auto& p : positions_m) lo = lo.cwiseMin(p);
    return lo;
  }
  /// Axis-aligned upper bound of the vertices, metres; zero for an empty mesh.
  Eigen::Vector3f bounds_max() const {
    if (positions_m.empty()) return Eigen::Vector3f::Zero();
    Eigen::Vector3f hi = positions_m.front();
    for (const auto& p : positions_m) hi = hi.cwiseMax(p);
    return hi;
  }
};

/// Most vertices (and most triangles) a loaded mesh may hold: 20M, about 240 MB of positions.
inline constexpr std::size_t kMaxMeshVertices = 20'000'000;
/// Most glTF node visits while a scene is flattened: a node used by many parents is visited
/// once per use, so a small file whose nodes form a DAG can expand exponentially.
inline constexpr std::size_t kMaxGltfNodeVisits = 1'000'000;

/// Loads a mesh file: .gltf/.glb through tinygltf, anything else (OBJ, STL, PLY, DAE, ...) through
/// assimp. glTF's +Y-up, +Z-front axes are turned into vtr's x-forward, z-up body axes
/// (x = glTF z, y = glTF x, z = glTF y); other formats are taken as already z-up.
/// `scale` multiplies each axis after that. A glTF whose primitives' materials have a
/// pbrMetallicRoughness.baseColorTexture gives a textured mesh (TriangleMesh::parts) with each
/// primitive's baseColorFactor and texture (PNG, JPEG, ... decoded by stb_image from a bufferView,
/// a data: URI or a file beside the glTF). Throws InputError (file, no line) when the file is
/// missing, unreadable, malformed, holds no triangles, a vertex that is not finite (NaN, inf),
/// more than kMaxMeshVertices, or (glTF) a URI outside its folder, more than kMaxGltfNodeVisits
/// node visits, or a base-colour image that cannot be read or decoded, is larger than
/// kMaxTextureSide on a side or than kMaxMeshTexels in all (the message names the image);
/// key_path names the YAML key that asked. A path
/// "shipped:models/assets/NAME" reads the copy compiled into vtr (engine/shipped_files.h).
TriangleMesh load_mesh_file(const std::string& path, const Eigen::Vector3d& scale,
                            const std::string& key_path);

}  // namespace vtr
