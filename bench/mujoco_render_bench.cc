// The peer: MuJoCo's renderer (libmujoco, Debian) drawing the benchmark scenes off-screen through
// its OSMesa path, a depth + colour frame per iteration with the depth converted to metric range.
// Configured as a user would for a fast depth camera: no MSAA, no shadows, reflections or
// skybox; MuJoCo's own defaults otherwise (headlight, back-face culling).
#include <GL/osmesa.h>
#include <benchmark/benchmark.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include "bench/bench_scene.h"
#include "engine/render/raycast_range_renderer.h"

namespace {

using vtr::bench::BenchScene;
using vtr::bench::BenchView;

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

// The MJCF of `scene`: static mesh geoms, no collisions, one fixed camera on the bench pose.
std::string scene_xml(const BenchScene& scene, const BenchView& view) {
  std::ostringstream xml;
  xml << "<mujoco model=\"bench\">\n<compiler convexhull=\"false\"/>\n"
      << "<statistic extent=\"1\" center=\"0 0 0\"/>\n<visual>\n"
      << "<global offwidth=\"" << std::max(view.width, 1280) << "\" offheight=\""
      << std::max(view.height, 960) << "\"/>\n"
      << "<quality offsamples=\"0\" shadowsize=\"0\"/>\n"
      << "<map znear=\"" << kNear << "\" zfar=\"" << kFar << "\"/>\n</visual>\n<asset>\n";
  for (std::size_t k = 0; k < scene.objects.size(); ++k) {
    xml << "<mesh name=\"m" << k << "\" file=\"m" << k << ".stl\"/>\n";
  }
  xml << "</asset>\n<worldbody>\n";
  // MuJoCo cameras look along their -z with y up: x = world -y, y = world +z sees world +x.
  xml << "<camera name=\"sensor\" pos=\"0 0 0\" xyaxes=\"0 -1 0 0 0 1\" fovy=\""
      << vtr::bench::vertical_fov_deg(view) << "\"/>\n";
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
    gl = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
    if (gl == nullptr) throw std::runtime_error("OSMesa legacy context failed");
    gl_buffer.resize(4 * 1280 * 960);
    if (!OSMesaMakeCurrent(gl, gl_buffer.data(), GL_UNSIGNED_BYTE, 1280, 960)) {
      throw std::runtime_error("OSMesaMakeCurrent failed");
    }
    auto vfs = std::make_unique<mjVFS>();
    mj_defaultVFS(vfs.get());
    add_vfs_file(*vfs, "scene.xml", scene_xml(scene, view));
    for (std::size_t k = 0; k < scene.objects.size(); ++k) {
      add_vfs_file(*vfs, "m" + std::to_string(k) + ".stl", stl_bytes(scene.objects[k].mesh));
    }
    char error[1000] = "";
    model = mj_loadXML("scene.xml", vfs.get(), error, sizeof error);
    mj_deleteVFS(vfs.get());
    if (model == nullptr) throw std::runtime_error(std::string("MuJoCo: ") + error);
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

}  // namespace

int main(int argc, char** argv) {
  mju_user_warning = [](const char* message) { std::fprintf(stderr, "MuJoCo: %s\n", message); };
  benchmark::RegisterBenchmark("mujoco_range_check", BM_MujocoRangeCheck)
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  vtr::bench::register_render_cases("mujoco_depth_colour", BM_MujocoDepthColour,
                                    "mujoco_depth_colour", BM_MujocoDepthColour);
  return vtr::bench::run_benchmarks(argc, argv);
}
