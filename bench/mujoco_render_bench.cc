// The peer: MuJoCo's renderer (libmujoco, Debian) drawing the benchmark scenes off-screen through
// its OSMesa path, a depth + colour frame per iteration with the depth converted to metric range.
// Configured as a user would for a fast depth camera: no MSAA, no shadows, reflections or
// skybox; MuJoCo's own defaults otherwise (headlight, back-face culling).
// The EO stereo pair (issue 16): the two views of vtr's eo_gt1290c pair (56 deg horizontal, the
// left camera on the bench pose, the right one 0.5 m to its right), each one mjv_updateScene +
// mjr_render + mjr_readPixels of RGB only, shaded by MuJoCo's defaults (headlight, default geom
// material, no model lights), once without MSAA (offsamples 0, as vtr's preset: antialias 1) and
// once with MuJoCo's default offscreen buffer (offsamples 4, resolved by mjr_readPixels' blit).
#include <GL/osmesa.h>
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_scene.h"
#include "engine/render/raycast_range_renderer.h"
#include "interfaces/units.h"

namespace {

using vtr::bench::BenchScene;
using vtr::bench::BenchView;
using vtr::bench::eo_views;
using vtr::bench::EoView;

constexpr double kNear = 0.05, kFar = 200.0;  // metres, as bench_pinhole()

// A binary STL of `mesh` (MuJoCo reads meshes from STL; one file per object).
std::string stl_bytes(const vtr::TriangleMesh& mesh) {
  std::string out(80, '\0');
  const auto count = static_cast<std::uint32_t>(mesh.triangles.size());
  out.append(reinterpret_cast<const char*>(&count), 4);
  for (const auto& t : mesh.triangles) {
    float values[12] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      for (int j = 0; j < 3; ++j) values[3 + 3 * k + j] = mesh.positions_m[t[k]][j];
    }
    out.append(reinterpret_cast<const char*>(values), sizeof values);
    out.append(2, '\0');
  }
  return out;
}

void add_vfs_file(mjVFS& vfs, const std::string& name, const std::string& bytes) {
  if (mj_makeEmptyFileVFS(&vfs, name.c_str(), static_cast<int>(bytes.size())) != 0) {
    throw std::runtime_error("MuJoCo VFS is full");
  }
  std::memcpy(vfs.filedata[vfs.nfile - 1], bytes.data(), bytes.size());
}

// A camera of the MJCF: position in the world, vertical field of view.
struct MjcfCamera {
  std::string name;
  Eigen::Vector3d pos = Eigen::Vector3d::Zero();
  double fovy_deg = 45;
};

// The MJCF of `scene`: static mesh geoms, no collisions, fixed cameras looking along world +x
// (the bench pose), an offscreen buffer of at least 1280x960 with `offsamples` MSAA samples.
std::string scene_xml(const BenchScene& scene, int width, int height,
                      const std::vector<MjcfCamera>& cameras, int offsamples, double znear,
                      double zfar, bool shadows) {
  std::ostringstream xml;
  xml << "<mujoco model=\"bench\">\n<compiler convexhull=\"false\"/>\n"
      << "<statistic extent=\"1\" center=\"0 0 0\"/>\n<visual>\n"
      << "<global offwidth=\"" << std::max(width, 1280) << "\" offheight=\""
      << std::max(height, 960) << "\"/>\n"
      << "<quality offsamples=\"" << offsamples << "\"" << (shadows ? "" : " shadowsize=\"0\"")
      << "/>\n"
      << "<map znear=\"" << znear << "\" zfar=\"" << zfar << "\"/>\n</visual>\n<asset>\n";
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    xml << "<mesh name=\"m" << k << "\" file=\"m" << k << ".stl\"/>\n";
  }
  xml << "</asset>\n<worldbody>\n";
  // MuJoCo cameras look along their -z with y up: x = world -y, y = world +z sees world +x.
  for (const MjcfCamera& c : cameras) {
    xml << "<camera name=\"" << c.name << "\" pos=\"" << c.pos.x() << ' ' << c.pos.y() << ' '
        << c.pos.z() << "\" xyaxes=\"0 -1 0 0 0 1\" fovy=\"" << c.fovy_deg << "\"/>\n";
  }
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    const auto& X = scene.objects[k].X_WO;
    const Eigen::Quaterniond q(X.linear());
    xml << "<geom type=\"mesh\" mesh=\"m" << k << "\" contype=\"0\" conaffinity=\"0\" pos=\""
        << X.translation().x() << ' ' << X.translation().y() << ' ' << X.translation().z()
        << "\" quat=\"" << q.w() << ' ' << q.x() << ' ' << q.y() << ' ' << q.z() << "\"/>\n";
  }
  xml << "</worldbody>\n</mujoco>\n";
  return xml.str();
}

std::string scene_xml(const BenchScene& scene, const BenchView& view) {
  return scene_xml(scene, view.width, view.height,
                   {{"sensor", Eigen::Vector3d::Zero(), vtr::bench::vertical_fov_deg(view)}}, 0,
                   kNear, kFar, false);
}

// A legacy-profile OSMesa context (as mjr_* requires) on a 1280x960 RGBA buffer, current.
OSMesaContext make_legacy_context(std::vector<unsigned char>& buffer) {
  OSMesaContext gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (gl == nullptr) throw std::runtime_error("OSMesa legacy context failed");
  buffer.resize(4 * 1280 * 960);
  if (!OSMesaMakeCurrent(gl, buffer.data(), GL_UNSIGNED_BYTE, 1280, 960)) {
    throw std::runtime_error("OSMesaMakeCurrent failed");
  }
  return gl;
}

// The model of `xml` with the scene's meshes in a virtual file system.
mjModel* load_model(const BenchScene& scene, const std::string& xml) {
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  add_vfs_file(*vfs, "scene.xml", xml);
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    add_vfs_file(*vfs, "m" + std::to_string(k) + ".stl", stl_bytes(scene.objects[k].mesh));
  }
  char error[1000] = "";
  mjModel* model = mj_loadXML("scene.xml", vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (model == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
  return model;
}

// One MuJoCo model, data, scene and GL context (legacy profile, as mjr_* requires).
struct MujocoFrame {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;
  mjModel* model = nullptr;
  mjData* data = nullptr;
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  vtr::PinholeCamera pinhole;
  std::vector<unsigned char> rgb;
  std::vector<float> depth, range_m;

  MujocoFrame(const BenchScene& scene, const BenchView& view) {
    gl = make_legacy_context(gl_buffer);
    model = load_model(scene, scene_xml(scene, view));
    data = mj_makeData(model);
    mj_forward(model, data);
    mjv_defaultScene(&scn);
    mjv_defaultCamera(&cam);
    mjv_defaultOption(&opt);
    mjr_defaultContext(&con);
    mjv_makeScene(model, &scn, 2000);
    mjr_makeContext(model, &con, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &con);
    scn.flags[mjRND_SHADOW] = 0;
    scn.flags[mjRND_REFLECTION] = 0;
    scn.flags[mjRND_SKYBOX] = 0;
    cam.type = mjCAMERA_FIXED;
    cam.fixedcamid = 0;
    pinhole = vtr::bench::bench_pinhole(view);
    const std::size_t n = static_cast<std::size_t>(view.width) * view.height;
    rgb.resize(3 * n);
    depth.resize(n);
    range_m.resize(n);
  }
  ~MujocoFrame() {
    mjr_freeContext(&con);
    mjv_freeScene(&scn);
    mj_deleteData(data);
    mj_deleteModel(model);
    OSMesaDestroyContext(gl);
  }

  // One frame: scene update, render, readback, depth -> radial range (row 0 at the top).
  void render() {
    const mjrRect viewport = {0, 0, pinhole.width, pinhole.height};
    mjv_updateScene(model, data, &opt, nullptr, &cam, mjCAT_ALL, &scn);
    mjr_render(viewport, &scn, &con);
    mjr_readPixels(rgb.data(), depth.data(), viewport, &con);
    const double n = model->vis.map.znear * model->stat.extent;
    const double f = model->vis.map.zfar * model->stat.extent;
    for (int gl_row = 0; gl_row < pinhole.height; ++gl_row) {
      const int row = pinhole.height - 1 - gl_row;
      for (int col = 0; col < pinhole.width; ++col) {
        const float d = depth[static_cast<std::size_t>(gl_row) * pinhole.width + col];
        const double z = n * f / (f - d * (f - n));  // standard OpenGL depth, MuJoCo 2.x
        range_m[static_cast<std::size_t>(row) * pinhole.width + col] =
            d < 1.0f
                ? static_cast<float>(vtr::bench::range_from_depth(pinhole, col + 0.5, row + 0.5, z))
                : 0.0f;
      }
    }
  }
};

// The check that the peer draws what vtr draws: MuJoCo's metric range against vtr's CPU ray
// caster on the same scene, median difference over pixels both hit.
double median_range_difference_m(MujocoFrame& frame, const BenchScene& scene) {
  auto raycaster = vtr::make_raycast_range_renderer();
  for (const auto& object : scene.objects) {
    const std::size_t o = raycaster->add_object(raycaster->add_mesh(object.mesh), 1, 0);
    raycaster->set_object_pose(o, object.X_WO);
  }
  const std::size_t camera = raycaster->add_camera(frame.pinhole);
  vtr::IdealRangeImage truth;
  raycaster->render(camera, vtr::bench::bench_camera_pose(), truth);
  frame.render();
  std::vector<double> differences;
  for (std::size_t i = 0; i < truth.range_m.size(); ++i) {
    if (truth.object_id[i] != 0 && frame.range_m[i] > 0) {
      differences.push_back(std::abs(frame.range_m[i] - truth.range_m[i]));
    }
  }
  if (differences.empty()) return 1e9;
  std::nth_element(differences.begin(), differences.begin() + differences.size() / 2,
                   differences.end());
  return differences[differences.size() / 2];
}

void BM_MujocoDepthColour(benchmark::State& state, const BenchView* view_case,
                          const BenchScene* scene_case) {
  const BenchView& view = *view_case;
  const BenchScene& scene = *scene_case;
  MujocoFrame frame(scene, view);
  for (auto _ : state) {
    frame.render();
    benchmark::DoNotOptimize(frame.range_m.data());
  }
  state.counters["triangles"] = static_cast<double>(scene.triangles);
  state.counters["fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Once: MuJoCo's range must match the ray caster to 2 cm, or every figure would be meaningless.
void BM_MujocoRangeCheck(benchmark::State& state) {
  const BenchView& view = vtr::bench::bench_views()[1];
  const BenchScene& scene = vtr::bench::bench_scenes()[0];
  MujocoFrame frame(scene, view);
  double difference = 0;
  for (auto _ : state) difference = median_range_difference_m(frame, scene);
  state.counters["median_range_diff_m"] = difference;
  if (!(difference < 0.02)) state.SkipWithError("MuJoCo range disagrees with the ray caster");
}

// vtr's eo_gt1290c pair: 56 deg horizontal, 0.5 m baseline, near 0.1 m, far 5000 m.
constexpr double kEoFovDeg = 56, kEoBaselineM = 0.5, kEoNear = 0.1, kEoFar = 5000;

double eo_fovy_deg(int width, int height) {
  const BenchView v{"", width, height, kEoFovDeg, false};
  return vtr::bench::vertical_fov_deg(v);
}

// The stereo pair as MuJoCo renders it: two fixed cameras ("left" on the bench pose, "right"
// 0.5 m to its right, world -y), each view one scene update, render and RGB readback.
struct MujocoPair {
  OSMesaContext gl = nullptr;
  std::vector<unsigned char> gl_buffer;
  mjModel* model = nullptr;
  mjData* data = nullptr;
  mjvScene scn;
  mjvCamera cam;
  mjvOption opt;
  mjrContext con;
  int width = 0, height = 0;
  std::vector<unsigned char> rgb[2];
  std::vector<float> depth;

  MujocoPair(const BenchScene& scene, int w, int h, int offsamples) : width(w), height(h) {
    gl = make_legacy_context(gl_buffer);
    const double fovy = eo_fovy_deg(w, h);
    model = load_model(scene, scene_xml(scene, w, h,
                                        {{"left", Eigen::Vector3d::Zero(), fovy},
                                         {"right", Eigen::Vector3d(0, -kEoBaselineM, 0), fovy}},
                                        offsamples, kEoNear, kEoFar, true));
    data = mj_makeData(model);
    mj_forward(model, data);
    mjv_defaultScene(&scn);
    mjv_defaultCamera(&cam);
    mjv_defaultOption(&opt);
    mjr_defaultContext(&con);
    mjv_makeScene(model, &scn, 2000);
    mjr_makeContext(model, &con, mjFONTSCALE_100);
    mjr_setBuffer(mjFB_OFFSCREEN, &con);
    cam.type = mjCAMERA_FIXED;
    for (auto& image : rgb) image.resize(3 * static_cast<std::size_t>(w) * h);
    depth.resize(static_cast<std::size_t>(w) * h);
  }
  ~MujocoPair() {
    mjr_freeContext(&con);
    mjv_freeScene(&scn);
    mj_deleteData(data);
    mj_deleteModel(model);
    OSMesaDestroyContext(gl);
  }

  // Both views; with `with_depth` also the depth of each (only for the check).
  void render(bool with_depth = false, std::vector<float>* depths = nullptr) {
    const mjrRect viewport = {0, 0, width, height};
    for (int k = 0; k < 2; ++k) {
      cam.fixedcamid = k;
      mjv_updateScene(model, data, &opt, nullptr, &cam, mjCAT_ALL, &scn);
      mjr_render(viewport, &scn, &con);
      mjr_readPixels(rgb[k].data(), with_depth ? depth.data() : nullptr, viewport, &con);
      if (with_depth && depths != nullptr) depths[k] = depth;
    }
  }

  // Fraction of the pixels of view k that are not the black background.
  double covered_fraction(int k) const {
    std::size_t covered = 0;
    for (std::size_t i = 0; i < rgb[k].size(); i += 3) {
      covered += (rgb[k][i] | rgb[k][i + 1] | rgb[k][i + 2]) != 0;
    }
    return static_cast<double>(covered) / (rgb[k].size() / 3);
  }
};

void BM_MujocoEoPair(benchmark::State& state, const EoView* view, const BenchScene* scene,
                     int offsamples) {
  MujocoPair pair(*scene, view->width, view->height, offsamples);
  for (auto _ : state) {
    pair.render();
    benchmark::DoNotOptimize(pair.rgb[1].data());
  }
  state.counters["triangles"] = static_cast<double>(scene->triangles);
  state.counters["offsamples"] = offsamples;
  state.counters["covered_frac_left"] = pair.covered_fraction(0);
  state.counters["pair_fps"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

// Once: MuJoCo's two EO views must cover the pixels the ray caster hits from vtr's two camera
// poses (same fov, same baseline), at 64x48, to 1 % of the pixels.
void BM_MujocoEoPairCheck(benchmark::State& state) {
  const BenchScene& scene = vtr::bench::bench_scenes()[0];
  constexpr int kW = 64, kH = 48;
  MujocoPair pair(scene, kW, kH, 0);
  auto raycaster = vtr::make_raycast_range_renderer();
  for (const auto& object : scene.objects) {
    const std::size_t o = raycaster->add_object(raycaster->add_mesh(object.mesh), 1, 0);
    raycaster->set_object_pose(o, object.X_WO);
  }
  vtr::PinholeCamera pinhole = vtr::pinhole_from_fov(kW, kH, kEoFovDeg * vtr::kPi / 180);
  pinhole.near_m = kEoNear;
  pinhole.far_m = kEoFar;
  const std::size_t camera = raycaster->add_camera(pinhole);
  double worst = 0;
  for (auto _ : state) {
    std::vector<float> depths[2];
    pair.render(true, depths);
    for (int k = 0; k < 2; ++k) {
      Eigen::Isometry3d X_WC = vtr::bench::bench_camera_pose();
      X_WC.translation() = Eigen::Vector3d(0, k == 0 ? 0.0 : -kEoBaselineM, 0);
      vtr::IdealRangeImage truth;
      raycaster->render(camera, X_WC, truth);
      std::size_t differ = 0;
      for (int row = 0; row < kH; ++row) {
        for (int col = 0; col < kW; ++col) {
          const bool mujoco_hit =
              depths[k][static_cast<std::size_t>(kH - 1 - row) * kW + col] < 1.0f;
          const bool vtr_hit = truth.object_id[static_cast<std::size_t>(row) * kW + col] != 0;
          differ += mujoco_hit != vtr_hit;
        }
      }
      worst = std::max(worst, static_cast<double>(differ) / (kW * kH));
    }
  }
  state.counters["worst_mask_diff_frac"] = worst;
  if (!(worst < 0.01)) state.SkipWithError("MuJoCo's EO views disagree with vtr's camera poses");
}

}  // namespace

int main(int argc, char** argv) {
  mju_user_warning = [](const char* message) { std::fprintf(stderr, "MuJoCo: %s\n", message); };
  benchmark::RegisterBenchmark("mujoco_range_check", BM_MujocoRangeCheck)
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  vtr::bench::register_render_cases("mujoco_depth_colour", BM_MujocoDepthColour,
                                    "mujoco_depth_colour", BM_MujocoDepthColour);
  // VTR_BENCH_SMOKE=1 (bench/run --smoke): one EO case per MSAA setting.
  const char* smoke_env = std::getenv("VTR_BENCH_SMOKE");
  const bool smoke = smoke_env != nullptr && std::string(smoke_env) == "1";
  benchmark::RegisterBenchmark("mujoco_eo_pair_check", BM_MujocoEoPairCheck)
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  for (const int offsamples : {0, 4}) {
    for (const EoView& view : eo_views()) {
      for (const BenchScene& scene : vtr::bench::bench_scenes()) {
        if (scene.name == "500k") continue;                                 // issue 16: 10k and 50k
        if (smoke && (view.width != 640 || scene.name != "10k")) continue;  // CI: one case
        const std::string name =
            std::string(offsamples == 0 ? "mujoco_eo_pair" : "mujoco_eo_pair_msaa4") + "/" +
            view.name + "/" + scene.name;
        benchmark::RegisterBenchmark(name.c_str(), BM_MujocoEoPair, &view, &scene, offsamples)
            ->Unit(benchmark::kMicrosecond)
            ->UseRealTime();
      }
    }
  }
  return vtr::bench::run_benchmarks(argc, argv);
}
