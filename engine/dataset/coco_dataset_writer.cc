#include "engine/dataset/coco_dataset_writer.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "engine/atomic_file.h"
#include "engine/csv_table.h"
#include "engine/number_format.h"
#include "sensors/png_encoder.h"

namespace vtr {

namespace fs = std::filesystem;

std::vector<std::uint32_t> coco_rle_counts(const std::vector<std::uint8_t>& mask, int width,
                                           int height) {
  if (width < 0 || height < 0 ||
      mask.size() != static_cast<std::size_t>(width) * static_cast<std::size_t>(height))
    throw std::invalid_argument("coco_rle_counts: mask size is not width * height");
  std::vector<std::uint32_t> counts;
  bool value = false;  // the first run counts zeros
  std::uint32_t run = 0;
  for (int col = 0; col < width; ++col) {
    for (int row = 0; row < height; ++row) {
      const bool set = mask[static_cast<std::size_t>(row) * width + col] != 0;
      if (set != value) {
        counts.push_back(run);
        run = 0;
        value = set;
      }
      ++run;
    }
  }
  counts.push_back(run);
  return counts;
}

std::optional<std::array<int, 4>> coco_mask_box(const std::vector<std::uint8_t>& mask, int width,
                                                int height) {
  int x0 = width, y0 = height, x1 = -1, y1 = -1;
  for (int row = 0; row < height; ++row)
    for (int col = 0; col < width; ++col) {
      if (mask[static_cast<std::size_t>(row) * width + col] == 0) continue;
      x0 = std::min(x0, col), y0 = std::min(y0, row), x1 = std::max(x1, col),
      y1 = std::max(y1, row);
    }
  if (x1 < 0) return std::nullopt;
  return std::array<int, 4>{x0, y0, x1 - x0 + 1, y1 - y0 + 1};
}

void DetectionSampleIndex::begin(const std::string& dir,
                                 const std::vector<std::string>& randomised_axes) {
  axes_ = randomised_axes;
  file_ = std::make_unique<StreamedFile>(dir + "/samples.csv");
  std::ostream& out = file_->stream();
  out << "sample,episode,seed,frame,t_s";
  for (const std::string& axis : axes_) out << ',' << csv_field(axis);
  out << '\n';
}

void DetectionSampleIndex::add(const DatasetSample& s) {
  if (!file_) return;
  std::ostream& out = file_->stream();
  out << s.index << ',' << s.episode << ',' << s.seed << ',' << s.frame << ','
      << format_number(s.stamp_s);
  for (const std::string& axis : axes_) {
    std::string value;
    for (const auto& [path, v] : s.randomised)
      if (path == axis) value = v;
    out << ',' << csv_field(value);
  }
  out << '\n';
}

void DetectionSampleIndex::commit() {
  if (file_) file_->commit();
}

std::size_t DetectionClasses::index_of(const ObjectLabel& label) {
  for (std::size_t i = 0; i < classes_.size(); ++i)
    if (classes_[i].name == label.name && classes_[i].category == label.category) return i;
  classes_.push_back({label.name, label.category});
  return classes_.size() - 1;
}

namespace {

const DatasetImage* left_image(const DatasetSample& s) {
  for (const DatasetImage& image : s.images)
    if (image.name == "left") return &image;
  return nullptr;
}

}  // namespace

std::vector<std::uint8_t> visible_object_mask(const DatasetSample& s, const ObjectLabel& label,
                                              const std::string& format, int* width, int* height) {
  const DatasetImage* left = left_image(s);
  const DatasetChannel* ids = s.channel("object_id");
  if (left == nullptr || ids == nullptr)
    throw std::invalid_argument(format + ": sample " + std::to_string(s.index) +
                                " has no left image with object ids (not a camera)");
  const std::size_t pixels = static_cast<std::size_t>(left->cols) * left->rows;
  if (ids->u32.size() != pixels)
    throw std::invalid_argument(format + ": sample " + std::to_string(s.index) +
                                ": the object ids do not match the image size");
  *width = left->cols;
  *height = left->rows;
  std::vector<std::uint8_t> mask(pixels, 0);
  for (std::size_t i = 0; i < pixels; ++i)
    mask[i] = std::find(label.ids.begin(), label.ids.end(), ids->u32[i]) != label.ids.end();
  return mask;
}

std::string detection_unsupported_sensor(const std::string& format, const nlohmann::json& sensor) {
  const std::string name = sensor.value("sensor", std::string());
  const std::string type = sensor.value("type", std::string());
  if (type == "camera" || type == "rgbd") return {};
  return "format " + format + " stores camera images; sensor '" + name + "' is a " + type +
         " (use a camera or rgbd sensor, or --format native)";
}

std::string left_image_png(const DatasetSample& s, const std::string& format) {
  const DatasetImage* left = left_image(s);
  if (left == nullptr)
    throw std::invalid_argument(format + ": sample " + std::to_string(s.index) +
                                " has no left image (not a camera)");
  if (left->bit_depth == 16) {
    if (left->channels != 1)
      throw std::invalid_argument(format + ": 16-bit images must have one channel");
    return png16_gray_bytes(left->u16, left->cols, left->rows);
  }
  return png_bytes(left->u8, left->cols, left->rows, left->channels);
}

std::string CocoDatasetWriter::unsupported_sensor(const nlohmann::json& sensor) const {
  return detection_unsupported_sensor("coco", sensor);
}

void CocoDatasetWriter::begin(const DatasetInfo& info) {
  dir_ = info.dir;
  const std::string sensor =
      info.sensor.is_object() ? info.sensor.value("sensor", std::string()) : std::string();
  description_ = "vtr synthetic dataset: scenario " + info.scenario + ", sensor " + sensor +
                 ", root seed " + std::to_string(info.seed);
  fs::create_directories(dir_ + "/images");
  fs::create_directories(dir_ + "/annotations");
  index_.begin(dir_, info.randomised_axes);
}

void CocoDatasetWriter::write(const DatasetSample& s) {
  const std::string file = sequence_stem(s.index) + ".png";
  Image im;
  im.id = s.index;
  int width = 0, height = 0;
  visible_object_mask(s, ObjectLabel(), "coco", &width, &height);  // checks image and ids
  for (const ObjectLabel& label : s.objects) {
    const std::size_t category = classes_.index_of(label);
    const std::vector<std::uint8_t> mask = visible_object_mask(s, label, "coco", &width, &height);
    const std::optional<std::array<int, 4>> box = coco_mask_box(mask, width, height);
    if (!box) continue;  // not visible: no annotation
    const std::size_t area = static_cast<std::size_t>(std::count(mask.begin(), mask.end(), 1));
    nlohmann::ordered_json bbox = nlohmann::ordered_json::array();
    for (int v : *box) bbox.push_back(static_cast<double>(v));
    im.annotations.push_back(
        {{"id", next_annotation_id_++},
         {"image_id", s.index},
         {"category_id", category + 1},
         {"bbox", bbox},
         {"area", static_cast<double>(area)},
         {"segmentation",
          {{"counts", coco_rle_counts(mask, width, height)}, {"size", {height, width}}}},
         {"iscrowd", 0}});
  }
  const std::string png = left_image_png(s, "coco");
  im.image = {{"id", s.index},       {"file_name", file},    {"width", width},
              {"height", height},    {"episode", s.episode}, {"sensor_frame", s.frame},
              {"stamp_s", s.stamp_s}};
  write_file_atomic(dir_ + "/images/" + file, png);
  index_.add(s);
  images_.push_back(std::move(im));
}

void CocoDatasetWriter::assign_splits(const std::vector<std::string>& split_of_sample) {
  splits_ = split_of_sample;
}

void CocoDatasetWriter::finish() {
  if (finished_) return;
  finished_ = true;
  nlohmann::ordered_json categories = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < classes_.classes().size(); ++i)
    categories.push_back({{"id", i + 1},
                          {"name", classes_.classes()[i].name},
                          {"supercategory", classes_.classes()[i].category}});
  std::map<std::string, std::vector<const Image*>> by_split;
  for (const Image& im : images_)
    by_split[im.id < splits_.size() ? splits_[im.id] : "train"].push_back(&im);
  for (const auto& [split, images] : by_split) {
    nlohmann::ordered_json out;
    out["info"] = {{"description", description_ + ", split " + split},
                   {"url", ""},
                   {"version", "1.0"},
                   {"contributor", "vtr"}};
    out["licenses"] = nlohmann::ordered_json::array();
    out["images"] = nlohmann::ordered_json::array();
    out["annotations"] = nlohmann::ordered_json::array();
    for (const Image* im : images) {
      out["images"].push_back(im->image);
      for (const auto& a : im->annotations) out["annotations"].push_back(a);
    }
    out["categories"] = categories;
    write_file_atomic(dir_ + "/annotations/instances_" + split + ".json", out.dump() + "\n");
  }
  index_.commit();
}

std::string CocoDatasetWriter::card_section() const {
  std::string classes;
  for (std::size_t i = 0; i < classes_.classes().size(); ++i)
    classes += "| " + std::to_string(i + 1) + " | `" + classes_.classes()[i].name + "` | " +
               classes_.classes()[i].category + " |\n";
  if (classes.empty()) classes = "| | (none) | |\n";
  return R"(## Files (format `coco`)

COCO "instances" (cocodataset.org's detection format, as pycocotools' `COCO(...)`, Detectron2's
`register_coco_instances(name, {}, "annotations/instances_train.json", "images")` and
MMDetection's `CocoDataset` read it). Image `id` = the sample index of `splits.csv`.

| file | content |
|---|---|
| `images/NNNNNN.png` | the left (or only) image of sample N, 8-bit sRGB RGB (EO) or 16-bit grey counts (IR); one folder for all splits, `file_name` is relative to it |
| `samples.csv` | one row per sample: `sample` (= image `id`), `episode`, `seed`, `frame`, `t_s`, then the randomised values (`augment.KEY` included) |
| `annotations/instances_SPLIT.json` | one per split that holds images (`train`, `val`, `test` as `splits.csv` says): `info`, `licenses` (empty), `images[]` {`id`, `file_name`, `width`, `height` (px), and vtr's `episode`, `sensor_frame`, `stamp_s` (s)}, `annotations[]`, `categories[]` {`id`, `name`, `supercategory`} |

Each annotation is one labelled object with at least one visible pixel in one image (objects
hidden or out of view get none): `id` (from 1, unique over the dataset), `image_id`,
`category_id`, `bbox` [x, y, w, h] in pixels as floats, COCO's convention (x, y the top-left
corner of the top-left pixel; w, h the columns and rows the visible mask spans, as pycocotools'
`toBbox`), `area` = the visible mask's pixel count, `segmentation` = that mask as uncompressed
RLE `{"counts": [...], "size": [height, width]}` (column-major runs starting with the zeros, as
pycocotools' `frPyObjects` reads them) and `iscrowd` 0. The visible mask is the renderer's
object ids (pixels showing one of the object's bodies), not a depth test; boxes and masks are of
the image before any augmentation (motion blur does not grow them). COCO's own files keep RLE for
`iscrowd` 1 crowd regions; vtr's masks are single instances, so `iscrowd` is 0 and tools that
take masks (pycocotools' `annToMask`, Detectron2, MMDetection) read the RLE dict as it is.

Categories: one per labelled entity (name = entity, supercategory = model type), ids in order of
first appearance:

| category_id | name | supercategory |
|---|---|---|
)" + classes;
}

}  // namespace vtr
