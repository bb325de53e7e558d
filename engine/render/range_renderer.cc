#include "engine/render/range_renderer.h"
#include "interfaces/pinhole.h"

#include <cmath>
#include <stdexcept>

namespace vtr {

PinholeCamera pinhole_from_fov(int width, int height, double fov_horizontal_rad) {
  PinholeCamera c;
  c.width = width;
  c.height = height;
  c.fx = focal_length_px(width, fov_horizontal_rad);
  c.fy = c.fx;
  c.cx = width / 2.0;
  c.cy = height / 2.0;
  return c;
}

void IdealRangeImage::resize(int new_width, int new_height, std::uint32_t channels) {
  width = new_width;
  height = new_height;
  const auto n = static_cast<std::size_t>(new_width) * static_cast<std::size_t>(new_height);
  range_m.resize(n);
  cos_incidence.resize(n);
  material_index.resize(n);
  object_id.resize(n);
  const auto size_if = [&](std::vector<float>& buffer, std::uint32_t bit, std::size_t per_pixel) {
    buffer.resize((channels & bit) != 0 ? n * per_pixel : 0);
  };
  size_if(color_rgb, kRenderColor, 3);
  size_if(ir_radiance, kRenderIrRadiance, 1);
  size_if(normal_optical, kRenderNormal, 3);
  size_if(depth_z_m, kRenderDepth, 1);
}

std::size_t RangeRenderer::add_view(const RenderViewRequest& request) {
  if ((request.channels & ~kRangeSensorChannels) != 0 || request.layers != 1) {
    throw std::invalid_argument("this renderer draws one-layer range views only");
  }
  return add_camera(request.camera);
}

void RangeRenderer::render_layers(std::size_t view, const Eigen::Isometry3d* X_WC,
                                  IdealRangeImage* const* out, int layers) {
  for (int i = 0; i < layers; ++i) render(view, X_WC[i], *out[i]);
}

std::size_t PlacedObjectRenderer::add_object(std::size_t mesh, std::uint32_t object_id,
                                             std::uint16_t material_index) {
  objects_.push_back({mesh, object_id, material_index, Eigen::Isometry3d::Identity()});
  return objects_.size() - 1;
}

void PlacedObjectRenderer::set_object_pose(std::size_t object, const Eigen::Isometry3d& X_WO) {
  objects_[object].X_WO = X_WO;
}

BoundingSphere bounding_sphere(const TriangleMesh& mesh) {
  BoundingSphere s;
  if (mesh.positions_m.empty()) return s;
  s.centre = 0.5 * (mesh.bounds_min() + mesh.bounds_max()).cast<double>();
  for (const auto& p : mesh.positions_m) {
    s.radius_m = std::max(s.radius_m, (p.cast<double>() - s.centre).norm());
  }
  return s;
}

bool sphere_in_frustum(const PinholeCamera& camera, const Eigen::Vector3d& c, double r) {
  if (c.z() + r < camera.near_m) return false;
  if (c.norm() - r > camera.far_m) return false;
  // Side planes through the optical centre: x >= a z (left), x <= b z (right), same for y.
  const double left = -camera.cx / camera.fx, right = (camera.width - camera.cx) / camera.fx;
  const double top = -camera.cy / camera.fy, bottom = (camera.height - camera.cy) / camera.fy;
  const auto outside = [&](const Eigen::Vector3d& normal) {
    return normal.normalized().dot(c) < -r;
  };
  return !(outside({1, 0, -left}) || outside({-1, 0, right}) || outside({0, 1, -top}) ||
           outside({0, -1, bottom}));
}

}  // namespace vtr
