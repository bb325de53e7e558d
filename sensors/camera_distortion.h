// Lens distortion for cameras in OpenCV's model (k1, k2, p1, p2, k3): the renderer draws an ideal
// pinhole image of a slightly larger "covering" camera, and DistortionRemap resamples it into the
// distorted image of the output camera, so that cv::undistort with the exported K and D inverts it.
//
// Pixel conventions. vtr's PinholeCamera puts pixel (row r, col c)'s centre at u = c + 0.5,
// v = r + 0.5 (its ray is ((c + 0.5 - cx) / fx, (r + 0.5 - cy) / fy, 1)). OpenCV puts pixel
// centres at integer coordinates (u = c). The same camera therefore has
//   cx_opencv = cx_vtr - 0.5,  cy_opencv = cy_vtr - 0.5
// in the K matrix exported to OpenCV (opencv_camera_matrix); fx, fy are the same.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/render/range_renderer.h"

namespace vtr {

/// OpenCV distortion coefficients in OpenCV's order: k1, k2, p1, p2, k3 (dimensionless).
using DistortionCoefficients = std::array<double, 5>;

/// True when every coefficient is zero.
bool is_zero_distortion(const DistortionCoefficients& d);

/// The OpenCV camera matrix K of `camera` (principal point moved by -0.5 px, see above), pixels.
Eigen::Matrix3d opencv_camera_matrix(const PinholeCamera& camera);

/// The ideal pinhole camera to render so that the undistorted ray of every pixel of `output`
/// (distorted by `d`) falls inside it with a 2-pixel margin for bilinear sampling: same fx, fy,
/// near and far as `output`, size and principal point grown to the bounding box of the
/// undistorted border-pixel centres (cv::undistortPoints; for an invertible distortion the border
/// of the output image maps to the border of the undistorted region, so the border bounds it).
/// Returns `output` itself when `d` is all zero.
PinholeCamera covering_render_camera(const PinholeCamera& output, const DistortionCoefficients& d);

/// Per output (distorted) pixel, where to sample the ideal render: the output pixel centre is
/// undistorted (cv::undistortPoints, iterated to 1e-6 px and checked by re-distorting it with
/// cv::projectPoints) and projected into `render`. Pixels whose ray is outside the render, or whose
/// undistortion did not converge, are invalid and read 0.
class DistortionRemap {
 public:
  /// Remap from images of `render` to the image of `output` distorted by `d`. Identity (a copy)
  /// when `d` is all zero and `render` has the geometry (size, fx, fy, cx, cy) of `output`.
  DistortionRemap(const PinholeCamera& output, const DistortionCoefficients& d,
                  const PinholeCamera& render);

  /// Bilinear resampling (radiance, intensities): `src` holds render.width x render.height
  /// pixels of `channels` interleaved floats, `dst` receives output.width x output.height pixels
  /// of `channels` floats. Taps beyond the render's edge repeat its edge pixel.
  void apply_linear(const float* src, int channels, float* dst) const;

  /// Nearest-pixel resampling, for values that must not be blended (depth, object ids, material
  /// indices); same layout as apply_linear. Invalid pixels read T{} (0).
  template <typename T>
  void apply_nearest(const T* src, int channels, T* dst) const;

  bool is_identity() const { return identity_; }           ///< a plain copy
  int output_width() const { return output_width_; }       ///< pixels
  int output_height() const { return output_height_; }     ///< pixels
  int render_width() const { return render_width_; }       ///< pixels
  int render_height() const { return render_height_; }     ///< pixels
  std::size_t invalid_pixels() const { return invalid_; }  ///< output pixels that read 0

  /// Render-image coordinates (OpenCV convention: pixel centres at integers) sampled for output
  /// pixel `index` (row-major): the pixel itself for the identity, NaN when invalid.
  Eigen::Vector2d sample_point(std::size_t index) const;

 private:
  struct Tap {
    std::int32_t i00 = -1;  // render pixel of the top-left bilinear tap; -1 = invalid
    std::int32_t dx = 0;    // pixel step to the right tap (0 at the right edge)
    std::int32_t dy = 0;    // pixel step to the lower tap (0 at the bottom edge)
    float fx = 0.f;         // weight of the right taps
    float fy = 0.f;         // weight of the lower taps
  };

  bool identity_ = false;
  int output_width_ = 0;
  int output_height_ = 0;
  int render_width_ = 0;
  int render_height_ = 0;
  std::size_t invalid_ = 0;
  std::vector<Tap> taps_;              // per output pixel (empty for identity)
  std::vector<std::int32_t> nearest_;  // per output pixel, render pixel or -1
  std::vector<float> points_;          // per output pixel, sampled (x, y)
};

template <typename T>
void DistortionRemap::apply_nearest(const T* src, int channels, T* dst) const {
  const std::size_t ch = static_cast<std::size_t>(channels);
  const std::size_t n = static_cast<std::size_t>(output_width_) * output_height_;
  if (identity_) {
    std::copy(src, src + n * ch, dst);
    return;
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t s = nearest_[i];
    for (std::size_t c = 0; c < ch; ++c) {
      dst[i * ch + c] = s < 0 ? T{} : src[static_cast<std::size_t>(s) * ch + c];
    }
  }
}

}  // namespace vtr
