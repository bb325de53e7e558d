#include "engine/render/mesh_closure.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <unordered_map>
#include <vector>

namespace vtr {

MeshClosure mesh_closure(const TriangleMesh& mesh) {
  // Weld on a grid of a millionth of the mesh's extent: a seam's two copies of a vertex differ
  // by rounding (sin 2 pi is not 0). A pair split across a cell boundary only leaves the mesh
  // "open", which is the safe answer.
  Eigen::AlignedBox3f box;
  for (const auto& p : mesh.positions_m) box.extend(p);
  const double cell =
      box.isEmpty() ? 1.0 : std::max(1e-9, 1e-6 * static_cast<double>(box.diagonal().maxCoeff()));
  std::map<std::array<std::int64_t, 3>, std::uint32_t> welded_ids;
  std::vector<std::uint32_t> weld(mesh.positions_m.size());
  for (std::size_t i = 0; i < mesh.positions_m.size(); ++i) {
    const auto& p = mesh.positions_m[i];
    const std::array<std::int64_t, 3> cell_index = {
        std::llround(p.x() / cell), std::llround(p.y() / cell), std::llround(p.z() / cell)};
    weld[i] =
        welded_ids.emplace(cell_index, static_cast<std::uint32_t>(welded_ids.size())).first->second;
  }
  // Directed edge (a, b) -> how many triangles run along it.
  std::unordered_map<std::uint64_t, int> directed;
  const auto key = [](std::uint32_t a, std::uint32_t b) {
    return (static_cast<std::uint64_t>(a) << 32) | b;
  };
  MeshClosure closure;
  for (const auto& t : mesh.triangles) {
    const std::uint32_t v[3] = {weld[t[0]], weld[t[1]], weld[t[2]]};
    if (v[0] == v[1] || v[1] == v[2] || v[2] == v[0]) continue;
    for (int k = 0; k < 3; ++k) ++directed[key(v[k], v[(k + 1) % 3])];
    const Eigen::Vector3d a = mesh.positions_m[t[0]].cast<double>();
    const Eigen::Vector3d b = mesh.positions_m[t[1]].cast<double>();
    const Eigen::Vector3d c = mesh.positions_m[t[2]].cast<double>();
    closure.signed_volume_m3 += a.dot(b.cross(c)) / 6.0;
  }
  closure.closed = !directed.empty();
  for (const auto& [edge, count] : directed) {
    const auto reverse = directed.find(key(static_cast<std::uint32_t>(edge & 0xffffffffu),
                                           static_cast<std::uint32_t>(edge >> 32)));
    if (count != 1 || reverse == directed.end() || reverse->second != 1) {
      closure.closed = false;
      break;
    }
  }
  return closure;
}

}  // namespace vtr
