#include "engine/dataset/native_dataset_writer.h"

#include <cmath>
#include <cstdio>
#include <filesystem>

#include "engine/array_io.h"
#include "engine/csv_table.h"
#include "engine/number_format.h"
#include "engine/yaml_json.h"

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
        {"visible_fraction", o.visible_fraction}};
    for (auto it = o.extra.begin(); it != o.extra.end(); ++it) j[it.key()] = it.value();
    objects.push_back(j);
  }
  nlohmann::json randomised = nlohmann::json::object();
  // Each drawn value as its JSON kind (0.05 a number, fov30 a string), as written in the YAML.
  for (const auto& [path, value] : s.randomised) randomised[path] = yaml_text_to_json(value);
  return {{"sample", s.index},
          {"episode", s.episode},
          {"seed", s.seed},
          {"frame", s.frame},
          {"t_s", s.stamp_s},
          {"sensor", s.sensor},
          {"sensor_type", s.sensor_type},
          {"K", s.K},
          {"distortion", {{"k1", s.distortion[0]}, {"k2", s.distortion[1]}}},
          {"X_WS", pose_json(s.X_WS)},
          {"objects", objects},
          {"object_names", s.object_names},
          {"randomised", randomised}};
}

void NativeDatasetWriter::begin(const DatasetInfo& info) {
  dir_ = info.dir;
  randomised_axes_ = info.randomised_axes;
  std::filesystem::create_directories(dir_ + "/samples");
  index_ = std::make_unique<StreamedFile>(dir_ + "/samples.csv");
}

void NativeDatasetWriter::write(const DatasetSample& s) {
  const std::string base = dir_ + "/samples/" + stem(s.index);
  if (channel_names_.empty()) {
    for (const DatasetChannel& c : s.channels) channel_names_.push_back(c.name);
    std::ostream& out = index_->stream();
    out << "sample,episode,seed,frame,t_s";
    for (const std::string& name : channel_names_) out << ',' << name << "_npy";
    out << ",pcd,labels";
    for (const std::string& axis : randomised_axes_) out << ',' << csv_field(axis);
    out << '\n';
  }
  for (const DatasetChannel& c : s.channels) {
    write_file_atomic(base + "_" + c.name + ".npy", c.u32.empty()
                                                        ? npy_float32_bytes(c.f32, c.rows, c.cols)
                                                        : npy_uint32_bytes(c.u32, c.rows, c.cols));
  }
  write_file_atomic(base + ".pcd", pcd_binary_bytes(s.points_S_m, s.point_intensity));
  write_file_atomic(base + "_labels.json", labels_json(s).dump(1) + "\n");
  std::ostream& out = index_->stream();
  out << s.index << ',' << s.episode << ',' << s.seed << ',' << s.frame << ','
      << format_number(s.stamp_s);
  for (const std::string& name : channel_names_)
    out << ",samples/" << stem(s.index) << "_" << name << ".npy";
  out << ",samples/" << stem(s.index) << ".pcd,samples/" << stem(s.index) << "_labels.json";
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

}  // namespace vtr
