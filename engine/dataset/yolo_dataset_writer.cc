#include "engine/dataset/yolo_dataset_writer.h"

#include <cstdio>
#include <filesystem>

#include "engine/atomic_file.h"
#include "engine/number_format.h"

namespace vtr {

namespace fs = std::filesystem;

std::string yolo_label_line(std::size_t class_index, const std::array<int, 4>& b, int width,
                            int height) {
  const double w = width, h = height;
  char line[160];
  std::snprintf(line, sizeof line, "%zu %.6f %.6f %.6f %.6f\n", class_index,
                (b[0] + 0.5 * b[2]) / w, (b[1] + 0.5 * b[3]) / h, b[2] / w, b[3] / h);
  return line;
}

std::string YoloDatasetWriter::unsupported_sensor(const nlohmann::json& sensor) const {
  return detection_unsupported_sensor("yolo", sensor);
}

void YoloDatasetWriter::begin(const DatasetInfo& info) {
  dir_ = info.dir;
  fs::create_directories(dir_ + "/staging");
  index_.begin(dir_, info.randomised_axes);
}

void YoloDatasetWriter::write(const DatasetSample& s) {
  Image im;
  im.index = s.index;
  int width = 0, height = 0;
  visible_object_mask(s, ObjectLabel(), "yolo", &width, &height);  // checks image and ids
  for (const ObjectLabel& label : s.objects) {
    const std::size_t index = classes_.index_of(label);
    const std::vector<std::uint8_t> mask = visible_object_mask(s, label, "yolo", &width, &height);
    const std::optional<std::array<int, 4>> box = coco_mask_box(mask, width, height);
    if (box) im.labels += yolo_label_line(index, *box, width, height);
  }
  write_file_atomic(dir_ + "/staging/" + sequence_stem(s.index) + ".png",
                    left_image_png(s, "yolo"));
  index_.add(s);
  images_.push_back(std::move(im));
}

void YoloDatasetWriter::assign_splits(const std::vector<std::string>& split_of_sample) {
  splits_ = split_of_sample;
}

void YoloDatasetWriter::finish() {
  if (finished_) return;
  finished_ = true;
  for (const char* split : {"train", "val", "test"}) {
    fs::create_directories(dir_ + "/images/" + split);
    fs::create_directories(dir_ + "/labels/" + split);
  }
  for (const Image& im : images_) {
    const std::string split = im.index < splits_.size() ? splits_[im.index] : "train";
    const std::string stem = sequence_stem(im.index);
    fs::create_directories(dir_ + "/images/" + split);
    fs::create_directories(dir_ + "/labels/" + split);
    write_file_atomic(dir_ + "/labels/" + split + "/" + stem + ".txt", im.labels);
    fs::rename(dir_ + "/staging/" + stem + ".png", dir_ + "/images/" + split + "/" + stem + ".png");
  }
  std::error_code ec;
  fs::remove_all(dir_ + "/staging", ec);
  std::string yaml =
      "# Ultralytics YOLO detection dataset written by vtr (`vtr dataset --format "
      "yolo`); see README.md.\n";
  yaml += "path: " + nlohmann::json(fs::absolute(dir_).lexically_normal().string()).dump() + "\n";
  yaml += "train: images/train\nval: images/val\ntest: images/test\nnames:\n";
  for (std::size_t i = 0; i < classes_.classes().size(); ++i)
    yaml +=
        "  " + std::to_string(i) + ": " + nlohmann::json(classes_.classes()[i].name).dump() + "\n";
  if (classes_.classes().empty()) yaml += "  {}\n";
  write_file_atomic(dir_ + "/data.yaml", yaml);
  index_.commit();
}

std::string YoloDatasetWriter::card_section() const {
  std::string classes;
  for (std::size_t i = 0; i < classes_.classes().size(); ++i)
    classes += "| " + std::to_string(i) + " | `" + classes_.classes()[i].name + "` | " +
               classes_.classes()[i].category + " |\n";
  if (classes.empty()) classes = "| | (none) | |\n";
  return R"(## Files (format `yolo`)

Ultralytics' YOLO detection layout (`yolo detect train data=DIR/data.yaml`). N = the sample
index of `splits.csv`, SPLIT = its split.

| file | content |
|---|---|
| `data.yaml` | `path` (this directory, absolute: edit it, or delete the line so that Ultralytics takes data.yaml's folder, after moving the dataset), `train: images/train`, `val: images/val`, `test: images/test`, `names` {class: entity name} |
| `samples.csv` | one row per sample: `sample` (= N), `episode`, `seed`, `frame`, `t_s`, then the randomised values (`augment.KEY` included) |
| `images/SPLIT/NNNNNN.png` | the left (or only) image, 8-bit sRGB RGB (EO) or 16-bit grey counts (IR) |
| `labels/SPLIT/NNNNNN.txt` | one line `class cx cy w h` per labelled object with at least one visible pixel: `class` the 0-based index into `names`, the box centre and size divided by the image width (cx, w) and height (cy, h), 0..1, 6 decimals; empty for an image with no visible object |
| `staging/` | only in a dataset whose run died: its complete images, not yet in a split |

The box is the tight box of the object's visible pixels (the renderer's object ids) in pixel
edges: a box from column x to x + w - 1 has cx = (x + w/2) / width, the same box as the `coco`
format's `bbox`. Boxes are of the image before any augmentation. Classes, in order of first
appearance (one per labelled entity):

| class | name | model |
|---|---|---|
)" + classes;
}

}  // namespace vtr
