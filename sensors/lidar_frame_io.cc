#include "sensors/lidar_frame_io.h"

#include <stb/stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

namespace vtr {
namespace {

void append_png(void* context, void* data, int size) {
  static_cast<std::string*>(context)->append(static_cast<const char*>(data),
                                             static_cast<std::size_t>(size));
}

}  // namespace

std::string png_bytes(const std::vector<unsigned char>& rgb, int width, int height) {
  std::string out;
  stbi_write_png_to_func(append_png, &out, width, height, 3, rgb.data(), width * 3);
  return out;
}

void range_colour(double s, unsigned char* rgb) {
  const double t = 1.0 - std::clamp(s, 0.0, 1.0);
  const auto channel = [](double x) {
    return static_cast<unsigned char>(std::lround(255.0 * std::clamp(1.5 - std::abs(x), 0.0, 1.0)));
  };
  rgb[0] = channel(4.0 * t - 3.0);
  rgb[1] = channel(4.0 * t - 2.0);
  rgb[2] = channel(4.0 * t - 1.0);
}

std::string npy_float32_bytes(const std::vector<float>& values, int rows, int cols) {
  std::string header = "{'descr': '<f4', 'fortran_order': False, 'shape': (" +
                       std::to_string(rows) + ", " + std::to_string(cols) + "), }";
  const std::size_t unpadded = 10 + header.size() + 1;  // magic(6) version(2) length(2) ... '\n'
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  const auto length = static_cast<std::uint16_t>(header.size());
  out.push_back(static_cast<char>(length & 0xff));
  out.push_back(static_cast<char>(length >> 8));
  out += header;
  out.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(float));
  return out;
}

bool parse_npy_float32(const std::string& bytes, std::vector<float>& values, int& rows, int& cols) {
  if (bytes.size() < 10 || bytes.compare(0, 8, std::string("\x93NUMPY\x01\x00", 8)) != 0)
    return false;
  const std::size_t length =
      static_cast<unsigned char>(bytes[8]) | (static_cast<unsigned char>(bytes[9]) << 8);
  if (bytes.size() < 10 + length) return false;
  const std::string header = bytes.substr(10, length);
  if (header.find("'descr': '<f4'") == std::string::npos) return false;
  const std::size_t shape = header.find("'shape': (");
  if (shape == std::string::npos) return false;
  if (std::sscanf(header.c_str() + shape + 10, "%d, %d", &rows, &cols) != 2 || rows < 0 || cols < 0)
    return false;
  const std::size_t n = static_cast<std::size_t>(rows) * static_cast<std::size_t>(cols);
  if (bytes.size() != 10 + length + n * sizeof(float)) return false;
  values.resize(n);
  std::memcpy(values.data(), bytes.data() + 10 + length, n * sizeof(float));
  return true;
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

std::string pcd_binary_bytes(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<float>& intensity) {
  const std::string n = std::to_string(points.size());
  std::string out =
      "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z intensity\n"
      "SIZE 4 4 4 4\nTYPE F F F F\nCOUNT 1 1 1 1\nWIDTH " +
      n + "\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + n + "\nDATA binary\n";
  for (std::size_t i = 0; i < points.size(); ++i) {
    const float xyzi[4] = {static_cast<float>(points[i].x()), static_cast<float>(points[i].y()),
                           static_cast<float>(points[i].z()), intensity[i]};
    out.append(reinterpret_cast<const char*>(xyzi), sizeof xyzi);
  }
  return out;
}

}  // namespace vtr
