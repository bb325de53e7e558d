#include "pipelines/entity_surface.h"

#include <array>

#include "engine/input_error.h"
#include "perception/cloud_registration.h"

namespace vtr {

std::size_t entity_root_body(const World& world, const std::string& entity,
                             const std::string& who) {
  if (const auto body = world.find_body(entity)) return *body;
  for (std::size_t i = 0; i < world.body_count(); ++i) {
    if (world.body_name(i).rfind(entity + "/", 0) == 0) return i;
  }
  throw RunFailure(who + ": entity '" + entity + "' has no body in the world");
}

std::vector<Eigen::Vector3d> entity_surface_points(const World& world, const std::string& entity,
                                                   std::size_t root, std::size_t count,
                                                   std::uint64_t seed, const std::string& who) {
  std::vector<Eigen::Vector3d> vertices;
  std::vector<std::array<int, 3>> triangles;
  const Eigen::Isometry3d X_RW = world.state(root).pose().inverse();
  for (std::size_t i = 0; i < world.body_count(); ++i) {
    const std::string& body = world.body_name(i);
    if (body != entity && body.rfind(entity + "/", 0) != 0) continue;
    const auto& mesh = world.body_visual(i);
    if (!mesh) continue;
    const Eigen::Isometry3d X_RB = X_RW * world.state(i).pose();
    const int base = static_cast<int>(vertices.size());
    for (const auto& p : mesh->positions_m) vertices.push_back(X_RB * p.cast<double>());
    for (const auto& t : mesh->triangles) {
      triangles.push_back({base + static_cast<int>(t[0]), base + static_cast<int>(t[1]),
                           base + static_cast<int>(t[2])});
    }
  }
  if (triangles.empty()) throw RunFailure(who + ": '" + entity + "' has no visual mesh");
  return sample_mesh_surface(vertices, triangles, count, seed);
}

}  // namespace vtr
