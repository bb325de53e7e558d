#include "engine/array_io.h"

#include <cstdio>
#include <cstring>

namespace vtr {

namespace {

// .npy bytes of a row-major 2-D array whose elements are `descr` (e.g. "<f4").
std::string npy_bytes(const char* descr, const void* data, std::size_t bytes, int rows, int cols) {
  std::string header = std::string("{'descr': '") + descr +
                       "', 'fortran_order': False, 'shape': (" + std::to_string(rows) + ", " +
                       std::to_string(cols) + "), }";
  const std::size_t unpadded = 10 + header.size() + 1;  // magic(6) version(2) length(2) ... '\n'
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  const auto length = static_cast<std::uint16_t>(header.size());
  out.push_back(static_cast<char>(length & 0xff));
  out.push_back(static_cast<char>(length >> 8));
  out += header;
  out.append(static_cast<const char*>(data), bytes);
  return out;
}

}  // namespace

std::string npy_float32_bytes(const std::vector<float>& values, int rows, int cols) {
  return npy_bytes("<f4", values.data(), values.size() * sizeof(float), rows, cols);
}

std::string npy_uint32_bytes(const std::vector<std::uint32_t>& values, int rows, int cols) {
  return npy_bytes("<u4", values.data(), values.size() * sizeof(std::uint32_t), rows, cols);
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
