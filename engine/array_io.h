// Array and point-cloud file codecs: NumPy .npy (format 1.0) and binary PCD (v0.7).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <vector>

namespace vtr {

/// .npy bytes of a row-major float32 array of shape (rows, cols).
std::string npy_float32_bytes(const std::vector<float>& values, int rows, int cols);
/// .npy bytes of a row-major uint32 array of shape (rows, cols) (e.g. per-pixel object ids).
std::string npy_uint32_bytes(const std::vector<std::uint32_t>& values, int rows, int cols);

/// Parses .npy bytes written by npy_float32_bytes; returns false on anything else.
bool parse_npy_float32(const std::string& bytes, std::vector<float>& values, int& rows, int& cols);

/// Binary PCD (v0.7) bytes of points (sensor optical frame, metres) with an intensity field.
std::string pcd_binary_bytes(const std::vector<Eigen::Vector3d>& points,
                             const std::vector<float>& intensity);

}  // namespace vtr
