// The flash-LiDAR measurement model: pixel geometry, radiometry, and the detection/noise stage.
// Ideal measurement first (render -> ideal range and amplitude), then one explicit noise pass
// drawing from the sensor's own random stream (DESIGN.md "A sensor is an ideal measurement plus a
// separate, explicit noise stage").
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "engine/random_stream.h"
#include "engine/render/range_renderer.h"
#include "interfaces/frames.h"
#include "interfaces/lidar_truth.h"
#include "sensors/flash_lidar_params.h"

namespace vtr {

/// Speed of light, m/s.
inline constexpr double kSpeedOfLight_mps = 299792458.0;
/// Full scale of the 12-bit intensity (seed 002 Table 1), counts.
inline constexpr double kIntensityFullScale_counts = 4095.0;

/// What the radiometry needs of a material.
struct LidarMaterial {
  double reflectivity = 0.5;     ///< rho, 0..1
  bool retroreflective = false;  ///< retro lobe instead of Lambert's cosine
};

/// Pixel geometry: the sensor's pinhole K (with radial distortion) and the undistorted pinhole
/// camera that is actually rendered, plus, per sensor pixel, the render pixel it samples.
struct FlashLidarGeometry {
  PinholeCamera sensor;                    ///< K of the sensor image (distorted pixel grid)
  PinholeCamera render;                    ///< pinhole camera drawn by the renderer
  std::vector<std::int32_t> render_pixel;  ///< sensor pixel -> render pixel index (-1 = outside)
};

/// Geometry for the params: K from the fields of view (fx = (w/2) / tan(fov_h/2)); without
/// distortion the render camera is K itself; with it, a 2x-oversampled pinhole covering the
/// undistorted rays of every sensor pixel centre, sampled nearest-neighbour.
FlashLidarGeometry make_flash_lidar_geometry(const FlashLidarParams& params);

/// Retro-reflective or Lambertian angular factor f(theta) for cos(theta) = cos_incidence.
double lidar_angular_factor(const LidarLaserParams& laser, const LidarMaterial& material,
                            double cos_incidence);

/// Received amplitude A = K E g ND rho f(theta) exp(-2 alpha r) / r^2 in counts;
/// alpha in 1/m, range in metres.
double lidar_return_amplitude(const LidarLaserParams& laser, const LidarMaterial& material,
                              double cos_incidence, double range_m, double extinction_per_m);

/// Leading-edge range walk (c/2) t_rise (V_th / A), metres: weak returns read long.
double lidar_range_walk_m(double rise_time_s, double threshold_counts, double amplitude_counts);

/// Fixed per-pixel detector state, drawn once per sensor from its defect stream.
struct LidarDefectMaps {
  std::vector<std::uint8_t> dead;  ///< 1 = dead pixel
  std::vector<std::uint8_t> hot;   ///< 1 = hot pixel (random returns)
  std::vector<float> gain;         ///< per-pixel gain factor, mean 1
};

/// Draws the defect maps for `pixels` pixels (fractions and gain spread from `noise`).
LidarDefectMaps draw_lidar_defects(std::size_t pixels, const LidarNoiseParams& noise,
                                   RandomStream& stream);

/// Allocates a frame's buffers and fills its fixed fields (size, K, distortion, fields of view).
/// Sizes `truth` to match.
void init_lidar_frame(const FlashLidarParams& params, const FlashLidarGeometry& geometry,
                      FlashLidarFrame& frame, FlashLidarTruth& truth);

/// Ideal stage: per sensor pixel, the noise-free range and object (truth.ideal_range_m,
/// truth.object_id) and the received amplitude (`amplitude`, counts; 0 = nothing within range).
/// `materials` is indexed by the renderer's material index.
void lidar_ideal_stage(const IdealRangeImage& rendered, const FlashLidarGeometry& geometry,
                       const FlashLidarParams& params, const std::vector<LidarMaterial>& materials,
                       double extinction_per_m, std::vector<float>& amplitude,
                       FlashLidarTruth& truth);

/// Name of the random stream of frame `sequence`'s LUT bias: "sensor/<sensor_name>/lut_bias/<n>".
/// One stream per frame, apart from the noise stream, so enabling the bias changes no other draw.
std::string lidar_lut_bias_stream_name(std::string_view sensor_name, std::uint64_t sequence);

/// The LUT range bias of frame `sequence` of sensor `sensor_name` in the run seeded `root_seed`,
/// metres (seed 002 Sec. 4.5): mean_m + sigma_m * one standard normal drawn from the stream
/// lidar_lut_bias_stream_name(sensor_name, sequence). 0, and nothing drawn, when noise.enabled or
/// noise.lut_bias.enabled is false. A pure function, so the truth side can recompute the bias of
/// any frame.
double lidar_lut_bias_m(const LidarNoiseParams& noise, std::uint64_t root_seed,
                        std::string_view sensor_name, std::uint64_t sequence);

/// Detection stage, one pass over the pixels: gain non-uniformity, dead/hot pixels, dropouts,
/// threshold, saturation (walk-free, seed 000 Sec. 2.3), range walk, Gaussian noise
/// sigma = a + b r, the frame's LUT bias `lut_bias_m` (metres, from lidar_lut_bias_m; added to
/// every return after the other noise terms and before quantisation, not to hot pixels' random
/// ranges), quantisation. With noise disabled only threshold and saturation apply (no bias).
/// Reads truth.ideal_range_m; writes frame.range_m, intensity_counts and flags. Returns the bias
/// applied to this frame's returns, metres (0 with noise disabled).
double lidar_detection_stage(const std::vector<float>& amplitude, const FlashLidarParams& params,
                             const LidarDefectMaps& defects, RandomStream& noise_stream,
                             const FlashLidarTruth& truth, FlashLidarFrame& frame,
                             double lut_bias_m = 0.0);

}  // namespace vtr
