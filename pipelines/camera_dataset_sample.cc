#include "pipelines/camera_dataset_sample.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace vtr {
namespace {

// Keeps the part of polygon `in` (optical frame) on the side `sign * (z - plane) >= 0`.
std::vector<Eigen::Vector3d> clip_z(const std::vector<Eigen::Vector3d>& in, double plane,
                                    double sign) {
  std::vector<Eigen::Vector3d> out;
  for (std::size_t i = 0; i < in.size(); ++i) {
    const Eigen::Vector3d& a = in[i];
    const Eigen::Vector3d& b = in[(i + 1) % in.size()];
    const double da = sign * (a.z() - plane), db = sign * (b.z() - plane);
    if (da >= 0) out.push_back(a);
    if ((da >= 0) != (db >= 0)) out.push_back(a + (b - a) * (da / (da - db)));
  }
  return out;
}

// Marks the canvas pixels whose centres lie in triangle (a, b, c) (pixel coordinates).
void fill_triangle(Eigen::Vector2d a, Eigen::Vector2d b, Eigen::Vector2d c, int width, int height,
                   std::vector<std::uint8_t>& canvas) {
  const auto cross = [](const Eigen::Vector2d& o, const Eigen::Vector2d& p,
                        const Eigen::Vector2d& q) {
    return (p.x() - o.x()) * (q.y() - o.y()) - (p.y() - o.y()) * (q.x() - o.x());
  };
  double area = cross(a, b, c);
  if (!(std::abs(area) > 1e-12)) return;  // degenerate (or NaN)
  if (area < 0) std::swap(b, c), area = -area;
  // Canvas pixel centres: u in [-width, 2 width), v in [-height, 2 height).
  const double u0 = std::max(std::ceil(std::min({a.x(), b.x(), c.x()})), -1.0 * width);
  const double u1 = std::min(std::floor(std::max({a.x(), b.x(), c.x()})), 2.0 * width - 1);
  const double v0 = std::max(std::ceil(std::min({a.y(), b.y(), c.y()})), -1.0 * height);
  const double v1 = std::min(std::floor(std::max({a.y(), b.y(), c.y()})), 2.0 * height - 1);
  const int canvas_width = 3 * width;
  for (double v = v0; v <= v1; ++v) {
    for (double u = u0; u <= u1; ++u) {
      const Eigen::Vector2d p(u, v);
      if (cross(a, b, p) < 0 || cross(b, c, p) < 0 || cross(c, a, p) < 0) continue;
      const auto row = static_cast<std::size_t>(v + height);
      const auto col = static_cast<std::size_t>(u + width);
      canvas[row * canvas_width + col] = 1;
    }
  }
}

bool all_zero(const Eigen::Matrix<double, 5, 1>& d) {
  return (d.array() == 0.0).all();
}

// OpenCV's projection (k1 k2 p1 p2 k3) of p_S; NaN behind the camera.
Eigen::Vector2d project_opencv(const Eigen::Matrix3d& K, const Eigen::Matrix<double, 5, 1>& d,
                               const Eigen::Vector3d& p_S) {
  if (!(p_S.z() > 0)) return {std::nan(""), std::nan("")};
  const double x = p_S.x() / p_S.z(), y = p_S.y() / p_S.z();
  const double r2 = x * x + y * y;
  const double radial = 1 + d[0] * r2 + d[1] * r2 * r2 + d[4] * r2 * r2 * r2;
  const double xd = x * radial + 2 * d[2] * x * y + d[3] * (r2 + 2 * x * x);
  const double yd = y * radial + d[2] * (r2 + 2 * y * y) + 2 * d[3] * x * y;
  return {K(0, 0) * xd + K(0, 1) * yd + K(0, 2), K(1, 1) * yd + K(1, 2)};
}

// One camera image as a dataset image (file suffix NAME).
DatasetImage dataset_image(const std::string& name, const CameraImage& c) {
  DatasetImage image;
  image.name = name;
  image.unit = c.bit_depth == 16 ? "counts" : "sRGB";
  image.rows = c.height;
  image.cols = c.width;
  image.channels = c.channels;
  image.bit_depth = c.bit_depth;
  image.u8 = c.pixels8;
  image.u16 = c.pixels16;
  return image;
}

// The right camera of a pair, in OpenCV's stereoCalibrate convention (X_right = R X_left + T).
nlohmann::json stereo_extra(const StereoCameraFrame& f) {
  const StereoCalibration& cal = f.calibration;
  nlohmann::json K2 = nlohmann::json::array(), R = K2, T = K2, D2 = K2;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) K2.push_back(cal.K2(r, c)), R.push_back(cal.R(r, c));
  for (int i = 0; i < 3; ++i) T.push_back(cal.T[i]);
  for (int i = 0; i < 5; ++i) D2.push_back(cal.D2[i]);
  return {{"baseline_m", cal.T.norm()}, {"K_right", K2},       {"distortion_right_opencv", D2},
          {"R_right_left", R},          {"T_right_left_m", T}, {"t_right_s", f.stamp_right_s}};
}

}  // namespace

std::vector<CameraLabelledEntity> camera_labelled_entities(const World& world,
                                                           const Scenario& scenario,
                                                           const std::string& mount_entity) {
  const std::string mount = mount_entity.substr(0, mount_entity.find('/'));
  std::vector<CameraLabelledEntity> out;
  for (const EntitySpec& entity : scenario.entities) {
    if (entity.name == mount) continue;
    if (entity.shape && entity.shape->kind == ShapeSpec::Kind::kPlane) continue;
    CameraLabelledEntity e;
    e.name = entity.name;
    e.category = entity.model.empty() ? "shape" : entity.model;
    std::vector<std::size_t> bodies;
    for (std::size_t b = 0; b < world.body_count(); ++b) {
      const std::string& name = world.body_name(b);
      if (name == entity.name || name.rfind(entity.name + "/", 0) == 0) bodies.push_back(b);
    }
    if (bodies.empty()) continue;
    e.body = bodies.front();
    for (std::size_t b : bodies)
      if (world.body_name(b) == entity.name) e.body = b;
    auto model = std::make_shared<TriangleMesh>();
    const Eigen::Isometry3d X_OW = world.state(e.body).pose().inverse();
    for (std::size_t b : bodies) {
      e.ids.push_back(static_cast<std::uint32_t>(b + 1));
      const std::shared_ptr<const TriangleMesh>& mesh = world.body_visual(b);
      if (!mesh || mesh->triangles.empty()) continue;
      const Eigen::Isometry3d X_OB = X_OW * world.state(b).pose();
      const auto base = static_cast<std::uint32_t>(model->positions_m.size());
      for (const Eigen::Vector3f& p : mesh->positions_m)
        model->positions_m.push_back((X_OB * p.cast<double>()).cast<float>());
      for (const auto& t : mesh->triangles)
        model->triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    if (model->triangles.empty()) continue;
    e.model_O = std::move(model);
    out.push_back(std::move(e));
  }
  return out;
}

MeshSilhouette mesh_silhouette(const TriangleMesh& mesh_O, const Eigen::Isometry3d& X_SO,
                               const std::array<double, 9>& K, int width, int height, double near_m,
                               double far_m) {
  const int canvas_width = 3 * width, canvas_height = 3 * height;
  std::vector<std::uint8_t> canvas(static_cast<std::size_t>(canvas_width) * canvas_height, 0);
  std::vector<Eigen::Vector3d> points;
  points.reserve(mesh_O.positions_m.size());
  for (const Eigen::Vector3f& p : mesh_O.positions_m) points.push_back(X_SO * p.cast<double>());
  const auto project = [&K](const Eigen::Vector3d& p) {
    const double x = p.x() / p.z(), y = p.y() / p.z();
    return Eigen::Vector2d(K[0] * x + K[1] * y + K[2], K[4] * y + K[5]);
  };
  for (const auto& t : mesh_O.triangles) {
    std::vector<Eigen::Vector3d> polygon = {points[t[0]], points[t[1]], points[t[2]]};
    const bool inside = std::all_of(polygon.begin(), polygon.end(), [&](const auto& p) {
      return p.z() >= near_m && p.z() <= far_m;
    });
    if (!inside) {
      polygon = clip_z(clip_z(polygon, near_m, 1.0), far_m, -1.0);
      if (polygon.size() < 3) continue;
    }
    const Eigen::Vector2d first = project(polygon[0]);
    for (std::size_t i = 1; i + 1 < polygon.size(); ++i)
      fill_triangle(first, project(polygon[i]), project(polygon[i + 1]), width, height, canvas);
  }
  MeshSilhouette s;
  s.mask.assign(static_cast<std::size_t>(width) * height, 0);
  int x0 = std::numeric_limits<int>::max(), y0 = x0, x1 = std::numeric_limits<int>::min(), y1 = x1;
  for (int row = 0; row < canvas_height; ++row) {
    for (int col = 0; col < canvas_width; ++col) {
      if (canvas[static_cast<std::size_t>(row) * canvas_width + col] == 0) continue;
      ++s.pixel_count;
      const int x = col - width, y = row - height;
      x0 = std::min(x0, x), y0 = std::min(y0, y), x1 = std::max(x1, x), y1 = std::max(y1, y);
      if (x >= 0 && x < width && y >= 0 && y < height)
        s.mask[static_cast<std::size_t>(y) * width + x] = 1;
    }
  }
  if (s.pixel_count > 0) s.bbox_xywh = std::array<int, 4>{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
  return s;
}

DatasetSample camera_dataset_sample(const StereoCameraFrame& f, const CameraTruth& truth,
                                    const std::string& sensor,
                                    const std::vector<CameraLabelledEntity>& entities,
                                    const World& world, double near_m, double far_m) {
  const int width = truth.width, height = truth.height;
  const StereoCalibration& cal = f.calibration;
  DatasetSample s;
  s.frame = f.sequence;
  s.stamp_s = f.stamp_s;
  s.sensor = sensor;
  s.sensor_type = "camera";
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) s.K[static_cast<std::size_t>(3 * r + c)] = cal.K1(r, c);
  s.distortion = {cal.D1[0], cal.D1[1]};
  s.distortion_opencv =
      std::array<double, 5>{cal.D1[0], cal.D1[1], cal.D1[2], cal.D1[3], cal.D1[4]};
  s.X_WS.linear() =
      Eigen::Quaterniond(f.q_WS_wxyz[0], f.q_WS_wxyz[1], f.q_WS_wxyz[2], f.q_WS_wxyz[3])
          .normalized()
          .toRotationMatrix();
  s.X_WS.translation() = Eigen::Vector3d(f.p_WS_m[0], f.p_WS_m[1], f.p_WS_m[2]);
  s.has_point_cloud = false;
  s.images.push_back(dataset_image("left", f.left));
  if (f.stereo) s.images.push_back(dataset_image("right", f.right));
  std::vector<float> depth = truth.depth_z_m;
  for (float& z : depth)
    if (!(z > 0.0f)) z = std::numeric_limits<float>::quiet_NaN();
  s.channels.push_back({"depth", "m", height, width, std::move(depth), {}});
  s.channels.push_back({"object_id", "id", height, width, {}, truth.object_id});
  s.extra = {{"band", f.band},
             {"width", width},
             {"height", height},
             {"K_convention", "OpenCV: pixel centres at integer coordinates"}};
  if (f.stereo) s.extra["stereo"] = stereo_extra(f);

  std::set<std::uint32_t> seen;
  for (std::uint32_t id : truth.object_id)
    if (id > 0) seen.insert(id);
  for (std::uint32_t id : seen)
    if (id - 1 < world.body_count()) s.object_names[std::to_string(id)] = world.body_name(id - 1);

  const bool pinhole = all_zero(cal.D1);
  const Eigen::Isometry3d X_SW = s.X_WS.inverse();
  for (const CameraLabelledEntity& e : entities) {
    ObjectLabel label;
    label.name = e.name;
    label.category = e.category;
    label.ids = e.ids;
    // The body at the left exposure (a skewed pair is published at its right image's time).
    const Eigen::Isometry3d X_WO = e.body < truth.body_poses_W.size() ? truth.body_poses_W[e.body]
                                                                      : world.state(e.body).pose();
    label.X_SO = X_SW * X_WO;
    label.centre_S_m = label.X_SO.translation();
    label.centre_px = project_opencv(cal.K1, cal.D1, label.centre_S_m);
    label.model_O = e.model_O;
    int x0 = width, y0 = height, x1 = -1, y1 = -1;
    for (int row = 0; row < height; ++row) {
      for (int col = 0; col < width; ++col) {
        const std::uint32_t id = truth.object_id[static_cast<std::size_t>(row) * width + col];
        if (std::find(e.ids.begin(), e.ids.end(), id) == e.ids.end()) continue;
        ++label.pixel_count;
        x0 = std::min(x0, col), y0 = std::min(y0, row), x1 = std::max(x1, col),
        y1 = std::max(y1, row);
      }
    }
    if (label.pixel_count > 0)
      label.bbox_xywh = std::array<int, 4>{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
    if (pinhole) {
      MeshSilhouette silhouette =
          mesh_silhouette(*e.model_O, label.X_SO, s.K, width, height, near_m, far_m);
      label.silhouette_pixel_count = silhouette.pixel_count;
      label.silhouette_bbox_xywh = silhouette.bbox_xywh;
      label.silhouette = std::move(silhouette.mask);
      label.visible_fraction =
          silhouette.pixel_count == 0
              ? 0.0
              : std::min(1.0, static_cast<double>(label.pixel_count) / silhouette.pixel_count);
    } else {
      label.visible_fraction = std::numeric_limits<double>::quiet_NaN();
    }
    s.objects.push_back(std::move(label));
  }
  return s;
}

}  // namespace vtr
