#include "pipelines/lidar_dataset_sample.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "models/drogue_target.h"
#include "perception/lidar_point_cloud.h"
#include "perception/pixel_projection.h"
#include "sensors/lidar_frame_io.h"

namespace vtr {
namespace {

constexpr double kTwoPi = 6.283185307179586;

Eigen::Isometry3d frame_pose(const FlashLidarFrame& f) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = Eigen::Quaterniond(f.q_WS_wxyz[0], f.q_WS_wxyz[1], f.q_WS_wxyz[2], f.q_WS_wxyz[3])
                   .normalized()
                   .toRotationMatrix();
  X.translation() = Eigen::Vector3d(f.p_WS_m[0], f.p_WS_m[1], f.p_WS_m[2]);
  return X;
}

// Point of a ring in the drogue frame: axial offset along +x, radius r at angle theta.
Eigen::Vector3d ring_point(const DrogueRing& ring, double radius, double theta) {
  return {ring.axial_offset_m, radius * std::cos(theta), radius * std::sin(theta)};
}

// True when pixel (u, v) lies in the image; sets its row-major index.
bool pixel_index(const FlashLidarFrame& f, const Eigen::Vector2d& uv, std::size_t& index) {
  if (!std::isfinite(uv.x()) || !std::isfinite(uv.y())) return false;
  const int col = static_cast<int>(std::floor(uv.x())), row = static_cast<int>(std::floor(uv.y()));
  if (col < 0 || row < 0 || col >= f.width || row >= f.height) return false;
  index = f.index(row, col);
  return true;
}

ObjectLabel drogue_label(const FlashLidarFrame& f, const FlashLidarTruth& truth,
                         const Eigen::Isometry3d& X_SW, const World& world,
                         const EntitySpec& entity, const DrogueTarget& target) {
  ObjectLabel label;
  label.name = entity.name;
  label.category = entity.model;
  for (std::size_t b = 0; b < world.body_count(); ++b) {
    const std::string& name = world.body_name(b);
    if (name == entity.name || name.rfind(entity.name + "/", 0) == 0)
      label.ids.push_back(static_cast<std::uint32_t>(b + 1));
  }
  const Eigen::Isometry3d X_SO = X_SW * world.state(target.body).pose();
  label.X_SO = X_SO;
  label.centre_S_m = X_SO.translation();
  label.centre_px = project_to_pixel(f, label.centre_S_m);

  // Mask, pixel count and tight box of the object's pixels.
  int x0 = f.width, y0 = f.height, x1 = -1, y1 = -1;
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      const std::uint32_t id = truth.object_id[f.index(row, col)];
      if (std::find(label.ids.begin(), label.ids.end(), id) == label.ids.end()) continue;
      ++label.pixel_count;
      x0 = std::min(x0, col), y0 = std::min(y0, row), x1 = std::max(x1, col),
      y1 = std::max(y1, row);
    }
  }
  if (label.pixel_count > 0) label.bbox_xywh = std::array<int, 4>{x0, y0, x1 - x0 + 1, y1 - y0 + 1};

  // Ring radii in pixels (mean distance of the projected outer edge from the projected ring
  // centre) and the visible fraction of points along the band centre lines.
  nlohmann::json radii_px = nlohmann::json::array(), radii_m = nlohmann::json::array();
  std::size_t sampled = 0, visible = 0;
  for (const DrogueRing& ring : target.rings) {
    const Eigen::Vector2d centre = project_to_pixel(f, X_SO * ring_point(ring, 0.0, 0.0));
    double sum = 0.0;
    int count = 0;
    const double mid = 0.5 * (ring.outer_radius_m + ring.inner_radius_m);
    for (int k = 0; k < kVisibilitySamplesPerRing; ++k) {
      const double theta = kTwoPi * k / kVisibilitySamplesPerRing;
      const Eigen::Vector2d edge =
          project_to_pixel(f, X_SO * ring_point(ring, ring.outer_radius_m, theta));
      if (std::isfinite(edge.x())) sum += (edge - centre).norm(), ++count;
      const Eigen::Vector3d p_S = X_SO * ring_point(ring, mid, theta);
      std::size_t i = 0;
      ++sampled;
      if (!pixel_index(f, project_to_pixel(f, p_S), i)) continue;
      // Unoccluded when the pixel sees the drogue itself (its own rods do not hide it, as in BOP's
      // visib_fract) or nothing nearer than the ring point (the pixel centre may pass beside a
      // thin band and hit the background: that is not an occlusion).
      const float seen = truth.ideal_range_m[i];
      const bool own =
          std::find(label.ids.begin(), label.ids.end(), truth.object_id[i]) != label.ids.end();
      if (own || !std::isfinite(seen) || seen >= p_S.norm() - 0.05) ++visible;
    }
    radii_px.push_back(count > 0 ? nlohmann::json(sum / count) : nlohmann::json());
    radii_m.push_back(ring.outer_radius_m);
  }
  label.visible_fraction = sampled > 0 ? static_cast<double>(visible) / sampled : 0.0;
  label.extra["ring_radii_px"] = radii_px;
  label.extra["ring_radii_m"] = radii_m;
  return label;
}

}  // namespace

DatasetSample lidar_dataset_sample(const FlashLidarFrame& f, const FlashLidarTruth& truth,
                                   const std::string& sensor, const World& world,
                                   const Scenario& scenario) {
  DatasetSample s;
  s.frame = f.sequence;
  s.stamp_s = f.stamp_s;
  s.sensor = sensor;
  s.sensor_type = "flash_lidar";
  s.K = f.K;
  s.distortion = f.distortion;
  s.X_WS = frame_pose(f);
  s.channels.push_back({"range", "m", f.height, f.width, lidar_range_image(f), {}});
  s.channels.push_back({"intensity", "counts", f.height, f.width, lidar_intensity_image(f), {}});
  s.channels.push_back({"ideal_range", "m", f.height, f.width, truth.ideal_range_m, {}});
  s.channels.push_back({"object_id", "id", f.height, f.width, {}, truth.object_id});
  for (int row = 0; row < f.height; ++row) {
    for (int col = 0; col < f.width; ++col) {
      const std::size_t i = f.index(row, col);
      if (!f.is_valid(i)) continue;
      s.points_S_m.push_back(static_cast<double>(f.range_m[i]) * lidar_pixel_ray(row, col, f));
      s.point_intensity.push_back(f.intensity_counts[i]);
    }
  }
  std::set<std::uint32_t> seen;
  for (std::uint32_t id : truth.object_id)
    if (id > 0) seen.insert(id);
  for (std::uint32_t id : seen)
    if (id - 1 < world.body_count()) s.object_names[std::to_string(id)] = world.body_name(id - 1);
  const Eigen::Isometry3d X_SW = s.X_WS.inverse();
  for (const EntitySpec& entity : scenario.entities) {
    const auto target = world.port<DrogueTarget>(entity.name);
    if (target) s.objects.push_back(drogue_label(f, truth, X_SW, world, entity, *target));
  }
  return s;
}

}  // namespace vtr
