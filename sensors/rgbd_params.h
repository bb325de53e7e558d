// Parameters of the RGB-D camera (`type: rgbd`, issue 20 item 1; seed 001's Intel RealSense
// D435) and its preset, declared once in visit_params (engine/params.h).
//
// Geometry. The unit's mount frame M (x along the boresight, y left, z up) has its origin at the
// LEFT IR imager, which is the depth stream's origin as on the real unit. The right IR imager sits
// at -baseline_m along M's y (to the right, seen from behind the unit), the colour imager at
// color.xyz_m in M (D435: 15 mm on the far side of the left imager from the right one, so that
// depth -> colour is T = (+0.015, 0, 0) m in the optical frame, as librealsense reports for the
// D435's ~14.7 mm), all parallel (R = I). Pixels are square: each stream's focal length comes from
// its horizontal field of view, f = (w / 2) / tan(hfov / 2). With the D435 datasheet's horizontal
// figures that gives colour 1920x1080 at 69 deg -> f = 1396.8 px (vertical 42.3 deg against the
// datasheet's 42) and depth 1280x720 at 87 deg -> f = 674.4 px (vertical 56.2 deg against 58; the
// datasheet's fields are
// +-3 deg and not square-pixel consistent, so the horizontal one is kept).
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "engine/params.h"
#include "sensors/camera_params.h"
#include "sensors/sensor_mount.h"

namespace vtr {

/// The colour imager.
struct RgbdColorParams {
  int width = 1920;                    ///< columns, pixels (D435 RGB: up to 1920)
  int height = 1080;                   ///< rows, pixels (up to 1080)
  double fov_horizontal_deg = 69.0;    ///< full horizontal field of view, degrees (square pixels)
  double rate_hz = 30.0;               ///< frame rate, Hz (divides the physics rate)
  Eigen::Vector3d xyz_m{0, 0.015, 0};  ///< optical centre in the mount frame M, metres
  double exposure_s = 0.002;           ///< exposure time, seconds
  double f_number = 2.0;               ///< aperture f-number
  CameraNoiseParams noise;             ///< photon transfer (sensors/camera_radiometry.h)
  CameraOpticsParams optics;           ///< the camera equation's optics (OV2740: 1.4 um pixels)
};

/// The active-stereo depth imager pair and the depth model (sensors/rgbd_depth_model.h).
struct RgbdDepthParams {
  int width = 1280;                  ///< columns, pixels (D435 depth: up to 1280)
  int height = 720;                  ///< rows, pixels (up to 720)
  double fov_horizontal_deg = 87.0;  ///< full horizontal field of view, degrees (square pixels)
  double rate_hz = 30.0;             ///< frame rate, Hz (divides the physics rate)
  double baseline_m = 0.050;         ///< left -> right IR imager distance, metres (D435: 50 mm)
  double subpixel_sigma_px = 0.08;   ///< disparity noise sigma_d, pixels (sigma_z = z^2 sd / f b)
  double depth_unit_m = 0.001;       ///< metres per depth count (librealsense depth_scale)
  double min_m = 0.2;                ///< nearer measured depths are invalid (0), metres
  double max_m = 10.0;               ///< farther measured depths are invalid (0), metres
  double discontinuity_fraction = 0.05;        ///< a 4-neighbour's z differing by more than this
                                               ///< fraction of z makes the pixel invalid
  double occlusion_tolerance_fraction = 0.01;  ///< the right imager seeing a surface nearer
                                               ///< by more than this fraction of z: occluded
  double dark_albedo = 0.03;           ///< materials of mean albedo below this give no depth
  double specular_max = 0.5;           ///< materials of specular reflectance above this give none
  bool emitter = true;                 ///< the IR dot projector is on (full fill on any surface)
  int texture_block_px = 7;            ///< side of the block of the texture test, pixels (odd)
  double texture_min_contrast = 0.02;  ///< emitter off: block contrast below this = textureless
  double textureless_invalid_probability = 0.9;  ///< emitter off: a textureless pixel is
                                                 ///< invalid with this probability
};

/// A resolved RGB-D sensor.
struct RgbdParams {
  std::string preset = "d435";  ///< preset the defaults came from
  std::string mount_entity;     ///< body the unit rides on ("entity/part" too)
  Eigen::Vector3d mount_xyz_m = Eigen::Vector3d::Zero();    ///< left IR imager in the body, m
  Eigen::Vector3d mount_rpy_deg = Eigen::Vector3d::Zero();  ///< rpy 0 looks along the body +x
  /// `mount.orbit`: when set, the unit sits on a sphere around the body origin looking at it, and
  /// mount_xyz_m / mount_rpy_deg are computed from it (sensors/sensor_mount.h).
  std::optional<MountOrbit> mount_orbit;
  double near_m = 0.05;               ///< nothing closer is drawn, metres
  double far_m = 100.0;               ///< nothing farther is drawn, metres
  RgbdColorParams color;              ///< the colour imager
  RgbdDepthParams depth;              ///< the depth imagers and model
  bool align_depth_to_color = false;  ///< also publish / record the depth in colour pixels
  bool record = false;                ///< write frames/<sensor>/
  std::int64_t record_every = 1;      ///< with record: write images whose sequence % this == 0
};

/// Names of the presets: d435 (Intel RealSense D435: colour 1920x1080 69 deg, depth 1280x720
/// 87 deg, 50 mm baseline, 1 mm depth unit).
std::vector<std::string> rgbd_preset_names();

/// Defaults of a preset. Precondition: the name is one of rgbd_preset_names().
RgbdParams rgbd_preset(const std::string& name);

/// Every key of a `type: rgbd` sensor item (besides name and type). Parsing starts from
/// rgbd_preset(preset).
void visit_params(ParamVisitor& v, RgbdParams& p);

}  // namespace vtr
