// The COCO "instances" format (cocodataset.org's detection layout, as pycocotools, Detectron2 and
// MMDetection read it) for camera samples: DIR/images/NNNNNN.png and one
// DIR/annotations/instances_<split>.json per split, with boxes, areas and the visible masks as
// uncompressed RLE.
#pragma once

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/atomic_file.h"
#include "engine/dataset/dataset_writer.h"

namespace vtr {

/// COCO's uncompressed run-length encoding of a binary mask (pycocotools' `counts` list):
/// `mask` is row-major `height` x `width` (non-zero = in the mask); the runs walk it in
/// column-major order (down each column, columns left to right), alternate 0 and 1 and start
/// with the 0-run (0 when pixel (0, 0) is set). The counts sum to width * height.
std::vector<std::uint32_t> coco_rle_counts(const std::vector<std::uint8_t>& mask, int width,
                                           int height);

/// A mask's tight box in COCO's convention, {x, y, w, h} in pixels: x, y the top-left corner of
/// the top-left pixel (pixel (row r, col c) covers [c, c + 1) x [r, r + 1)), w = columns spanned,
/// h = rows spanned (pycocotools' toBbox). Unset for an empty mask.
std::optional<std::array<int, 4>> coco_mask_box(const std::vector<std::uint8_t>& mask, int width,
                                                int height);

/// The samples' labelled objects as detector classes, shared by the `coco` and `yolo` writers:
/// one class per distinct (entity name, model type), numbered in order of first appearance.
class DetectionClasses {
 public:
  /// One class.
  struct Class {
    std::string name;      ///< entity name ("receiver")
    std::string category;  ///< model type ("pseudo_receiver", "shape")
  };
  /// Index of the class of `label` (0-based), adding it when new.
  std::size_t index_of(const ObjectLabel& label);
  /// The classes in index order.
  const std::vector<Class>& classes() const { return classes_; }

 private:
  std::vector<Class> classes_;
};

/// The visible mask of `label` in `sample`: row-major, 1 where the "object_id" channel holds one
/// of label.ids, else 0. Throws std::invalid_argument (naming `format`) when the sample has no
/// "left" image or no object_id channel of its size; `width`/`height` get the image size, px.
std::vector<std::uint8_t> visible_object_mask(const DatasetSample& sample, const ObjectLabel& label,
                                              const std::string& format, int* width, int* height);

/// Why a detection format (`format`) cannot store `sensor`'s frames ({sensor, type, params}):
/// anything but `type: camera` or `type: rgbd`; "" when it can.
std::string detection_unsupported_sensor(const std::string& format, const nlohmann::json& sensor);

/// The left image of `sample` as PNG bytes (8-bit grey/RGB or 16-bit grey); throws
/// std::invalid_argument (naming `format`) when there is none.
std::string left_image_png(const DatasetSample& sample, const std::string& format);

/// `samples.csv` of the detection formats, streamed: one row per sample, `sample, episode, seed,
/// frame, t_s`, then one column per randomised value (DatasetInfo::randomised_axes, the
/// `augment.KEY` draws included), so that the dataset card's "the values are in samples.csv"
/// holds for `coco` and `yolo` too.
class DetectionSampleIndex {
 public:
  /// Opens DIR/samples.csv (as .partial) and writes the header.
  void begin(const std::string& dir, const std::vector<std::string>& randomised_axes);
  /// One row.
  void add(const DatasetSample& sample);
  /// Renames it to its final name (idempotent; nothing when begin was not called).
  void commit();

 private:
  std::unique_ptr<StreamedFile> file_;
  std::vector<std::string> axes_;
};

/// Writes camera (and RGB-D) samples as COCO instances. Image ids are dataset sample indices
/// (as in `samples.csv` / `splits.csv`), files `images/NNNNNN.png` (one folder for all splits;
/// `file_name` is relative to it). Each annotation is one labelled object with at least one
/// visible pixel in one image: `bbox` the tight box of its visible mask (floats, COCO's
/// top-left corner convention), `area` its pixel count, `segmentation` that mask as uncompressed
/// RLE {counts, size: [h, w]} and `iscrowd` 0 (every annotation is one object instance;
/// pycocotools' annToRLE/annToMask, Detectron2 and MMDetection accept RLE for iscrowd 0).
/// Categories are DetectionClasses from id 1: name = entity name, supercategory = model type.
/// Images are written as samples come; the JSON files appear in finish(), one per split that
/// holds images (assign_splits; default "train").
class CocoDatasetWriter final : public DatasetWriter {
 public:
  std::string format() const override { return "coco"; }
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
    std::uint64_t id = 0;
    nlohmann::ordered_json image;
    std::vector<nlohmann::ordered_json> annotations;
  };
  std::string dir_;
  std::string description_;
  DetectionClasses classes_;
  DetectionSampleIndex index_;
  std::vector<Image> images_;
  std::vector<std::string> splits_;
  std::uint64_t next_annotation_id_ = 1;
  bool finished_ = false;
};

}  // namespace vtr
