#include "sensors/lidar_frame_io.h"

#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace vtr {

void range_colour(double s, unsigned char* rgb) {
  const double t = 1.0 - std::clamp(s, 0.0, 1.0);
  const auto channel = [](double x) {
    return static_cast<unsigned char>(std::lround(255.0 * std::clamp(1.5 - std::abs(x), 0.0, 1.0)));
  };
  rgb[0] = channel(4.0 * t - 3.0);
  rgb[1] = channel(4.0 * t - 2.0);
  rgb[2] = channel(4.0 * t - 1.0);
}

std::vector<float> lidar_range_image(const FlashLidarFrame& f) {
  std::vector<float> out(f.size(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (f.is_valid(i)) out[i] = f.range_m[i];
  }
  return out;
}

std::vector<float> lidar_intensity_image(const FlashLidarFrame& f) {
  std::vector<float> out(f.size(), std::numeric_limits<float>::quiet_NaN());
  for (std::size_t i = 0; i < out.size(); ++i) {
    if (f.is_valid(i)) out[i] = f.intensity_counts[i];
  }
  return out;
}

std::string lidar_range_png(const FlashLidarFrame& f, double max_range_m) {
  std::vector<unsigned char> rgb(f.size() * 3, 0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (f.is_valid(i)) range_colour(f.range_m[i] / max_range_m, &rgb[3 * i]);
  }
  return png_bytes(rgb, f.width, f.height);
}

std::string lidar_intensity_png(const FlashLidarFrame& f) {
  std::vector<unsigned char> rgb(f.size() * 3, 0);
  for (std::size_t i = 0; i < f.size(); ++i) {
    if (!f.is_valid(i)) continue;
    const auto grey =
        static_cast<unsigned char>(std::lround(255.0 * f.intensity_counts[i] / 4095.0));
    rgb[3 * i] = rgb[3 * i + 1] = rgb[3 * i + 2] = grey;
  }
  return png_bytes(rgb, f.width, f.height);
}

std::string base64_text(const std::string& bytes) {
  // Six bits at a time from the bytes, each mapped to its character; the last group is padded
  // with zero bits, then '=' brings the text to a multiple of four characters.
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string text(Encoder(bytes.begin()), Encoder(bytes.end()));
  text.append((4 - text.size() % 4) % 4, '=');
  return text;
}

}  // namespace vtr
