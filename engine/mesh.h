// The one triangle-mesh type shared by physics collision shapes and the renderer.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace vtr {

/// Indexed triangle mesh in the body frame (x forward, y left, z up), metres.
struct TriangleMesh {
  std::vector<Eigen::Vector3f> positions_m;             ///< vertex positions, metres
  std::vector<std::array<std::uint32_t, 3>> triangles;  ///< counter-clockwise vertex indices
  std::vector<std::string> load_warnings;  ///< what the loader reported but could read past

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
/// `scale` multiplies each axis after that. Throws InputError (file, no line) when the file is
/// missing, unreadable, malformed, holds no triangles, a vertex that is not finite (NaN, inf),
/// more than kMaxMeshVertices, or (glTF) a URI outside its folder or more than
/// kMaxGltfNodeVisits node visits; key_path names the YAML key that asked. A path
/// "shipped:models/assets/NAME" reads the copy compiled into vtr (engine/shipped_files.h).
TriangleMesh load_mesh_file(const std::string& path, const Eigen::Vector3d& scale,
                            const std::string& key_path);

}  // namespace vtr
