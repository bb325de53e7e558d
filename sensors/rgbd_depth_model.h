// The D435-like active-stereo depth model (issue 20 item 1; seed 001's RealSense D435): a pure
// function from the ideal renders of the two IR imagers to the 16-bit depth image, and the
// depth -> colour reprojection (rs2::align). No renderer, no scenario: tests feed it synthetic
// images.
//
// The model, per pixel (r, c) of the LEFT imager (the reference and the depth origin), in this
// order; the first rule that fails makes the pixel invalid (0) and names the reason:
//  1. no_hit: nothing rendered there (sky).
//  2. dark / specular: the surface's material has mean diffuse albedo < dark_albedo (too little
//     signal for either the projector's dots or ambient texture) or specular reflectance
//     > specular_max (the dots and the texture are mirrored away: no stereo match).
//  3. discontinuity: a 4-neighbour is sky or its true z differs by more than
//     discontinuity_fraction * z (the stereo block straddles two depths and the D435's
//     left-right check rejects it).
//  4. shadow: the surface point must be seen by the RIGHT imager too. The right imager sits at
//     +baseline b along the left's optical x and is parallel, so the point seen at column centre
//     u = c + 0.5 lands at u_R = u - f b / z in the right image (same row). The pixel is invalid
//     when u_R leaves the right image, when the right pixel floor(u_R) is sky, or when it sees a
//     nearer surface, z_R < (1 - occlusion_tolerance_fraction) z. A near object thus hides a
//     band of the background to the LEFT of its left edge (seen from the left imager), of width
//     f b (1 / z_near - 1 / z_far) pixels, and the leftmost f b / z columns have no partner.
//  5. textureless (emitter off only): with the projector on, its dots texture every surface and
//     no pixel is lost here. With it off, the passive IR image (taken as the luminance of the
//     rendered radiance, Y = 0.2126 R + 0.7152 G + 0.0722 B) must have texture: in the
//     texture_block_px square block around the pixel, the contrast sigma_Y / mean_Y (box
//     filters of Y and Y^2) below texture_min_contrast marks the pixel textureless, and a
//     textureless pixel is invalid with probability textureless_invalid_probability (one
//     uniform draw per textureless pixel).
//  6. noise: z_meas = z + sigma_z N(0, 1) with sigma_z = z^2 sigma_d / (f b) (the stereo
//     triangulation error for a disparity error of sigma_d pixels; f = the depth focal length
//     in pixels, b the baseline), one normal draw per pixel that got here.
//  7. out_of_range: z_meas < min_m or z_meas > max_m.
//  8. quantisation: round(z_meas / depth_unit_m), at least 1, at most 65535.
// Draws come from `stream` in row-major pixel order, so the same stream state gives the same
// bytes.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "engine/random_stream.h"
#include "engine/render/range_renderer.h"
#include "interfaces/rgbd_frame.h"
#include "sensors/rgbd_params.h"

namespace vtr {

/// Why a depth pixel is invalid (the model's rules above); kDepthValid for a valid one.
enum DepthPixelReason : std::uint8_t {
  kDepthValid = 0,
  kDepthNoHit = 1,
  kDepthDark = 2,
  kDepthSpecular = 3,
  kDepthDiscontinuity = 4,
  kDepthShadow = 5,
  kDepthTextureless = 6,
  kDepthOutOfRange = 7,
};

/// What the depth model needs to know of a renderer material.
struct DepthMaterial {
  double mean_albedo = 0.7;  ///< mean of the linear diffuse albedo's R, G, B, 0..1
  double specular = 0.0;     ///< Blinn-Phong specular reflectance, 0..1
};

/// The depth-model view of renderer materials (by renderer material index).
std::vector<DepthMaterial> depth_materials(const std::vector<RenderMaterial>& materials);

/// The depth image of one frame. left: the left imager's render (depth_z_m, object_id,
/// material_index and, when params.emitter is false, color_rgb); right: the right imager's
/// render (depth_z_m), same size; camera: both imagers' pinhole (vtr pixel-centre convention,
/// fx in pixels). Fills depth (width * height counts of params.depth_unit_m, 0 = invalid) and,
/// when reasons is not null, the DepthPixelReason of every pixel. Throws std::invalid_argument
/// when the images' sizes disagree with the camera or a material index is out of range.
void d435_depth_image(const IdealRangeImage& left, const IdealRangeImage& right,
                      const PinholeCamera& camera, const RgbdDepthParams& params,
                      const std::vector<DepthMaterial>& materials, RandomStream& stream,
                      std::vector<std::uint16_t>& depth,
                      std::vector<std::uint8_t>* reasons = nullptr);

/// rs2::align of a depth image into another camera (librealsense align_z_to_other): each valid
/// depth pixel (x, y) is deprojected at its corners (x - 0.5, y - 0.5) and (x + 0.5, y + 0.5)
/// (OpenCV pixel coordinates) at its depth, moved by X_other = R X_depth + T (metres), projected
/// into `other` and rounded (int(p + 0.5)); the rectangle between the two rounded pixels gets the
/// depth value, the nearest (smallest non-zero) where several land; a pixel whose rectangle
/// leaves `other` is skipped. The values are the depth image's own counts (z in the depth
/// frame, as librealsense writes them). Fills aligned with other.width * other.height counts,
/// 0 where nothing lands. Throws std::invalid_argument when depth.size() does not match.
void align_depth_to_color(const std::vector<std::uint16_t>& depth, const RgbdIntrinsics& depth_in,
                          const RgbdIntrinsics& other, const Eigen::Matrix3d& R,
                          const Eigen::Vector3d& T, double depth_unit_m,
                          std::vector<std::uint16_t>& aligned);

}  // namespace vtr
