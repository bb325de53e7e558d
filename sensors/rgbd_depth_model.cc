#include "sensors/rgbd_depth_model.h"

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace vtr {
namespace {

// Pixels of the passive image whose block contrast sigma_Y / mean_Y is below min_contrast.
std::vector<std::uint8_t> textureless_mask(const IdealRangeImage& left,
                                           const RgbdDepthParams& params) {
  const int w = left.width, h = left.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (left.color_rgb.size() != 3 * n)
    throw std::invalid_argument("d435_depth_image: the emitter-off model needs color_rgb");
  cv::Mat y(h, w, CV_64F);
  for (std::size_t i = 0; i < n; ++i) {
    y.at<double>(static_cast<int>(i)) = 0.2126 * left.color_rgb[3 * i] +
                                        0.7152 * left.color_rgb[3 * i + 1] +
                                        0.0722 * left.color_rgb[3 * i + 2];
  }
  const cv::Size block(params.texture_block_px, params.texture_block_px);
  cv::Mat mean, mean_sq;
  cv::boxFilter(y, mean, CV_64F, block, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  cv::boxFilter(y.mul(y), mean_sq, CV_64F, block, cv::Point(-1, -1), true, cv::BORDER_REFLECT);
  std::vector<std::uint8_t> out(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const int k = static_cast<int>(i);
    const double m = mean.at<double>(k);
    const double var = std::max(0.0, mean_sq.at<double>(k) - m * m);
    out[i] = m <= 0.0 || std::sqrt(var) < params.texture_min_contrast * m ? 1 : 0;
  }
  return out;
}

}  // namespace

std::vector<DepthMaterial> depth_materials(const std::vector<RenderMaterial>& materials) {
  std::vector<DepthMaterial> out;
  out.reserve(materials.size());
  for (const RenderMaterial& m : materials) {
    out.push_back({(m.albedo_rgb.x() + m.albedo_rgb.y() + m.albedo_rgb.z()) / 3.0, m.specular});
  }
  return out;
}

void d435_depth_image(const IdealRangeImage& left, const IdealRangeImage& right,
                      const PinholeCamera& camera, const RgbdDepthParams& params,
                      const std::vector<DepthMaterial>& materials, RandomStream& stream,
                      std::vector<std::uint16_t>& depth, std::vector<std::uint8_t>* reasons) {
  const int w = camera.width, h = camera.height;
  const std::size_t n = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (left.width != w || left.height != h || right.width != w || right.height != h ||
      left.depth_z_m.size() != n || right.depth_z_m.size() != n || left.object_id.size() != n ||
      left.material_index.size() != n) {
    throw std::invalid_argument("d435_depth_image: image sizes do not match the camera");
  }
  std::vector<std::uint8_t> textureless;
  if (!params.emitter) textureless = textureless_mask(left, params);
  const double fb = camera.fx * params.baseline_m;  // disparity f b / z, pixel metres
  const double sigma_per_z2 = params.subpixel_sigma_px / fb;
  depth.assign(n, 0);
  if (reasons != nullptr) reasons->assign(n, kDepthValid);
  const auto z_at = [&](const std::vector<float>& z, int r, int c) {
    return static_cast<double>(z[static_cast<std::size_t>(r) * w + c]);
  };
  for (int r = 0; r < h; ++r) {
    for (int c = 0; c < w; ++c) {
      const std::size_t i = static_cast<std::size_t>(r) * w + c;
      const double z = left.depth_z_m[i];
      DepthPixelReason reason = kDepthValid;
      if (left.object_id[i] == 0 || z <= 0.0) {
        reason = kDepthNoHit;
      } else {
        if (left.material_index[i] >= materials.size())
          throw std::invalid_argument("d435_depth_image: material index out of range");
        const DepthMaterial& m = materials[left.material_index[i]];
        if (m.mean_albedo < params.dark_albedo) {
          reason = kDepthDark;
        } else if (m.specular > params.specular_max) {
          reason = kDepthSpecular;
        }
      }
      if (reason == kDepthValid) {
        const int dr[4] = {-1, 1, 0, 0}, dc[4] = {0, 0, -1, 1};
        for (int k = 0; k < 4 && reason == kDepthValid; ++k) {
          const int rr = r + dr[k], cc = c + dc[k];
          if (rr < 0 || rr >= h || cc < 0 || cc >= w) continue;
          const double zn = z_at(left.depth_z_m, rr, cc);
          if (zn <= 0.0 || std::abs(zn - z) > params.discontinuity_fraction * z)
            reason = kDepthDiscontinuity;
        }
      }
      if (reason == kDepthValid) {
        const double u_right = c + 0.5 - fb / z;
        const int c_right = static_cast<int>(std::floor(u_right));
        if (c_right < 0 || c_right >= w) {
          reason = kDepthShadow;
        } else {
          const double z_right = z_at(right.depth_z_m, r, c_right);
          if (z_right <= 0.0 || z_right < (1.0 - params.occlusion_tolerance_fraction) * z)
            reason = kDepthShadow;
        }
      }
      if (reason == kDepthValid && !textureless.empty() && textureless[i] != 0 &&
          stream.uniform() < params.textureless_invalid_probability) {
        reason = kDepthTextureless;
      }
      if (reason == kDepthValid) {
        const double z_meas = z + z * z * sigma_per_z2 * stream.normal();
        if (z_meas < params.min_m || z_meas > params.max_m) {
          reason = kDepthOutOfRange;
        } else {
          const double counts = std::round(z_meas / params.depth_unit_m);
          depth[i] = static_cast<std::uint16_t>(std::clamp(counts, 1.0, 65535.0));
        }
      }
      if (reasons != nullptr) (*reasons)[i] = reason;
    }
  }
}

void align_depth_to_color(const std::vector<std::uint16_t>& depth, const RgbdIntrinsics& depth_in,
                          const RgbdIntrinsics& other, const Eigen::Matrix3d& R,
                          const Eigen::Vector3d& T, double depth_unit_m,
                          std::vector<std::uint16_t>& aligned) {
  const std::size_t n_depth =
      static_cast<std::size_t>(depth_in.width) * static_cast<std::size_t>(depth_in.height);
  if (depth.size() != n_depth)
    throw std::invalid_argument("align_depth_to_color: depth size does not match its intrinsics");
  aligned.assign(static_cast<std::size_t>(other.width) * static_cast<std::size_t>(other.height), 0);
  const Eigen::Matrix3d& Ko = other.K;
  // Projection of a depth-frame point into `other`, OpenCV pixel coordinates.
  const auto project = [&](const Eigen::Vector3d& p_D) {
    const Eigen::Vector3d p_O = R * p_D + T;
    return Eigen::Vector2d(Ko(0, 0) * p_O.x() / p_O.z() + Ko(0, 2),
                           Ko(1, 1) * p_O.y() / p_O.z() + Ko(1, 2));
  };
  for (int y = 0; y < depth_in.height; ++y) {
    for (int x = 0; x < depth_in.width; ++x) {
      const std::uint16_t d = depth[static_cast<std::size_t>(y) * depth_in.width + x];
      if (d == 0) continue;
      const double z = d * depth_unit_m;
      const Eigen::Vector2d a = project(deproject_pixel(depth_in, x - 0.5, y - 0.5, z));
      const Eigen::Vector2d b = project(deproject_pixel(depth_in, x + 0.5, y + 0.5, z));
      const int x0 = static_cast<int>(a.x() + 0.5), y0 = static_cast<int>(a.y() + 0.5);
      const int x1 = static_cast<int>(b.x() + 0.5), y1 = static_cast<int>(b.y() + 0.5);
      if (x0 < 0 || y0 < 0 || x1 >= other.width || y1 >= other.height) continue;
      for (int v = y0; v <= y1; ++v) {
        for (int u = x0; u <= x1; ++u) {
          std::uint16_t& out = aligned[static_cast<std::size_t>(v) * other.width + u];
          out = out != 0 ? std::min(out, d) : d;
        }
      }
    }
  }
}

}  // namespace vtr
