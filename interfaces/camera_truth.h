// Ground truth of a camera frame (simulator only): what the noise stage started from, kept apart
// from StereoCameraFrame so that flight code never sees it.
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <vector>

namespace vtr {

/// The ideal stage of the left (or only) image of a camera frame, same pixels as the image.
struct CameraTruth {
  std::uint64_t sequence = 0;            ///< the frame's sequence
  int width = 0;                         ///< columns, pixels
  int height = 0;                        ///< rows, pixels
  int channels = 1;                      ///< 3 (EO RGB) or 1 (IR)
  std::vector<float> radiance;           ///< noise-free radiance at the camera, W m^-2 sr^-1
  std::vector<float> depth_z_m;          ///< z-depth along the optical axis, metres; 0 = no hit
  std::vector<std::uint32_t> object_id;  ///< object id (body index + 1); 0 = background
  std::vector<Eigen::Isometry3d> body_poses_W;  ///< every world body (by index) at the left
                                                ///< exposure: the truth of a skewed pair too, m
  std::array<double, 3> p_WR_m{};  ///< right optical-frame origin in the world (stereo), m
  std::array<double, 4> q_WR_wxyz{1, 0, 0, 0};  ///< right optical-frame orientation (stereo)
};

}  // namespace vtr
