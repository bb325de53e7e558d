// The rendering benchmarks' shared cases: three scene sizes and five views, so that vtr, the
// bare OSMesa floor and the MuJoCo peer draw the same triangles from the same pose.
#pragma once

#include <benchmark/benchmark.h>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/render/range_renderer.h"

namespace vtr::bench {

/// One placed mesh of a benchmark scene.
struct BenchObject {
  TriangleMesh mesh;       ///< object-frame triangles, metres
  Eigen::Isometry3d X_WO;  ///< object pose in the world
};

/// A benchmark scene: a drogue 10 m ahead on the sensor's axis and 16 clutter spheres in a ring
/// 10 deg off the axis, 20-40 m out, each subtending at most 2.5 deg. A 30 deg view sees all of
/// it; the 9 deg view sees only the drogue, the 15 x 3.75 deg strip also the edges of 4 spheres.
struct BenchScene {
  std::string name;  ///< "10k", "50k" or "500k"
  std::vector<BenchObject> objects;
  std::size_t triangles = 0;  ///< total over all objects
};

/// The scene with about `triangles` triangles (at least the drogue's 2,736).
BenchScene make_bench_scene(const std::string& name, std::size_t triangles);

/// The three benchmark scenes: ~10k, ~50k and ~500k triangles.
const std::vector<BenchScene>& bench_scenes();

/// One view: a resolution and a horizontal field of view (square pixels).
struct BenchView {
  std::string name;      ///< e.g. "lidar_128x128_30deg"
  int width = 0;         ///< pixels
  int height = 0;        ///< pixels
  double fov_h_deg = 0;  ///< horizontal field of view, degrees
  bool lidar = false;    ///< a flash-LiDAR frame (else a depth-only pass)
};

/// 32x128/15, 128x128/30 and 128x128/9 LiDAR frames; 640x480 and 1280x960 depth at 60 deg.
const std::vector<BenchView>& bench_views();

/// One EO camera view of the benchmark: the eo_gt1290c preset's 56 deg horizontal field of view
/// at the preset's 1280x960 image and at 640x480 (pixels).
struct EoView {
  std::string name;  ///< benchmark name part, e.g. "eo_1280x960_56deg"
  int width;         ///< image columns, pixels
  int height;        ///< image rows, pixels
};

/// The EO views camera_bench and mujoco_render_bench both time.
const std::vector<EoView>& eo_views();

/// Vertical field of view of `view`, degrees (square pixels).
double vertical_fov_deg(const BenchView& view);

/// Pinhole model of `view`: principal point at the centre, near 0.05 m, far 200 m.
PinholeCamera bench_pinhole(const BenchView& view);

/// Optical-frame pose of every view: at the origin, optical z along world +x, x right (-y),
/// y down (-z).
Eigen::Isometry3d bench_camera_pose();

/// Radial range of pixel centre (u, v) for optical depth z: z * sqrt(1 + x^2 + y^2), metres.
double range_from_depth(const PinholeCamera& camera, double u, double v, double depth_m);

/// Records LP_NUM_THREADS in the benchmark context (bench_table keeps each renderer's best).
void add_bench_context();

/// A benchmark of one view of one scene.
using RenderCase = void (*)(benchmark::State&, const BenchView*, const BenchScene*);

/// Registers `lidar_case` for the LiDAR views and `depth_case` for the depth views (either may
/// be null), named "LIDAR_FAMILY/VIEW/SCENE" and "DEPTH_FAMILY/VIEW/SCENE", timed by the wall
/// clock (llvmpipe rasterises on other threads when LP_NUM_THREADS > 0).
void register_render_cases(const std::string& lidar_family, RenderCase lidar_case,
                           const std::string& depth_family, RenderCase depth_case);

/// Google Benchmark's main: records the context, runs what the command line selects.
int run_benchmarks(int argc, char** argv);

}  // namespace vtr::bench
