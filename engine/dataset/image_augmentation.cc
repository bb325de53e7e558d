#include "engine/dataset/image_augmentation.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "engine/dataset/dataset_card.h"
#include "engine/did_you_mean.h"
#include "engine/number_format.h"

namespace vtr {
namespace {

constexpr double kPi = 3.14159265358979323846;

// One augmentation key: its range (infinite ends: normal draws allowed) and its field.
struct KeyRange {
  const char* key;
  double lo, hi;
  double ImageAugmentation::*field;
};
const KeyRange kKeys[] = {
    {"motion_blur_px", 0.0, 100.0, &ImageAugmentation::motion_blur_px},
    {"motion_blur_angle_deg", -std::numeric_limits<double>::infinity(),
     std::numeric_limits<double>::infinity(), &ImageAugmentation::motion_blur_angle_deg},
    {"brightness", 0.0, 10.0, &ImageAugmentation::brightness},
    {"contrast", 0.0, 10.0, &ImageAugmentation::contrast},
    {"saturation", 0.0, 10.0, &ImageAugmentation::saturation},
    {"hue_deg", -180.0, 180.0, &ImageAugmentation::hue_deg},
};

const KeyRange* find_key(const std::string& key) {
  for (const KeyRange& k : kKeys)
    if (key == k.key) return &k;
  return nullptr;
}

// Length of the part t in [0, 1] of p + t d inside [x0, x1] x [y0, y1] (Liang-Barsky), in units
// of |d|.
double inside_fraction(double px, double py, double dx, double dy, double x0, double x1, double y0,
                       double y1) {
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-dx, dx, -dy, dy};
  const double q[4] = {px - x0, x1 - px, py - y0, y1 - py};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return 0.0;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0)
      t0 = std::max(t0, t);
    else
      t1 = std::min(t1, t);
  }
  return std::max(0.0, t1 - t0);
}

// The grey value 0.299 R + 0.587 G + 0.114 B of a float RGB image (or the image itself).
cv::Mat grey_of(const cv::Mat& image) {
  if (image.channels() == 1) return image.clone();
  cv::Mat grey;
  cv::transform(image, grey, cv::Matx13f(0.299f, 0.587f, 0.114f));
  return grey;
}

void clamp(cv::Mat& image, double max_value) {
  cv::min(image, max_value, image);
  cv::max(image, 0.0, image);
}

}  // namespace

std::vector<float> motion_blur_kernel(double length_px, double angle_deg, int* size) {
  if (!(length_px > 0.0) || !std::isfinite(length_px) || !std::isfinite(angle_deg))
    throw std::invalid_argument("motion_blur_kernel: length must be positive and finite");
  const int r = static_cast<int>(std::ceil(0.5 * length_px));
  const int n = 2 * r + 1;
  const double a = angle_deg * kPi / 180.0;
  const double dx = length_px * std::cos(a), dy = length_px * std::sin(a);
  std::vector<double> w(static_cast<std::size_t>(n) * n, 0.0);
  double sum = 0.0;
  for (int row = 0; row < n; ++row)
    for (int col = 0; col < n; ++col) {
      const double x = col - r, y = row - r;
      const double f =
          inside_fraction(-0.5 * dx, -0.5 * dy, dx, dy, x - 0.5, x + 0.5, y - 0.5, y + 0.5);
      w[static_cast<std::size_t>(row) * n + col] = f;
      sum += f;
    }
  // The squares tile the plane, so sum is 1 up to rounding (a segment along a shared edge would
  // count twice; through the centre it meets edges at points only).
  std::vector<float> out(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) out[i] = static_cast<float>(w[i] / sum);
  *size = n;
  return out;
}

void augment_image(DatasetImage& image, const ImageAugmentation& a) {
  const bool blur = a.motion_blur_px > 0.0;
  const bool colour = image.channels == 3;
  const bool brightness = a.brightness != 1.0, contrast = a.contrast != 1.0;
  const bool saturation = colour && a.saturation != 1.0, hue = colour && a.hue_deg != 0.0;
  if (!blur && !brightness && !contrast && !saturation && !hue) return;
  if (image.channels != 1 && image.channels != 3)
    throw std::invalid_argument("augment_image: images must have 1 or 3 channels");
  const bool deep = image.bit_depth == 16;
  const double max_value = deep ? 65535.0 : 255.0;
  const int type = CV_MAKETYPE(deep ? CV_16U : CV_8U, image.channels);
  const std::size_t count = static_cast<std::size_t>(image.rows) * image.cols * image.channels;
  if ((deep ? image.u16.size() : image.u8.size()) != count)
    throw std::invalid_argument("augment_image: pixel count does not match the image size");
  void* data = deep ? static_cast<void*>(image.u16.data()) : static_cast<void*>(image.u8.data());
  cv::Mat pixels(image.rows, image.cols, type, data);  // wraps the image's own buffer
  cv::Mat x;
  pixels.convertTo(x, CV_MAKETYPE(CV_32F, image.channels));

  if (blur) {
    int n = 0;
    std::vector<float> taps = motion_blur_kernel(a.motion_blur_px, a.motion_blur_angle_deg, &n);
    const cv::Mat kernel(n, n, CV_32F, taps.data());
    cv::Mat blurred;
    cv::filter2D(x, blurred, -1, kernel, cv::Point(-1, -1), 0.0, cv::BORDER_REPLICATE);
    x = blurred;
  }
  if (brightness) {
    x *= a.brightness;
    clamp(x, max_value);
  }
  if (contrast) {
    const double mean = cv::mean(grey_of(x))[0];
    x.convertTo(x, -1, a.contrast, (1.0 - a.contrast) * mean);
    clamp(x, max_value);
  }
  if (saturation) {
    cv::Mat grey3;
    cv::cvtColor(grey_of(x), grey3, cv::COLOR_GRAY2RGB);
    cv::addWeighted(x, a.saturation, grey3, 1.0 - a.saturation, 0.0, x);
    clamp(x, max_value);
  }
  if (hue) {
    // OpenCV's float HSV: RGB in [0, 1], H in degrees [0, 360).
    cv::Mat hsv;
    cv::cvtColor(x * (1.0 / max_value), hsv, cv::COLOR_RGB2HSV);
    std::vector<cv::Mat> planes;
    cv::split(hsv, planes);
    planes[0].forEach<float>([&a](float& h, const int*) {
      double shifted = std::fmod(h + a.hue_deg, 360.0);
      if (shifted < 0.0) shifted += 360.0;
      h = static_cast<float>(shifted);
    });
    cv::merge(planes, hsv);
    cv::cvtColor(hsv, x, cv::COLOR_HSV2RGB);
    x *= max_value;
    clamp(x, max_value);
  }
  x.convertTo(pixels, type);  // rounds to nearest, into the image's buffer
}

AugmentationSpec parse_augmentation(const ConfigNode& augment) {
  AugmentationSpec spec;
  spec.location = augment.location();
  spec.axes = parse_random_axes(augment);
  for (const RandomAxis& axis : spec.axes) {
    const KeyRange* k = find_key(axis.path);
    const std::string key = "augment." + axis.path;
    if (k == nullptr) {
      std::string known;
      std::vector<std::string> names;
      for (const KeyRange& x : kKeys) {
        known += std::string(known.empty() ? "" : ", ") + x.key;
        names.emplace_back(x.key);
      }
      throw InputError(
          axis.location, key,
          "unknown augmentation" + did_you_mean(axis.path, names) + "; known: " + known);
    }
    const std::string range = "[" + format_number(k->lo) + ", " + format_number(k->hi) + "]";
    const AxisDistribution& d = axis.distribution;
    switch (d.kind) {
      case AxisDistribution::Kind::kUniform:
        if (!(d.a >= k->lo && d.b <= k->hi && d.a <= d.b))
          throw InputError(axis.location, key,
                           "uniform [" + format_number(d.a) + ", " + format_number(d.b) +
                               "] must lie in " + range);
        break;
      case AxisDistribution::Kind::kNormal:
        if (std::isfinite(k->lo) || std::isfinite(k->hi))
          throw InputError(axis.location, key,
                           "normal draws can leave " + range + "; use uniform or choice");
        break;
      case AxisDistribution::Kind::kChoice:
        for (const std::string& c : d.choices) {
          double v = std::numeric_limits<double>::quiet_NaN();
          try {
            std::size_t used = 0;
            v = std::stod(c, &used);
            if (used != c.size()) v = std::numeric_limits<double>::quiet_NaN();
          } catch (const std::exception&) {
          }
          if (!(v >= k->lo && v <= k->hi))
            throw InputError(axis.location, key, "choice `" + c + "` must be a number in " + range);
        }
        break;
    }
  }
  return spec;
}

ImageAugmentation draw_augmentation(const AugmentationSpec& spec, std::uint64_t seed,
                                    std::uint64_t sample,
                                    std::vector<std::pair<std::string, std::string>>* drawn) {
  ImageAugmentation a;
  for (const RandomAxis& axis : spec.axes) {
    const KeyRange* k = find_key(axis.path);
    if (k == nullptr) throw std::invalid_argument("unknown augmentation " + axis.path);
    const std::string value = sample_axis(axis, seed, sample, "dataset/augment");
    a.*(k->field) = std::stod(value);
    if (drawn != nullptr) drawn->emplace_back("augment." + axis.path, value);
  }
  return a;
}

AugmentingDatasetWriter::AugmentingDatasetWriter(std::unique_ptr<DatasetWriter> inner,
                                                 AugmentationSpec spec)
    : inner_(std::move(inner)), spec_(std::move(spec)) {
  if (!inner_) throw std::invalid_argument("AugmentingDatasetWriter: no writer");
}

std::string AugmentingDatasetWriter::unsupported_sensor(const nlohmann::json& sensor) const {
  std::string why = inner_->unsupported_sensor(sensor);
  if (!why.empty()) return why;
  const std::string type = sensor.value("type", std::string());
  if (type == "camera" || type == "rgbd") return {};
  return "image augmentation (the randomisation file's `augment:`) needs a camera or rgbd "
         "sensor; sensor '" +
         sensor.value("sensor", std::string()) + "' is a " + type;
}

void AugmentingDatasetWriter::begin(const DatasetInfo& info) {
  seed_ = info.seed;
  DatasetInfo with_augment = info;
  for (const RandomAxis& axis : spec_.axes)
    with_augment.randomised_axes.push_back("augment." + axis.path);
  inner_->begin(with_augment);
}

void AugmentingDatasetWriter::write(const DatasetSample& sample) {
  DatasetSample augmented = sample;
  const ImageAugmentation a = draw_augmentation(spec_, seed_, sample.index, &augmented.randomised);
  for (DatasetImage& image : augmented.images) augment_image(image, a);
  inner_->write(augmented);
}

std::string AugmentingDatasetWriter::card_section() const {
  std::string rows;
  for (const RandomAxis& axis : spec_.axes)
    rows += "| `" + axis.path + "` | " + distribution_text(axis.distribution) + " |\n";
  return inner_->card_section() + R"(
## Image augmentation

Every sample draws its own image augmentation (seeded by the root seed, the sample index and the
key; the drawn values are each sample's `augment.KEY` randomised values) and every stored image
of it (both views of a stereo pair alike) gets, in this order: a linear motion blur of
`motion_blur_px` pixels in direction `motion_blur_angle_deg` (from image +x towards +y; kernel
taps = the length of the motion segment inside each pixel square, borders replicated), then
torchvision's ColorJitter steps in fixed order on the 8-bit sRGB (or 16-bit) values, clamped
after each: brightness x' = b x, contrast x' = c x + (1 - c) mean(grey), saturation
x' = s x + (1 - s) grey (RGB only), hue rotation by `hue_deg` in HSV (RGB only), with
grey = 0.299 R + 0.587 G + 0.114 B. Labels, depth and object ids are those of the unaugmented
image (boxes do not grow with the blur).

| key | distribution |
|---|---|
)" + rows;
}

}  // namespace vtr
