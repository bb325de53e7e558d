// The YOLO detection format in Ultralytics' layout for camera samples: DIR/images/<split>/,
// DIR/labels/<split>/ with one `class cx cy w h` line per visible object, and DIR/data.yaml.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "engine/dataset/coco_dataset_writer.h"
#include "engine/dataset/dataset_writer.h"

namespace vtr {

/// One YOLO label line of a box {x, y, w, h} (px, COCO's top-left-corner convention) in an image
/// of `width` x `height` px: "class cx cy w h\n" with cx = (x + w/2) / width, cy = (y + h/2) /
/// height, w / width, h / height (all in 0..1), each with 6 decimals.
std::string yolo_label_line(std::size_t class_index, const std::array<int, 4>& box_xywh, int width,
                            int height);

/// Writes camera (and RGB-D) samples in Ultralytics' YOLO layout: `images/SPLIT/NNNNNN.png`,
/// `labels/SPLIT/NNNNNN.txt` (N = the dataset sample index, SPLIT from assign_splits, default
/// "train") and `data.yaml` {path, train, val, test, names}. One line per labelled object with
/// at least one visible pixel (its visible mask's tight box, as the `coco` writer's bbox); an
/// image with none gets an empty label file (a background image). Classes are DetectionClasses
/// (0-based, names = entity names). Images wait under `staging/` until finish() moves them
/// into their split and writes the labels and data.yaml.
class YoloDatasetWriter final : public DatasetWriter {
 public:
  std::string format() const override { return "yolo"; }
  /// Refuses sensors other than `type: camera` / `type: rgbd`.
  std::string unsupported_sensor(const nlohmann::json& sensor) const override;
  void begin(const DatasetInfo& info) override;
  /// Throws std::invalid_argument for a sample without a "left" image and an "object_id"
  /// channel of its size.
  void write(const DatasetSample& sample) override;
  void assign_splits(const std::vector<std::string>& split_of_sample) override;
  void finish() override;
  std::string card_section() const override;

 private:
  struct Image {
    std::uint64_t index = 0;
    std::string labels;  // the label file's text
  };
  std::string dir_;
  DetectionClasses classes_;
  DetectionSampleIndex index_;
  std::vector<Image> images_;
  std::vector<std::string> splits_;
  bool finished_ = false;
};

}  // namespace vtr
