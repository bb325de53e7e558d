#include "engine/dataset/native_dataset_writer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/array_io.h"
#include "engine/csv_table.h"
#include "engine/number_format.h"
#include "engine/yaml_json.h"
#include "sensors/png_encoder.h"

namespace vtr {
namespace {

std::string stem(std::uint64_t index) {
  return sequence_stem(index);
}

nlohmann::json number(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json();
}

nlohmann::json pose_json(const Eigen::Isometry3d& X) {
  Eigen::Quaterniond q(X.linear());
  q.normalize();
  if (q.w() < 0) q.coeffs() *= -1.0;
  return {{"xyz_m", {X.translation().x(), X.translation().y(), X.translation().z()}},
          {"q_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

}  // namespace

nlohmann::json NativeDatasetWriter::labels_json(const DatasetSample& s) {
  nlohmann::json objects = nlohmann::json::array();
  for (const ObjectLabel& o : s.objects) {
    nlohmann::json j = {
        {"name", o.name},
        {"category", o.category},
        {"object_ids", o.ids},
        {"centre_px", {number(o.centre_px.x()), number(o.centre_px.y())}},
        {"centre_S_m", {o.centre_S_m.x(), o.centre_S_m.y(), o.centre_S_m.z()}},
        {"X_SO", pose_json(o.X_SO)},
        {"pixel_count", o.pixel_count},
        {"bbox_xywh", o.bbox_xywh ? nlohmann::json(*o.bbox_xywh) : nlohmann::json()},
        {"visible_fraction", number(o.visible_fraction)}};
    if (o.silhouette_pixel_count) {
      j["silhouette_pixel_count"] = *o.silhouette_pixel_count;
      j["silhouette_bbox_xywh"] =
          o.silhouette_bbox_xywh ? nlohmann::json(*o.silhouette_bbox_xywh) : nlohmann::json();
    }
    for (auto it = o.extra.begin(); it != o.extra.end(); ++it) j[it.key()] = it.value();
    objects.push_back(j);
  }
  nlohmann::json randomised = nlohmann::json::object();
  // Each drawn value as its JSON kind (0.05 a number, fov30 a string), as written in the YAML.
  for (const auto& [path, value] : s.randomised) randomised[path] = yaml_text_to_json(value);
  nlohmann::json distortion = {{"k1", s.distortion[0]}, {"k2", s.distortion[1]}};
  if (s.distortion_opencv) {
    const std::array<double, 5>& d = *s.distortion_opencv;
    distortion = {{"model", "opencv"}, {"k1", d[0]}, {"k2", d[1]},
                  {"p1", d[2]},        {"p2", d[3]}, {"k3", d[4]}};
  }
  nlohmann::json out = {{"sample", s.index},
                        {"episode", s.episode},
                        {"seed", s.seed},
                        {"frame", s.frame},
                        {"t_s", s.stamp_s},
                        {"sensor", s.sensor},
                        {"sensor_type", s.sensor_type},
                        {"K", s.K},
                        {"distortion", distortion},
                        {"X_WS", pose_json(s.X_WS)},
                        {"objects", objects},
                        {"object_names", s.object_names},
                        {"randomised", randomised}};
  for (auto it = s.extra.begin(); it != s.extra.end(); ++it) out[it.key()] = it.value();
  return out;
}

void NativeDatasetWriter::begin(const DatasetInfo& info) {
  dir_ = info.dir;
  camera_ = info.sensor.value("type", std::string()) == "camera";
  randomised_axes_ = info.randomised_axes;
  std::filesystem::create_directories(dir_ + "/samples");
  index_ = std::make_unique<StreamedFile>(dir_ + "/samples.csv");
}

void NativeDatasetWriter::write(const DatasetSample& s) {
  const std::string base = dir_ + "/samples/" + stem(s.index);
  if (!header_written_) {
    header_written_ = true;
    for (const DatasetImage& image : s.images) image_names_.push_back(image.name);
    for (const DatasetChannel& c : s.channels) channel_names_.push_back(c.name);
    with_pcd_ = s.has_point_cloud;
    std::ostream& out = index_->stream();
    out << "sample,episode,seed,frame,t_s";
    for (const std::string& name : image_names_) out << ',' << name << "_png";
    for (const std::string& name : channel_names_) out << ',' << name << "_npy";
    out << (with_pcd_ ? ",pcd,labels" : ",labels");
    for (const std::string& axis : randomised_axes_) out << ',' << csv_field(axis);
    out << '\n';
  }
  for (const DatasetImage& image : s.images) {
    write_file_atomic(base + "_" + image.name + ".png",
                      image.bit_depth == 16
                          ? png16_gray_bytes(image.u16, image.cols, image.rows)
                          : png_bytes(image.u8, image.cols, image.rows, image.channels));
  }
  for (const DatasetChannel& c : s.channels) {
    write_file_atomic(base + "_" + c.name + ".npy", c.u32.empty()
                                                        ? npy_float32_bytes(c.f32, c.rows, c.cols)
                                                        : npy_uint32_bytes(c.u32, c.rows, c.cols));
  }
  if (with_pcd_)
    write_file_atomic(base + ".pcd", pcd_binary_bytes(s.points_S_m, s.point_intensity));
  write_file_atomic(base + "_labels.json", labels_json(s).dump(1) + "\n");
  std::ostream& out = index_->stream();
  out << s.index << ',' << s.episode << ',' << s.seed << ',' << s.frame << ','
      << format_number(s.stamp_s);
  for (const std::string& name : image_names_)
    out << ",samples/" << stem(s.index) << "_" << name << ".png";
  for (const std::string& name : channel_names_)
    out << ",samples/" << stem(s.index) << "_" << name << ".npy";
  if (with_pcd_) out << ",samples/" << stem(s.index) << ".pcd";
  out << ",samples/" << stem(s.index) << "_labels.json";
  for (const std::string& axis : randomised_axes_) {
    std::string value;
    for (const auto& [path, v] : s.randomised)
      if (path == axis) value = v;
    out << ',' << csv_field(value);
  }
  out << '\n';
}

void NativeDatasetWriter::finish() {
  if (index_) index_->commit();
}

std::string NativeDatasetWriter::card_section() const {
  if (camera_) return camera_card_section();
  return R"(## Files (format `native`)

| file | content |
|---|---|
| `samples.csv` | one row per sample: sample, episode, seed, sensor frame, time (s), the files below, the randomised values |
| `samples/NNNNNN_range.npy` | float32 (rows, cols): measured radial range, m; NaN = no return |
| `samples/NNNNNN_intensity.npy` | float32 (rows, cols): received intensity, 12-bit counts; NaN = no return |
| `samples/NNNNNN_ideal_range.npy` | float32 (rows, cols): noise-free range to the first surface, m; NaN = nothing |
| `samples/NNNNNN_object_id.npy` | uint32 (rows, cols): object seen by each pixel (body index + 1), 0 = nothing; names in `object_names` of the labels and in `objects.json` |
| `samples/NNNNNN.pcd` | binary PCD v0.7, fields x y z intensity (float32): the valid returns in the optical frame, m |
| `samples/NNNNNN_labels.json` | the labels below |
| `splits.csv` | sample, split (train / val / test) |
| `episodes/EEEE/` | the run directory of each episode (scenario.resolved.yaml, truth.csv, summary.json) |

Labels per object (`objects[]` in `_labels.json`):

| key | unit | meaning |
|---|---|---|
| `centre_S_m` | m | canopy-ring centre in the sensor optical frame (x right, y down, z forward) |
| `centre_px` | px | its projection with `K` and `distortion`: u = fx x_d + cx, v = fy y_d + cy, pixel c spans [c, c+1) |
| `X_SO` | m, quaternion | drogue pose in the optical frame (its +x is the drogue axis) |
| `ring_radii_px` | px | mean projected radius of each ring's outer edge (canopy ring first) |
| `ring_radii_m` | m | the same radii in metres |
| `visible_fraction` | 1 | share of points sampled along the rings that fall in the image and are not hidden behind a nearer surface of another object |
| `bbox_xywh` | px | tight box of the pixels whose `object_id` belongs to the object (x, y, width, height); null when none |
| `pixel_count` | px | number of those pixels |
| `object_ids` | | the object's `object_id` values |
)";
}

std::string NativeDatasetWriter::camera_card_section() {
  return R"(## Files (format `native`, camera)

| file | content |
|---|---|
| `samples.csv` | one row per sample: sample, episode, seed, sensor frame, time (s), the files below, the randomised values |
| `samples/NNNNNN_left.png` | the left (or only) camera image as the flight code gets it: 8-bit sRGB RGB (EO) or 16-bit grey counts (IR) |
| `samples/NNNNNN_depth.npy` | float32 (rows, cols): noise-free z-depth along the optical axis of the left view, m; NaN = nothing hit |
| `samples/NNNNNN_object_id.npy` | uint32 (rows, cols): object seen by each pixel (body index + 1), 0 = nothing; names in `object_names` of the labels and in `objects.json` |
| `samples/NNNNNN_labels.json` | the labels below |
| `splits.csv` | sample, split (train / val / test) |
| `episodes/EEEE/` | the run directory of each episode (scenario.resolved.yaml, truth.csv, summary.json) |

Every entity with a visible mesh is labelled, except the camera's mount entity and planes.
Labels per object (`objects[]` in `_labels.json`):

| key | unit | meaning |
|---|---|---|
| `X_SO` | m, quaternion | pose in the left optical frame (x right, y down, z forward) of the object frame O: the body frame of the entity's body named like the entity (else its first part) |
| `centre_S_m` | m | the origin of O in the optical frame |
| `centre_px` | px | its projection with `K` and the OpenCV `distortion` (pixel centres at integer coordinates); null behind the camera |
| `pixel_count` | px | pixels whose `object_id` belongs to the object (its visible pixels) |
| `bbox_xywh` | px | tight box of those pixels (x, y, width, height); null when none |
| `silhouette_pixel_count` | px | pixels the object's mesh covers with nothing in front, in a canvas three times the image with the image in its middle (pinhole `K`; as bop_toolkit's `px_count_all`) |
| `silhouette_bbox_xywh` | px | tight box of those pixels, may reach outside the image; null when none |
| `visible_fraction` | 1 | `pixel_count` / `silhouette_pixel_count` (BOP's `visib_fract`), at most 1; null with lens distortion (the silhouette is pinhole) |
| `object_ids` | | the object's `object_id` values |

The sample also holds `band` (visible / lwir), `width`, `height` and `K_convention`.
)";
}

}  // namespace vtr
