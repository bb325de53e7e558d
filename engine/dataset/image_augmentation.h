// Image-space domain randomisation of dataset images (seed 001 Sec. IV.A, Fig. 4: its adaptor
// dataset was augmented with brightness, exposure, blur and flip): a linear motion blur and a
// colour jitter (brightness, contrast, saturation, hue, as torchvision's ColorJitter defines
// them) drawn per sample from the randomisation file's `augment:` mapping and applied to the
// images a dataset writer stores. Lighting and exposure are randomised physically instead, by
// `axes:` over `environment.lighting.*` and `sensors.NAME.exposure_s`; flips are left to the
// training code (they need no new renders).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "engine/config_node.h"
#include "engine/dataset/dataset_writer.h"
#include "engine/sweep/parameter_axes.h"

namespace vtr {

/// The augmentation of one sample. The defaults change nothing.
struct ImageAugmentation {
  double motion_blur_px = 0.0;         ///< length of the linear motion during the exposure, px
  double motion_blur_angle_deg = 0.0;  ///< its direction, deg from image +x (right) to +y (down)
  double brightness = 1.0;             ///< factor b: x' = b x (torchvision's adjust_brightness)
  double contrast = 1.0;    ///< factor c: x' = c x + (1 - c) mean(grey) (adjust_contrast)
  double saturation = 1.0;  ///< factor s: x' = s x + (1 - s) grey(x), RGB only (adjust_saturation)
  double hue_deg = 0.0;     ///< hue rotation in HSV, deg (torchvision's hue_factor * 360), RGB only
};

/// The motion-blur kernel: a segment of `length_px` (> 0) through the kernel centre in direction
/// `angle_deg`; each tap is the length of the segment inside that pixel's unit square divided by
/// the segment's length (a uniform motion sampled by box pixels), so the taps sum to 1. The
/// kernel is `*size` x `*size` (odd) taps, row-major, row = image y (down).
std::vector<float> motion_blur_kernel(double length_px, double angle_deg, int* size);

/// Applies `a` to `image` in place, in this order: the motion blur (cv::filter2D with the
/// kernel above, borders replicated), brightness, contrast, saturation, hue, each on the image's
/// own values (8-bit sRGB or 16-bit counts) in float, clamped to [0, max] after each step as
/// torchvision does, and rounded once at the end. grey = 0.299 R + 0.587 G + 0.114 B (one-channel
/// images: the value). A step whose parameter is at its identity value is skipped, so the
/// default augmentation leaves the bytes unchanged; saturation and hue leave one-channel images
/// unchanged.
void augment_image(DatasetImage& image, const ImageAugmentation& a);

/// What the randomisation file's `augment:` mapping asks for: each key of ImageAugmentation
/// with a distribution in the sweep's `random.axes` syntax ({uniform: [lo, hi]},
/// {normal: [mean, sigma]}, {choice: [...]}; a fixed value is {choice: [v]}).
struct AugmentationSpec {
  std::vector<RandomAxis> axes;  ///< path = the ImageAugmentation key ("motion_blur_px")
  SourceLocation location;       ///< where `augment:` is written
  /// True when nothing is augmented.
  bool empty() const { return axes.empty(); }
};

/// Parses `augment:`. Throws InputError (file:line, `augment.KEY`) for an unknown key, or a
/// distribution that can leave a key's range: motion_blur_px in [0, 100], brightness, contrast
/// and saturation in [0, 10], hue_deg in [-180, 180] (normal draws only for
/// motion_blur_angle_deg, which is unbounded).
AugmentationSpec parse_augmentation(const ConfigNode& augment);

/// The augmentation of sample `sample` under root seed `seed`: each axis drawn as sample_axis
/// draws (stream "dataset/augment/SAMPLE/KEY"), so a value depends only on (seed, sample, key).
/// Appends ("augment.KEY", value) for every axis to `drawn` when it is not null.
ImageAugmentation draw_augmentation(const AugmentationSpec& spec, std::uint64_t seed,
                                    std::uint64_t sample,
                                    std::vector<std::pair<std::string, std::string>>* drawn);

/// A writer that augments every image of each sample (a stereo pair's both views alike) and
/// passes it on to `inner`; labels, depth and object ids stay the unaugmented truth. The drawn
/// values join the sample's randomised values (the native format's labels and samples.csv
/// list them as `augment.KEY`), and the card gains a section on the model.
class AugmentingDatasetWriter final : public DatasetWriter {
 public:
  /// `inner`: the format's writer (not null); `spec`: what to draw.
  AugmentingDatasetWriter(std::unique_ptr<DatasetWriter> inner, AugmentationSpec spec);
  std::string format() const override { return inner_->format(); }
  /// The inner writer's answer, and refuses sensors other than `type: camera` / `type: rgbd`.
  std::string unsupported_sensor(const nlohmann::json& sensor) const override;
  /// Passes `info` on with the axes `augment.KEY` added to its randomised axes; keeps its seed.
  void begin(const DatasetInfo& info) override;
  void write(const DatasetSample& sample) override;
  void assign_splits(const std::vector<std::string>& split_of_sample) override {
    inner_->assign_splits(split_of_sample);
  }
  void finish() override { inner_->finish(); }
  std::string card_section() const override;

 private:
  std::unique_ptr<DatasetWriter> inner_;
  AugmentationSpec spec_;
  std::uint64_t seed_ = 0;
};

}  // namespace vtr
