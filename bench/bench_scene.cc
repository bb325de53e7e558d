#include "bench/bench_scene.h"

#include <cmath>
#include <cstdlib>

#include "engine/mesh_primitives.h"
#include "interfaces/units.h"

namespace vtr::bench {
namespace {

constexpr int kClutterObjects = 16;

// MA-3-sized drogue: a 0.61 m canopy ring, a cone of struts and a centre body, 2,736 triangles.
TriangleMesh drogue_mesh() {
  TriangleMesh m;
  const Eigen::Isometry3d I = Eigen::Isometry3d::Identity();
  append_mesh(m, make_annulus_mesh(0.25, 0.305, 0.1, 96), I);
  Eigen::Isometry3d body = Eigen::Isometry3d::Identity();
  body.translation() = Eigen::Vector3d(0, 0, 0.6);
  append_mesh(m, make_cylinder_mesh(0.12, 0.4, 48), body);
  append_mesh(m, make_sphere_mesh(0.15, 24), body);
  for (int k = 0; k < 12; ++k) {  // struts from the ring to the body
    const double a = 2 * kPi * k / 12;
    Eigen::Isometry3d strut = Eigen::Isometry3d::Identity();
    strut.translation() = Eigen::Vector3d(0.2 * std::cos(a), 0.2 * std::sin(a), 0.3);
    strut.linear() = (Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()) *
                      Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitY()))
                         .toRotationMatrix();
    append_mesh(m, make_cylinder_mesh(0.01, 0.62, 16), strut);
  }
  return m;
}

}  // namespace

BenchScene make_bench_scene(const std::string& name, std::size_t triangles) {
  BenchScene scene;
  scene.name = name;
  BenchObject drogue{drogue_mesh(), Eigen::Isometry3d::Identity()};
  drogue.X_WO.translation() = Eigen::Vector3d(10, 0, 0);
  // The canopy axis along the line of sight (object z -> world -x).
  drogue.X_WO.linear() = Eigen::AngleAxisd(-kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  scene.triangles = drogue.mesh.triangles.size();
  scene.objects.push_back(std::move(drogue));
  const double per_object = triangles > scene.triangles
                                ? static_cast<double>(triangles - scene.triangles) / kClutterObjects
                                : 0.0;
  // A UV sphere of s segments has s (s - 2) triangles.
  const int segments =
      std::max(4, 2 * static_cast<int>(std::lround((1 + std::sqrt(1 + per_object)) / 2)));
  constexpr double kOffAxis = 10.0 * kPi / 180, kSubtended = 2.5 * kPi / 180;
  for (int k = 0; k < kClutterObjects; ++k) {
    const double around = 2 * kPi * (k + 0.5) / kClutterObjects;
    const double distance = 20.0 + 20.0 * k / (kClutterObjects - 1);
    const Eigen::Vector3d direction(std::cos(kOffAxis), std::sin(kOffAxis) * std::cos(around),
                                    std::sin(kOffAxis) * std::sin(around));
    BenchObject clutter{make_sphere_mesh(distance * std::sin(kSubtended), segments),
                        Eigen::Isometry3d::Identity()};
    clutter.X_WO.translation() = distance * direction;
    scene.triangles += clutter.mesh.triangles.size();
    scene.objects.push_back(std::move(clutter));
  }
  return scene;
}

const std::vector<BenchScene>& bench_scenes() {
  static const std::vector<BenchScene> scenes = {make_bench_scene("10k", 10000),
                                                 make_bench_scene("50k", 50000),
                                                 make_bench_scene("500k", 500000)};
  return scenes;
}

const std::vector<BenchView>& bench_views() {
  static const std::vector<BenchView> views = {
      {"lidar_32x128_15deg", 128, 32, 15, true},      {"lidar_128x128_30deg", 128, 128, 30, true},
      {"lidar_128x128_9deg", 128, 128, 9, true},      {"depth_640x480_60deg", 640, 480, 60, false},
      {"depth_1280x960_60deg", 1280, 960, 60, false},
  };
  return views;
}

double vertical_fov_deg(const BenchView& view) {
  const double half_h = view.fov_h_deg * kPi / 360;
  return 360 / kPi * std::atan(std::tan(half_h) * view.height / view.width);
}

PinholeCamera bench_pinhole(const BenchView& view) {
  PinholeCamera c = pinhole_from_fov(view.width, view.height, view.fov_h_deg * kPi / 180.0);
  c.near_m = 0.05;
  c.far_m = 200;
  return c;
}

Eigen::Isometry3d bench_camera_pose() {
  Eigen::Isometry3d X_WC = Eigen::Isometry3d::Identity();
  X_WC.linear() << 0, 0, 1, -1, 0, 0, 0, -1, 0;
  return X_WC;
}

double range_from_depth(const PinholeCamera& camera, double u, double v, double depth_m) {
  const double x = (u - camera.cx) / camera.fx, y = (v - camera.cy) / camera.fy;
  return depth_m * std::sqrt(1 + x * x + y * y);
}

void register_render_cases(const std::string& lidar_family, RenderCase lidar_case,
                           const std::string& depth_family, RenderCase depth_case) {
  for (const BenchView& view : bench_views()) {
    const RenderCase run = view.lidar ? lidar_case : depth_case;
    if (run == nullptr) continue;
    for (const BenchScene& scene : bench_scenes()) {
      const std::string name =
          (view.lidar ? lidar_family : depth_family) + "/" + view.name + "/" + scene.name;
      benchmark::RegisterBenchmark(name.c_str(), run, &view, &scene)
          ->Unit(benchmark::kMicrosecond)
          ->UseRealTime();
    }
  }
}

int run_benchmarks(int argc, char** argv) {
  const char* threads = std::getenv("LP_NUM_THREADS");
  benchmark::AddCustomContext("LP_NUM_THREADS", threads ? threads : "(unset)");
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

const std::vector<EoView>& eo_views() {
  static const std::vector<EoView> views = {{"eo_1280x960_56deg", 1280, 960},
                                            {"eo_640x480_56deg", 640, 480}};
  return views;
}

}  // namespace vtr::bench
