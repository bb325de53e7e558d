#include "engine/dataset/bop_dataset_writer.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "engine/atomic_file.h"
#include "engine/number_format.h"
#include "sensors/png_encoder.h"

namespace vtr {
namespace {

namespace fs = std::filesystem;

std::string id6(std::uint64_t id) {
  return sequence_stem(id);
}

// Shortest text that reads back as the same float.
void append_float(std::string& out, float value) {
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  out.append(buffer, result.ptr);
}

// Row-major 3x3 rotation and the translation in millimetres of a pose.
nlohmann::ordered_json rotation_json(const Eigen::Isometry3d& X) {
  nlohmann::ordered_json R = nlohmann::ordered_json::array();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R.push_back(X.linear()(r, c));
  return R;
}
nlohmann::ordered_json translation_mm_json(const Eigen::Isometry3d& X) {
  return {1000.0 * X.translation().x(), 1000.0 * X.translation().y(), 1000.0 * X.translation().z()};
}

// bop_toolkit's box (misc.calc_2d_bbox): x, y, max - min; [-1, -1, -1, -1] when none.
nlohmann::ordered_json bop_box(const std::optional<std::array<int, 4>>& xywh, bool visible) {
  if (!visible || !xywh) return {-1, -1, -1, -1};
  return {(*xywh)[0], (*xywh)[1], (*xywh)[2] - 1, (*xywh)[3] - 1};
}

// The distinct vertices of a mesh in millimetres as the PLY holds them (float).
std::vector<Eigen::Vector3d> distinct_vertices_mm(const TriangleMesh& mesh) {
  std::vector<std::array<float, 3>> v;
  v.reserve(mesh.positions_m.size());
  for (const Eigen::Vector3f& p : mesh.positions_m) {
    const Eigen::Vector3f q = p * 1000.0f;
    v.push_back({q.x(), q.y(), q.z()});
  }
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  std::vector<Eigen::Vector3d> out;
  out.reserve(v.size());
  for (const auto& p : v) out.emplace_back(p[0], p[1], p[2]);
  return out;
}

double diameter_mm(const std::vector<Eigen::Vector3d>& v) {
  double best = 0.0;
  if (v.size() <= kBopExactDiameterVertices) {
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = i + 1; j < v.size(); ++j)
        best = std::max(best, (v[i] - v[j]).squaredNorm());
    return std::sqrt(best);
  }
  // Farthest-point sweeps: from a point to its farthest, and on, until the distance stops growing.
  std::size_t from = 0;
  for (int sweep = 0; sweep < 16; ++sweep) {
    std::size_t far = from;
    double d = 0.0;
    for (std::size_t j = 0; j < v.size(); ++j) {
      const double dj = (v[j] - v[from]).squaredNorm();
      if (dj > d) d = dj, far = j;
    }
    if (d <= best) break;
    best = d;
    from = far;
  }
  return std::sqrt(best);
}

}  // namespace

BopDatasetWriter::BopDatasetWriter(double depth_scale_mm) : depth_scale_mm_(depth_scale_mm) {
  if (!(depth_scale_mm > 0.0)) throw std::invalid_argument("BOP depth_scale must be positive");
}

std::string BopDatasetWriter::unsupported_sensor(const nlohmann::json& sensor) const {
  const std::string name = sensor.value("sensor", std::string());
  const std::string type = sensor.value("type", std::string());
  if (type != "camera")
    return "format bop stores camera frames; sensor '" + name + "' is a " + type +
           " (use --format native)";
  const nlohmann::json params = sensor.value("params", nlohmann::json::object());
  if (params.contains("distortion") && params["distortion"].is_object()) {
    for (const auto& [key, value] : params["distortion"].items()) {
      // A number other than 0, or a value randomised per episode (its distribution's text).
      if (!value.is_number() || value.get<double>() != 0.0)
        return "format bop stores pinhole images, but camera '" + name + "' has distortion." + key +
               " = " + value.dump() + " (set its distortion to zero or use --format native)";
    }
  }
  return {};
}

void BopDatasetWriter::begin(const DatasetInfo& info) {
  dir_ = info.dir;
  fs::create_directories(dir_ + "/models");
}

std::vector<std::uint16_t> BopDatasetWriter::depth_counts(const std::vector<float>& z_m,
                                                          double depth_scale_mm) {
  std::vector<std::uint16_t> out(z_m.size(), 0);
  for (std::size_t i = 0; i < z_m.size(); ++i) {
    const double z = z_m[i];
    if (!(z > 0.0) || !std::isfinite(z)) continue;
    const double counts = std::round(z * 1000.0 / depth_scale_mm);
    if (counts <= 65535.0) out[i] = static_cast<std::uint16_t>(counts);
  }
  return out;
}

std::string BopDatasetWriter::model_ply(const TriangleMesh& mesh, const std::string& comment) {
  // Angle-weighted vertex normals (as MeshLab computes BOP's).
  std::vector<Eigen::Vector3d> normals(mesh.positions_m.size(), Eigen::Vector3d::Zero());
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d p[3] = {mesh.positions_m[t[0]].cast<double>(),
                                  mesh.positions_m[t[1]].cast<double>(),
                                  mesh.positions_m[t[2]].cast<double>()};
    const Eigen::Vector3d n = (p[1] - p[0]).cross(p[2] - p[0]);
    if (!(n.norm() > 0.0)) continue;
    for (int k = 0; k < 3; ++k) {
      const Eigen::Vector3d a = p[(k + 1) % 3] - p[k], b = p[(k + 2) % 3] - p[k];
      if (!(a.norm() > 0.0 && b.norm() > 0.0)) continue;
      const double angle = std::acos(std::clamp(a.normalized().dot(b.normalized()), -1.0, 1.0));
      normals[t[static_cast<std::size_t>(k)]] += angle * n.normalized();
    }
  }
  std::string out = "ply\nformat ascii 1.0\ncomment " + comment + "\nelement vertex " +
                    std::to_string(mesh.positions_m.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n"
                    "property float nx\nproperty float ny\nproperty float nz\n"
                    "element face " +
                    std::to_string(mesh.triangles.size()) +
                    "\nproperty list uchar int vertex_indices\nend_header\n";
  for (std::size_t i = 0; i < mesh.positions_m.size(); ++i) {
    const Eigen::Vector3f p = mesh.positions_m[i] * 1000.0f;
    Eigen::Vector3f n = Eigen::Vector3f::Zero();
    if (normals[i].norm() > 0.0) n = normals[i].normalized().cast<float>();
    for (int k = 0; k < 3; ++k) append_float(out, p[k]), out += ' ';
    for (int k = 0; k < 3; ++k) append_float(out, n[k]), out += k < 2 ? ' ' : '\n';
  }
  for (const auto& t : mesh.triangles)
    out += "3 " + std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) +
           '\n';
  return out;
}

nlohmann::ordered_json BopDatasetWriter::model_info(const TriangleMesh& mesh) {
  const std::vector<Eigen::Vector3d> v = distinct_vertices_mm(mesh);
  Eigen::Vector3d lo = Eigen::Vector3d::Zero(), hi = Eigen::Vector3d::Zero();
  if (!v.empty()) lo = hi = v.front();
  for (const Eigen::Vector3d& p : v) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  return {{"diameter", diameter_mm(v)},
          {"min_x", lo.x()},
          {"min_y", lo.y()},
          {"min_z", lo.z()},
          {"size_x", hi.x() - lo.x()},
          {"size_y", hi.y() - lo.y()},
          {"size_z", hi.z() - lo.z()}};
}

int BopDatasetWriter::obj_id_of(const ObjectLabel& label) {
  if (!label.model_O || label.model_O->triangles.empty())
    throw std::invalid_argument("BOP: object '" + label.name + "' has no model mesh");
  for (const Object& o : objects_) {
    if (o.name != label.name || o.category != label.category) continue;
    if (o.model == label.model_O || (o.model->positions_m == label.model_O->positions_m &&
                                     o.model->triangles == label.model_O->triangles))
      return o.obj_id;
  }
  Object o;
  o.obj_id = static_cast<int>(objects_.size()) + 1;
  o.name = label.name;
  o.category = label.category;
  o.model = label.model_O;
  write_file_atomic(
      dir_ + "/models/obj_" + id6(static_cast<std::uint64_t>(o.obj_id)) + ".ply",
      model_ply(*o.model, "vtr object " + std::to_string(o.obj_id) + ": entity " + o.name + " (" +
                              o.category + "), its body frame, millimetres"));
  objects_.push_back(o);
  nlohmann::ordered_json info = nlohmann::ordered_json::object();
  for (const Object& x : objects_) info[std::to_string(x.obj_id)] = model_info(*x.model);
  write_file_atomic(dir_ + "/models/models_info.json", info.dump(1) + "\n");
  return o.obj_id;
}

std::string BopDatasetWriter::staged(const Image& image, const std::string& file) const {
  return dir_ + "/staging/" + id6(image.scene) + "/" + file;
}

void BopDatasetWriter::write(const DatasetSample& s) {
  const DatasetImage* left = nullptr;
  for (const DatasetImage& image : s.images)
    if (image.name == "left") left = &image;
  const DatasetChannel* depth = s.channel("depth");
  const DatasetChannel* ids = s.channel("object_id");
  if (left == nullptr || depth == nullptr || ids == nullptr)
    throw std::invalid_argument("BOP: sample " + std::to_string(s.index) +
                                " has no left image with depth and object ids (not a camera)");
  const int width = left->cols, height = left->rows;
  const std::size_t pixels = static_cast<std::size_t>(width) * height;
  if (depth->f32.size() != pixels || ids->u32.size() != pixels)
    throw std::invalid_argument("BOP: sample " + std::to_string(s.index) +
                                ": depth or object ids do not match the image size");

  Image im;
  im.scene = s.episode;
  im.im_id = s.index;
  const std::string stem = id6(s.index);
  const std::string image_dir = left->channels == 3 ? "rgb/" : "gray/";
  const auto stage = [&](const std::string& file, const std::string& bytes) {
    const std::string path = staged(im, file);
    fs::create_directories(fs::path(path).parent_path());
    write_file_atomic(path, bytes);
    im.files.push_back(file);
  };
  stage(image_dir + stem + ".png", left->bit_depth == 16
                                       ? png16_gray_bytes(left->u16, width, height)
                                       : png_bytes(left->u8, width, height, left->channels));
  const std::vector<std::uint16_t> counts = depth_counts(depth->f32, depth_scale_mm_);
  stage("depth/" + stem + ".png", png16_gray_bytes(counts, width, height));

  const Eigen::Isometry3d X_SW = s.X_WS.inverse();
  im.camera = {{"cam_K", s.K},
               {"depth_scale", depth_scale_mm_},
               {"cam_R_w2c", rotation_json(X_SW)},
               {"cam_t_w2c", translation_mm_json(X_SW)}};
  if (camera_json_.empty()) {
    camera_json_ = {{"cx", s.K[2]},  {"cy", s.K[5]}, {"depth_scale", depth_scale_mm_},
                    {"fx", s.K[0]},  {"fy", s.K[4]}, {"height", height},
                    {"width", width}};
  }
  im.gt = nlohmann::ordered_json::array();
  im.gt_info = nlohmann::ordered_json::array();
  std::vector<std::uint8_t> mask(pixels);
  for (std::size_t gt_id = 0; gt_id < s.objects.size(); ++gt_id) {
    const ObjectLabel& o = s.objects[gt_id];
    if (!o.silhouette_pixel_count || o.silhouette.size() != pixels)
      throw std::invalid_argument("BOP: object '" + o.name + "' of sample " +
                                  std::to_string(s.index) + " has no silhouette");
    const int obj_id = obj_id_of(o);
    im.gt.push_back({{"cam_R_m2c", rotation_json(o.X_SO)},
                     {"cam_t_m2c", translation_mm_json(o.X_SO)},
                     {"obj_id", obj_id}});
    const std::string suffix = stem + "_" + id6(gt_id) + ".png";
    std::size_t valid = 0;
    for (std::size_t i = 0; i < pixels; ++i) {
      mask[i] = o.silhouette[i] != 0 ? 255 : 0;
      if (o.silhouette[i] != 0 && counts[i] > 0) ++valid;
    }
    stage("mask/" + suffix, png_bytes(mask, width, height, 1));
    for (std::size_t i = 0; i < pixels; ++i)
      mask[i] = std::find(o.ids.begin(), o.ids.end(), ids->u32[i]) != o.ids.end() ? 255 : 0;
    stage("mask_visib/" + suffix, png_bytes(mask, width, height, 1));
    const std::size_t all = *o.silhouette_pixel_count;
    const bool visible = o.pixel_count > 0;
    im.gt_info.push_back(
        {{"bbox_obj", bop_box(o.silhouette_bbox_xywh, visible)},
         {"bbox_visib", bop_box(o.bbox_xywh, visible)},
         {"px_count_all", all},
         {"px_count_valid", valid},
         {"px_count_visib", o.pixel_count},
         {"visib_fract", all > 0 ? std::min(1.0, static_cast<double>(o.pixel_count) / all) : 0.0}});
  }
  images_.push_back(std::move(im));
}

void BopDatasetWriter::assign_splits(const std::vector<std::string>& split_of_sample) {
  splits_ = split_of_sample;
}

void BopDatasetWriter::finish() {
  if (finished_) return;
  finished_ = true;
  // Images into their split, then the scene files that list them.
  std::map<std::pair<std::string, std::uint64_t>, std::vector<const Image*>> scenes;
  for (const Image& im : images_) {
    const std::string split = im.im_id < splits_.size() ? splits_[im.im_id] : "train";
    const std::string scene_dir = dir_ + "/" + split + "/" + id6(im.scene) + "/";
    for (const std::string& file : im.files) {
      const std::string to = scene_dir + file;
      fs::create_directories(fs::path(to).parent_path());
      fs::rename(staged(im, file), to);
    }
    scenes[{split, im.scene}].push_back(&im);
  }
  for (const auto& [key, images] : scenes) {
    nlohmann::ordered_json camera = nlohmann::ordered_json::object();
    nlohmann::ordered_json gt = nlohmann::ordered_json::object();
    nlohmann::ordered_json gt_info = nlohmann::ordered_json::object();
    for (const Image* im : images) {
      const std::string id = std::to_string(im->im_id);
      camera[id] = im->camera;
      gt[id] = im->gt;
      gt_info[id] = im->gt_info;
    }
    const std::string scene_dir = dir_ + "/" + key.first + "/" + id6(key.second) + "/";
    write_file_atomic(scene_dir + "scene_camera.json", camera.dump(1) + "\n");
    write_file_atomic(scene_dir + "scene_gt.json", gt.dump(1) + "\n");
    write_file_atomic(scene_dir + "scene_gt_info.json", gt_info.dump(1) + "\n");
  }
  std::error_code ec;
  fs::remove_all(dir_ + "/staging", ec);
  if (!camera_json_.empty()) write_file_atomic(dir_ + "/camera.json", camera_json_.dump(1) + "\n");
}

std::string BopDatasetWriter::card_section() const {
  std::string objects;
  for (const Object& o : objects_) {
    objects += "| " + std::to_string(o.obj_id) + " | `" + o.name + "` | " + o.category +
               " | `models/obj_" + id6(static_cast<std::uint64_t>(o.obj_id)) + ".ply` |\n";
  }
  if (objects.empty()) objects = "| | (none) | | |\n";
  return R"(## Files (format `bop`)

The BOP layout (https://bop.felk.cvut.cz, bop_toolkit's `docs/bop_datasets_format.md`): one BOP
scene per episode (`scene_id` = episode), one image per sample (`im_id` = the sample index of
`samples.csv` / `splits.csv`), the split directory from `splits.csv`. Millimetres throughout, as
BOP has them; the camera frame is OpenCV's (x right, y down, z forward) and `cam_K` puts pixel
centres at integer coordinates.

| file | content |
|---|---|
| `camera.json` | the camera: fx, fy, cx, cy (px), width, height, depth_scale |
| `SPLIT/SSSSSS/rgb/IIIIII.png` | the left (or only) image, 8-bit sRGB RGB (EO); `gray/` for IR: 16-bit counts |
| `SPLIT/SSSSSS/depth/IIIIII.png` | uint16 noise-free z-depth in units of `depth_scale` mm (depth_mm = value * depth_scale; )" +
         format_number(depth_scale_mm_) + " mm here, so up to " +
         format_number(65535 * depth_scale_mm_ / 1000.0) +
         R"( m; 0 = nothing or farther) |
| `SPLIT/SSSSSS/mask/IIIIII_GGGGGG.png` | 8-bit, 255 where the model of GT `GGGGGG` (its index in `scene_gt.json[im_id]`) projects, whatever hides it |
| `SPLIT/SSSSSS/mask_visib/IIIIII_GGGGGG.png` | 8-bit, 255 where that object is visible (the renderer's object ids, not a depth test) |
| `SPLIT/SSSSSS/scene_camera.json` | per im_id: `cam_K` (row-major 3x3, px), `depth_scale` (mm per count), `cam_R_w2c` (row-major), `cam_t_w2c` (mm): world to camera |
| `SPLIT/SSSSSS/scene_gt.json` | per im_id, one entry per labelled object: `obj_id`, `cam_R_m2c` (row-major), `cam_t_m2c` (mm): model to camera, p_c = R p_m + t |
| `SPLIT/SSSSSS/scene_gt_info.json` | per im_id and GT: `bbox_obj`, `bbox_visib` ([x, y, w, h] with w = max - min as bop_toolkit's calc_2d_bbox; [-1, -1, -1, -1] when not visible), `px_count_all` (silhouette pixels in a canvas 3x the image), `px_count_valid` (silhouette pixels in the image with depth), `px_count_visib`, `visib_fract` = px_count_visib / px_count_all |
| `models/obj_OOOOOO.ply` | ASCII PLY of the object's visual meshes, joined, in its body frame, mm: vertex x y z nx ny nz, triangle faces |
| `models/models_info.json` | per obj_id: `diameter` (largest vertex distance), `min_x/y/z`, `size_x/y/z`, mm |
| `staging/` | only in a dataset whose run died: its complete images, not yet in a split |

Objects are the labelled entities (every entity with a visible mesh except the camera's mount
and planes), taken as rigid: the model joins the entity's bodies as they stand when each
episode starts; the model frame is the body frame of the entity's body named like it (else its
first part), not BOP's bounding-box centre. obj_id k is the k-th distinct object seen:

| obj_id | entity | model | file |
|---|---|---|---|
)" + objects;
}

}  // namespace vtr
