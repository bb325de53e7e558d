#include "engine/render/raycast_range_renderer.h"

#include <cmath>
#include <limits>

namespace vtr {
namespace {

class RaycastRangeRenderer final : public PlacedObjectRenderer {
 public:
  std::size_t add_mesh(const TriangleMesh& mesh) override {
    meshes_.push_back(mesh);
    bounds_.push_back(bounding_sphere(mesh));
    return meshes_.size() - 1;
  }
  std::size_t add_camera(const PinholeCamera& camera) override {
    cameras_.push_back(camera);
    return cameras_.size() - 1;
  }

  void render(std::size_t camera_index, const Eigen::Isometry3d& X_WC,
              IdealRangeImage& out) override {
    const PinholeCamera& c = cameras_[camera_index];
    out.resize(c.width, c.height);
    std::fill(out.range_m.begin(), out.range_m.end(), 0.f);
    std::fill(out.cos_incidence.begin(), out.cos_incidence.end(), 0.f);
    std::fill(out.material_index.begin(), out.material_index.end(), 0);
    std::fill(out.object_id.begin(), out.object_id.end(), 0u);
    std::vector<double> best(out.range_m.size(), std::numeric_limits<double>::infinity());
    stats_ = {};
    const Eigen::Isometry3d X_CW = X_WC.inverse();
    for (const PlacedObject& object : objects_) {
      const Eigen::Isometry3d X_CO = X_CW * object.X_WO;
      const BoundingSphere& b = bounds_[object.mesh];
      if (!sphere_in_frustum(c, X_CO * b.centre, b.radius_m)) {
        ++stats_.objects_culled;
        continue;
      }
      ++stats_.objects_drawn;
      const TriangleMesh& mesh = meshes_[object.mesh];
      for (const auto& t : mesh.triangles) {
        const Eigen::Vector3d a = X_CO * mesh.positions_m[t[0]].cast<double>();
        const Eigen::Vector3d e1 = X_CO * mesh.positions_m[t[1]].cast<double>() - a;
        const Eigen::Vector3d e2 = X_CO * mesh.positions_m[t[2]].cast<double>() - a;
        const Eigen::Vector3d normal = e1.cross(e2).normalized();
        for (int row = 0; row < c.height; ++row) {
          for (int col = 0; col < c.width; ++col) {
            const Eigen::Vector3d d =
                Eigen::Vector3d((col + 0.5 - c.cx) / c.fx, (row + 0.5 - c.cy) / c.fy, 1.0)
                    .normalized();
            // Moller-Trumbore ray/triangle intersection.
            const Eigen::Vector3d p = d.cross(e2);
            const double det = e1.dot(p);
            if (std::abs(det) < 1e-15) continue;
            const double inv = 1.0 / det;
            const double u = -a.dot(p) * inv;
            if (u < 0.0 || u > 1.0) continue;
            const Eigen::Vector3d q = (-a).cross(e1);
            const double v = d.dot(q) * inv;
            if (v < 0.0 || u + v > 1.0) continue;
            const double range = e2.dot(q) * inv;
            const std::size_t i = static_cast<std::size_t>(row) * c.width + col;
            if (range <= 0.0 || range * d.z() < c.near_m || range >= best[i]) continue;
            best[i] = range;
            out.range_m[i] = static_cast<float>(range);
            out.cos_incidence[i] = static_cast<float>(std::abs(normal.dot(d)));
            out.material_index[i] = object.material_index;
            out.object_id[i] = object.object_id;
          }
        }
      }
    }
  }

 private:
  std::vector<TriangleMesh> meshes_;
  std::vector<BoundingSphere> bounds_;
  std::vector<PinholeCamera> cameras_;
};

}  // namespace

std::unique_ptr<RangeRenderer> make_raycast_range_renderer() {
  return std::make_unique<RaycastRangeRenderer>();
}

}  // namespace vtr
