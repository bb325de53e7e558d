// Image augmentation (engine/dataset/image_augmentation.h): the motion-blur kernel against the
// segment lengths worked out by hand, a blurred step against the analytic ramp, each colour
// jitter step against torchvision's formulas on hand-picked pixels, zero amplitudes as the
// identity, draws that depend only on (seed, sample, key), the wrapping writer, bad input.
#include "engine/dataset/image_augmentation.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>

#include "engine/input_error.h"

namespace vtr {
namespace image_augmentation_test {

DatasetImage image(int rows, int cols, int channels, const std::vector<std::uint8_t>& v) {
  DatasetImage im;
  im.name = "left";
  im.rows = rows;
  im.cols = cols;
  im.channels = channels;
  im.u8 = v;
  return im;
}

// A `rows` x `cols` grey image: 0 left of column `edge`, `high` from it on.
DatasetImage step(int rows, int cols, int edge, std::uint8_t high) {
  std::vector<std::uint8_t> v(static_cast<std::size_t>(rows) * cols, 0);
  for (int r = 0; r < rows; ++r)
    for (int c = edge; c < cols; ++c) v[static_cast<std::size_t>(r) * cols + c] = high;
  return image(rows, cols, 1, v);
}

AugmentationSpec spec_of(const std::string& yaml) {
  auto document = std::make_shared<ConfigDocument>();
  document->file = "augment.yaml";
  return parse_augmentation(ConfigNode(YAML::Load(yaml), "augment", document));
}

TEST(MotionBlurKernel, SegmentLengthsPerPixel) {
  int n = 0;
  // Horizontal, 4 px: the segment [-2, 2] covers half of the two outer pixels.
  std::vector<float> k = motion_blur_kernel(4.0, 0.0, &n);
  ASSERT_EQ(n, 5);
  const float row[5] = {0.125f, 0.25f, 0.25f, 0.25f, 0.125f};
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) EXPECT_NEAR(k[r * 5 + c], r == 2 ? row[c] : 0.0f, 1e-7) << r << c;
  // 45 deg, 2 sqrt(2) px from (-1, -1) to (1, 1): sqrt(2) inside the centre pixel, sqrt(2)/2 in
  // each diagonal neighbour, nothing in the pixels it touches at their corners.
  k = motion_blur_kernel(2.0 * std::sqrt(2.0), 45.0, &n);
  ASSERT_EQ(n, 5);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c) {
      const float expected = r != c ? 0.0f : r == 2 ? 0.5f : (r == 1 || r == 3) ? 0.25f : 0.0f;
      EXPECT_NEAR(k[r * 5 + c], expected, 1e-6) << r << c;
    }
  // Vertical (+y is down), 3 px: a column of thirds.
  k = motion_blur_kernel(3.0, 90.0, &n);
  ASSERT_EQ(n, 5);
  for (int r = 0; r < 5; ++r)
    for (int c = 0; c < 5; ++c)
      EXPECT_NEAR(k[r * 5 + c], c == 2 && r >= 1 && r <= 3 ? 1.0f / 3 : 0.0f, 1e-6) << r << c;
  // Any length and angle: the taps sum to one and are point-symmetric.
  for (double length : {0.3, 1.0, 2.7, 7.5})
    for (double angle : {-30.0, 10.0, 63.0, 135.0}) {
      k = motion_blur_kernel(length, angle, &n);
      double sum = 0;
      for (std::size_t i = 0; i < k.size(); ++i) {
        sum += k[i];
        EXPECT_NEAR(k[i], k[k.size() - 1 - i], 1e-6);
      }
      EXPECT_NEAR(sum, 1.0, 1e-6) << length << " " << angle;
    }
  EXPECT_THROW(motion_blur_kernel(0.0, 0.0, &n), std::invalid_argument);
}

TEST(AugmentImage, MotionBlurOfAStepIsTheAnalyticRamp) {
  // A uniform motion of L px smears the edge at x = 19.5 (between columns 19 and 20) into a
  // ramp: pixel x sees the share of [x - L/2, x + L/2] right of the edge.
  for (double length : {3.0, 4.0, 5.5}) {
    for (double angle : {0.0, 180.0}) {
      DatasetImage im = step(6, 40, 20, 200);
      ImageAugmentation a;
      a.motion_blur_px = length;
      a.motion_blur_angle_deg = angle;
      augment_image(im, a);
      for (int r = 0; r < 6; ++r)
        for (int c = 0; c < 40; ++c) {
          const double share = std::clamp((c + 0.5 * length - 19.5) / length, 0.0, 1.0);
          EXPECT_NEAR(im.u8[static_cast<std::size_t>(r) * 40 + c], 200.0 * share, 0.5)
              << "L " << length << " angle " << angle << " col " << c;
        }
    }
  }
  // A horizontal motion leaves a horizontal edge alone; a vertical one ramps it.
  std::vector<std::uint8_t> v(40 * 6, 0);
  for (int r = 0; r < 20; ++r)
    for (int c = 0; c < 6; ++c) v[static_cast<std::size_t>(r + 20) * 6 + c] = 90;
  const DatasetImage rows = image(40, 6, 1, v);
  DatasetImage im = rows;
  ImageAugmentation a;
  a.motion_blur_px = 3.0;
  augment_image(im, a);
  EXPECT_EQ(im.u8, rows.u8);
  a.motion_blur_angle_deg = 90.0;
  im = rows;
  augment_image(im, a);
  EXPECT_EQ(im.u8[19 * 6 + 2], 30);  // 90 / 3
  EXPECT_EQ(im.u8[20 * 6 + 2], 60);
  EXPECT_EQ(im.u8[21 * 6 + 2], 90);
}

TEST(AugmentImage, ColourJitterStepsAsTorchvisionDefinesThem) {
  const DatasetImage grey = image(1, 2, 1, {100, 200});
  ImageAugmentation a;
  a.brightness = 1.5;  // 150, 300 -> clamped to 255
  DatasetImage im = grey;
  augment_image(im, a);
  EXPECT_EQ(im.u8, (std::vector<std::uint8_t>{150, 255}));
  a = {};
  a.contrast = 0.5;  // about the mean 150: 125, 175
  im = grey;
  augment_image(im, a);
  EXPECT_EQ(im.u8, (std::vector<std::uint8_t>{125, 175}));
  a = {};
  a.saturation = 0.0;  // grey = 0.299 * 200 + 0.587 * 100 + 0.114 * 50 = 124.2
  im = image(1, 1, 3, {200, 100, 50});
  augment_image(im, a);
  EXPECT_EQ(im.u8, (std::vector<std::uint8_t>{124, 124, 124}));
  a.saturation = 2.0;  // 124.2 + 2 (x - 124.2): 275.8 -> 255, 75.8, -24.2 -> 0
  im = image(1, 1, 3, {200, 100, 50});
  augment_image(im, a);
  EXPECT_EQ(im.u8, (std::vector<std::uint8_t>{255, 76, 0}));
  a = {};
  a.hue_deg = 120.0;  // red -> green, green -> blue
  im = image(1, 2, 3, {255, 0, 0, 0, 255, 0});
  augment_image(im, a);
  EXPECT_EQ(im.u8, (std::vector<std::uint8_t>{0, 255, 0, 0, 0, 255}));
  a.hue_deg = -120.0;  // red -> blue
  im = image(1, 1, 3, {255, 0, 0});
  augment_image(im, a);
  EXPECT_EQ(im.u8, (std::vector<std::uint8_t>{0, 0, 255}));
  // 16-bit IR counts: brightness scales the counts, saturation and hue do nothing.
  DatasetImage ir;
  ir.rows = 1, ir.cols = 2, ir.channels = 1, ir.bit_depth = 16, ir.u16 = {1000, 40000};
  a = {};
  a.brightness = 2.0;
  a.saturation = 0.0;
  a.hue_deg = 50.0;
  augment_image(ir, a);
  EXPECT_EQ(ir.u16, (std::vector<std::uint16_t>{2000, 65535}));
}

TEST(AugmentImage, ZeroAmplitudesAreTheIdentity) {
  std::vector<std::uint8_t> v;
  for (int i = 0; i < 12 * 9 * 3; ++i) v.push_back(static_cast<std::uint8_t>((i * 37) % 256));
  const DatasetImage original = image(9, 12, 3, v);
  const AugmentationSpec spec = spec_of(
      "{motion_blur_px: {choice: [0]}, motion_blur_angle_deg: {uniform: [0, 180]}, "
      "brightness: {choice: [1]}, contrast: {choice: [1.0]}, saturation: {choice: [1]}, "
      "hue_deg: {choice: [0]}}");
  for (std::uint64_t sample = 0; sample < 5; ++sample) {
    DatasetImage im = original;
    augment_image(im, draw_augmentation(spec, 11, sample, nullptr));
    EXPECT_EQ(im.u8, original.u8) << sample;
  }
}

TEST(DrawAugmentation, DependsOnlyOnSeedSampleAndKey) {
  const AugmentationSpec spec = spec_of(
      "{motion_blur_px: {uniform: [0, 6]}, brightness: {uniform: [0.7, 1.3]}, "
      "hue_deg: {uniform: [-10, 10]}}");
  std::vector<std::pair<std::string, std::string>> drawn;
  const ImageAugmentation a = draw_augmentation(spec, 5, 3, &drawn);
  ASSERT_EQ(drawn.size(), 3u);
  EXPECT_EQ(drawn[0].first, "augment.motion_blur_px");
  EXPECT_EQ(std::stod(drawn[1].second), a.brightness);
  EXPECT_GE(a.motion_blur_px, 0.0);
  EXPECT_LT(a.motion_blur_px, 6.0);
  EXPECT_GE(a.brightness, 0.7);
  EXPECT_LT(a.brightness, 1.3);
  const ImageAugmentation same = draw_augmentation(spec, 5, 3, nullptr);
  EXPECT_EQ(same.motion_blur_px, a.motion_blur_px);
  EXPECT_EQ(same.hue_deg, a.hue_deg);
  EXPECT_NE(draw_augmentation(spec, 5, 4, nullptr).brightness, a.brightness);
  EXPECT_NE(draw_augmentation(spec, 6, 3, nullptr).brightness, a.brightness);
  // Another axis does not move this one's draws.
  const AugmentationSpec fewer = spec_of("{brightness: {uniform: [0.7, 1.3]}}");
  EXPECT_EQ(draw_augmentation(fewer, 5, 3, nullptr).brightness, a.brightness);
}

// Keeps what it is given.
class Keep final : public DatasetWriter {
 public:
  std::string format() const override { return "keep"; }
  void begin(const DatasetInfo& info) override { info_ = info; }
  void write(const DatasetSample& s) override { samples_.push_back(s); }
  void finish() override {}
  std::string card_section() const override { return "## Files (format `keep`)\n"; }
  DatasetInfo info_;
  std::vector<DatasetSample> samples_;
};

TEST(AugmentingDatasetWriter, AugmentsEveryImageAlikeAndRecordsTheDraws) {
  auto keep = std::make_unique<Keep>();
  Keep* kept = keep.get();
  const char* kSpec = "{motion_blur_px: {uniform: [2, 5]}, brightness: {uniform: [0.5, 0.9]}}";
  AugmentingDatasetWriter w(std::move(keep), spec_of(kSpec));
  EXPECT_EQ(w.format(), "keep");
  EXPECT_NE(w.unsupported_sensor({{"sensor", "lidar"}, {"type", "flash_lidar"}}).find("camera"),
            std::string::npos);
  EXPECT_EQ(w.unsupported_sensor({{"sensor", "cam"}, {"type", "camera"}}), "");
  DatasetInfo info;
  info.seed = 9;
  info.randomised_axes = {"sensors.cam.exposure_s"};
  w.begin(info);
  EXPECT_EQ(kept->info_.randomised_axes,
            (std::vector<std::string>{"sensors.cam.exposure_s", "augment.motion_blur_px",
                                      "augment.brightness"}));
  DatasetSample s;
  s.index = 4;
  s.images = {step(8, 30, 15, 200), step(8, 30, 15, 200)};
  s.images[1].name = "right";
  s.randomised = {{"sensors.cam.exposure_s", "0.0002"}};
  s.channels.push_back({"object_id", "id", 8, 30, {}, std::vector<std::uint32_t>(240, 1)});
  w.write(s);
  ASSERT_EQ(kept->samples_.size(), 1u);
  const DatasetSample& out = kept->samples_[0];
  ASSERT_EQ(out.randomised.size(), 3u);
  const ImageAugmentation a = draw_augmentation(spec_of(kSpec), 9, 4, nullptr);
  EXPECT_EQ(std::stod(out.randomised[1].second), a.motion_blur_px);
  DatasetImage expected = step(8, 30, 15, 200);
  augment_image(expected, a);
  EXPECT_EQ(out.images[0].u8, expected.u8);
  EXPECT_EQ(out.images[1].u8, expected.u8) << "both views alike";
  EXPECT_NE(out.images[0].u8, step(8, 30, 15, 200).u8);
  EXPECT_EQ(out.channels[0].u32, s.channels[0].u32) << "the truth is not augmented";
  const std::string card = w.card_section();
  EXPECT_NE(card.find("## Files (format `keep`)"), std::string::npos);
  EXPECT_NE(card.find("| `motion_blur_px` | uniform [2, 5) |"), std::string::npos) << card;
}

TEST(ParseAugmentation, BadInputNamesTheKey) {
  const auto error = [](const std::string& yaml) {
    try {
      spec_of(yaml);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("{blur_px: {uniform: [0, 1]}}").find("augment.blur_px"), std::string::npos);
  EXPECT_NE(error("{blur_px: {uniform: [0, 1]}}").find("motion_blur_px"), std::string::npos);
  // A misspelt key gets the project's did-you-mean.
  EXPECT_NE(error("{brightnes: {uniform: [0.5, 1]}}").find("(did you mean 'brightness'?)"),
            std::string::npos);
  EXPECT_NE(error("{brightness: {uniform: [-0.5, 1.5]}}").find("augment.brightness"),
            std::string::npos);
  EXPECT_NE(error("{motion_blur_px: {normal: [2, 1]}}").find("normal draws can leave [0, 100]"),
            std::string::npos);
  EXPECT_NE(error("{hue_deg: {choice: [10, abc]}}").find("choice `abc`"), std::string::npos);
  EXPECT_NE(error("{contrast: 1.2}").find("augment.contrast"), std::string::npos);
  EXPECT_EQ(error("{motion_blur_angle_deg: {normal: [0, 30]}}"), "no error");
}

}  // namespace image_augmentation_test
}  // namespace vtr
