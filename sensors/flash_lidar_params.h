// Parameters of the virtual flash LiDAR and their presets (seeds 000 and 002), declared once in
// visit_params (engine/params.h).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/params.h"
#include "sensors/peregrine_bridge_params.h"

namespace vtr {

/// Transmitter and receiver settings of the radiometric model
/// A = K * E * g * ND * rho * f(theta) * exp(-2 alpha r) / r^2 (counts).
struct LidarLaserParams {
  double pulse_energy = 1.0;     ///< E, relative pulse energy (seed 000 Fig. 14c used 1 %)
  double gain = 1.0;             ///< g, receiver gain / sensitivity setting
  double nd_transmission = 1.0;  ///< ND filter transmission, 0..1 (seed 000 Fig. 5c: 1e-4)
  double radiometric_constant_counts_m2 =
      2.0e5;  ///< K: counts of a rho = 1 diffuse plate at 1 m, normal incidence
  double detection_threshold_counts = 20.0;  ///< V_th: weaker returns are not reported, counts
  double saturation_level_counts = 4095.0;   ///< amplitude at which a pixel saturates, counts
  double retro_gain = 1000.0;                ///< peak f(theta) of retro-reflective material
  double retro_acceptance_deg =
      45.0;  ///< incidence angle where the retro lobe falls to 1/e, degrees
};

/// Per-frame range bias left by the camera's generalised look-up table (seed 002 Sec. 4.5: "at
/// 12.4 feet the LiDAR returned 11.11, 11.95, and 11.01 feet in 3 different tests"). When enabled,
/// every frame draws one b ~ N(mean_m, sigma_m^2) and adds it to every return of that frame. The
/// bias is assumed independent of range (the seed measured one range only). Off by default in
/// every preset; noise.enabled = false turns it off too.
struct LidarLutBiasParams {
  bool enabled = false;  ///< draw and apply the per-frame bias
  // Defaults from the seed's three errors -1.29, -0.45, -1.39 ft (returned - 12.4 ft):
  // mean -3.13 / 3 = -1.04333 ft = -0.318008 m; sample standard deviation
  // sqrt(0.533067 / 2) = 0.516269 ft = 0.157359 m (0.3048 m/ft), rounded to millimetres.
  double mean_m = -0.318;  ///< mean of the per-frame bias, metres (negative: reads short)
  double sigma_m = 0.157;  ///< standard deviation of the per-frame bias across frames, metres, >= 0
};

/// Range errors and detector defects; every term can be switched off.
struct LidarNoiseParams {
  bool enabled = true;              ///< false: the ideal frame (threshold and clipping only)
  double range_sigma_m = 0.04;      ///< a of sigma = a + b r, metres
  double range_sigma_per_m = 0.01;  ///< b of sigma = a + b r, metres per metre
  bool range_walk_enabled = true;   ///< leading-edge walk (c/2) t_rise (V_th / A)
  double rise_time_s = 2.0e-9;      ///< pulse rise time, seconds
  double quantization_m =
      0.0047625;  ///< range quantum, metres (2^-6 ft, seed 002 Table 1); 0 = off
  double dead_pixel_fraction = 0.001;  ///< fixed dead pixels (seed 000 Fig. 17), 0..1
  double hot_pixel_fraction = 0.0;     ///< fixed hot pixels that report random returns, 0..1
  double gain_nonuniformity = 0.02;    ///< per-pixel gain spread (relative sigma), >= 0
  double dropout_probability = 0.0;    ///< per pixel and frame chance of losing a return, 0..1
  LidarLutBiasParams lut_bias;         ///< per-frame LUT range bias (seed 002 Sec. 4.5), off
};

/// A resolved flash-LiDAR sensor.
struct FlashLidarParams {
  std::string preset = "asc_128";  ///< preset the defaults came from
  std::string mount_entity;        ///< body the sensor rides on ("entity" or "entity/part")
  Eigen::Vector3d mount_xyz_m = Eigen::Vector3d::Zero();    ///< mount position in the body, m
  Eigen::Vector3d mount_rpy_deg = Eigen::Vector3d::Zero();  ///< rpy 0 looks along the body +x
  int width = 128;                                          ///< columns, pixels
  int height = 128;                                         ///< rows, pixels
  double fov_horizontal_deg = 30.0;  ///< full horizontal field of view, degrees
  double fov_vertical_deg = 30.0;    ///< full vertical field of view, degrees
  double rate_hz = 25.0;             ///< frame rate, Hz (divides the physics rate)
  double min_range_m = 0.5;          ///< closer returns are not reported, metres
  double max_range_m = 312.1104;     ///< farther returns are not reported (1023.98 ft), metres
  double k1 = 0.0;                   ///< radial distortion r^2 coefficient
  double k2 = 0.0;                   ///< radial distortion r^4 coefficient
  LidarLaserParams laser;
  LidarNoiseParams noise;
  bool record = false;            ///< write frames/<sensor>/...
  std::int64_t record_every = 1;  ///< with record: write frames whose sequence % this == 0
  /// With record: also write each recorded frame as the Peregrine's UDP payloads (seed 002
  /// Sec. 3.2 and Table 1, interfaces/peregrine_codec.h), one Base64 line per payload.
  bool record_udp = false;
  /// "float": frames as measured; "peregrine": rounded to the Peregrine wire format (range in
  /// 2^-6 ft, 12-bit intensity, seed 002 Table 1), as a host receiving them over UDP sees them.
  std::string wire_format = "float";
  PeregrineBridgeParams bridge;  ///< vtr as the Peregrine camera on UDP (off by default)
  /// True when published frames are the wire format's (wire_format peregrine or a bridge).
  bool publishes_wire_format() const { return wire_format == "peregrine" || bridge.enabled(); }
};

/// Names of the presets: asc_128 (seed 000, 128x128, 30 deg), peregrine_32x128 (seed 002,
/// 128 columns x 32 rows, 15 deg, 4 cm + 1 % noise), peregrine_32x128_measured (as before with the
/// sigma = 0.2 m seed 002 reports at 30 m), peregrine_32x128_ideal (as before with noise off: no
/// range noise, walk, quantisation, defects or LUT bias).
std::vector<std::string> flash_lidar_preset_names();

/// Defaults of a preset. Precondition: the name is one of flash_lidar_preset_names().
FlashLidarParams flash_lidar_preset(const std::string& name);

/// Every key of a `type: flash_lidar` sensor item (besides name and type), with unit, default,
/// bounds and doc. Parsing starts from flash_lidar_preset(preset), so the preset sets the defaults.
void visit_params(ParamVisitor& v, FlashLidarParams& p);

}  // namespace vtr
