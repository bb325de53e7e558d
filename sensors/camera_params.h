// Parameters of the EO and IR cameras, mono or stereo, and their presets (seed 003's EO and IR
// pairs), declared once in visit_params (engine/params.h).
#pragma once

#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "engine/params.h"

namespace vtr {

/// The second camera of a pair: `stereo:` present. The right camera sits at -baseline_m along
/// the mount's y (to the right of the boresight), parallel to the left one.
struct CameraStereoParams {
  bool enabled = false;         ///< false: a mono camera (`stereo` absent)
  double baseline_m = 0.5;      ///< distance between the optical centres, metres (seed 003)
  double trigger_skew_s = 0.0;  ///< the right image is taken this much later, seconds (>= 0)
};

/// Photon-transfer noise (EO) and NETD (IR); every term can be switched off.
struct CameraNoiseParams {
  bool enabled = true;           ///< false: the noise-free image, quantised
  double read_sigma_e = 5.0;     ///< read noise, electrons rms (EO)
  double full_well_e = 20000.0;  ///< full-well capacity, electrons (EO); gain = full_well / 2^bits
  bool shot_noise = true;        ///< Poisson photon noise (EO)
  double prnu = 0.005;           ///< photo-response non-uniformity, relative sigma (EO)
  double dsnu_e = 2.0;           ///< dark-signal non-uniformity, electrons sigma (EO)
  int bit_depth = 8;             ///< ADC bits of the linear signal (EO: 8..16)
  double netd_k = 0.05;          ///< noise-equivalent temperature difference at 300 K, K (IR)
};

/// The EO camera's optics and detector in the camera equation (sensors/camera_radiometry.h).
struct CameraOpticsParams {
  double pixel_pitch_um = 3.75;     ///< pixel pitch, micrometres (GT1290: 3.75)
  double quantum_efficiency = 0.6;  ///< electrons per photon at wavelength_nm
  double wavelength_nm = 550.0;     ///< mean wavelength of the band, nanometres
  double transmission = 0.9;        ///< lens transmission, 0..1
};

/// The IR camera's band and its linear radiance -> counts response.
struct CameraIrParams {
  double band_lo_um = 8.0;                  ///< lower band edge, micrometres (LWIR 8-14)
  double band_hi_um = 14.0;                 ///< upper band edge, micrometres
  double gain_counts_per_radiance = 400.0;  ///< counts per W m^-2 sr^-1 of in-band radiance
  double offset_counts = 1000.0;            ///< counts at zero radiance
};

/// A resolved camera sensor.
struct CameraParams {
  std::string preset = "eo_gt1290c";  ///< preset the defaults came from
  std::string band = "visible";       ///< visible | lwir
  std::string mount_entity;           ///< body the left camera rides on ("entity/part" too)
  Eigen::Vector3d mount_xyz_m = Eigen::Vector3d::Zero();    ///< left camera in the body, m
  Eigen::Vector3d mount_rpy_deg = Eigen::Vector3d::Zero();  ///< rpy 0 looks along the body +x
  int width = 1280;                                         ///< columns, pixels
  int height = 960;                                         ///< rows, pixels
  double fov_horizontal_deg = 56.0;    ///< full horizontal field of view, degrees (square pixels)
  double rate_hz = 30.0;               ///< frame rate, Hz (divides the physics rate)
  double near_m = 0.1;                 ///< nothing closer is drawn, metres
  double far_m = 5000.0;               ///< nothing farther is drawn, metres
  int antialias_samples = 1;           ///< MSAA samples of the image (1 = off); depth, ids never
  CameraStereoParams stereo;           ///< the second camera (absent = mono)
  double exposure_s = 0.0002;          ///< exposure time, seconds (EO)
  double f_number = 8.0;               ///< aperture f-number N (EO)
  std::array<double, 5> distortion{};  ///< OpenCV k1, k2, p1, p2, k3
  CameraNoiseParams noise;
  CameraOpticsParams optics;
  CameraIrParams ir;
  bool record = false;            ///< write frames/<sensor>/...
  std::int64_t record_every = 1;  ///< with record: write frames whose sequence % this == 0
};

/// Names of the presets: eo_gt1290c (seed 003's EO camera: 1280x960 RGB8, 56 deg) and
/// ir_lwir_1024 (its LWIR camera: 1024x768, 16-bit counts, 56 deg).
std::vector<std::string> camera_preset_names();

/// Defaults of a preset. Precondition: the name is one of camera_preset_names().
CameraParams camera_preset(const std::string& name);

/// The keys of the `noise:` group (shared with the RGB-D camera's colour imager).
void visit_camera_noise(ParamVisitor& v, CameraNoiseParams& n);

/// The keys of the `optics:` group (shared with the RGB-D camera's colour imager).
void visit_camera_optics(ParamVisitor& v, CameraOpticsParams& o);

/// The `resolution: [width, height]` key (whole pixels, 16..4096 each) reading into and writing
/// from width and height, which must outlive the visit.
CustomParam image_resolution_param(int& width, int& height);

/// Every key of a `type: camera` sensor item (besides name and type). Parsing starts from
/// camera_preset(preset), so the preset sets the defaults.
void visit_params(ParamVisitor& v, CameraParams& p);

}  // namespace vtr
