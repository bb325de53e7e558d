// `type: boom_lidar_registration` — seed 002's experiment: a flash LiDAR on the tanker's boom
// position sees the receiver; every frame goes through the registration chain of
// perception/receiver_registration.h once per selected method (each method keeps its own track),
// and each result is scored against truth at the receiver's IMU. Writes estimates.csv (a row per
// frame and method; mse_m2 also where a frame has no registration: Algorithm 1 at the seed pose,
// the box's, when it holds sensed voxels), registration_timing.csv (wall-clock run time per frame
// and method: not deterministic), registration_clouds.csv (the sensed cloud and the registered
// reference of the frame nearest cloud_figure_range_m, for the report's top and side views) and
// summary.json metrics per method, overall and in range bins (METHOD_registered_fraction,
// METHOD_range_15_20m_position_error_m_mean, ...; the first method's also without the METHOD_
// prefix, so that a sweep over `methods` compares one metric).
#pragma once

#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include "engine/extensions.h"
#include "perception/receiver_registration.h"

namespace vtr {

/// Resolved settings of one boom_lidar_registration pipeline.
struct BoomLidarRegistrationParams {
  std::string sensor;    ///< a flash LiDAR
  std::string receiver;  ///< entity whose pose is estimated (its visual meshes are the reference)
  std::string tanker;    ///< entity carrying the LiDAR: its attitude is the receiver's expected one
  Eigen::Vector3d imu_xyz_m = Eigen::Vector3d::Zero();  ///< receiver IMU point in its body, m
  std::vector<std::string> methods = registration_method_names();  ///< methods run per frame
  /// Expected receiver (body origin) position in the tanker frame, metres: the static box centre,
  /// and the dynamic box's until the first registration.
  Eigen::Vector3d expected_xyz_m{-33.3, 0.0, -8.2};
  Eigen::Vector3d expected_rpy_deg = Eigen::Vector3d::Zero();  ///< expected receiver attitude
                                                               ///< in the tanker frame, degrees
  std::int64_t reference_points = 8000;  ///< points sampled from the receiver's mesh
  double range_bin_m = 5.0;              ///< width of the summary's range bins, metres
  double cloud_figure_range_m = 30.0;    ///< the clouds of the frame nearest this range are kept
  /// The run ends when the receiver's scripted approach is over (model c12_receiver or
  /// pseudo_receiver), so that the range bins count only frames of the approach.
  bool end_with_approach = true;
  ReceiverRegistrationParams chain;  ///< median, box, voxel, ICP and FGR settings
  /// The box and ICP's start at the receiver's true pose every frame (an oracle, to study the
  /// registration apart from the tracking).
  bool oracle_box = false;
};

/// Every key of the pipeline item (besides name and type) with unit, default, bounds and doc.
void visit_params(ParamVisitor& v, BoomLidarRegistrationParams& p);

/// The summary's name of the range bin holding `range_m`: "range_15_20m" for 15 <= r < 20 with
/// 5 m bins. Precondition: bin_m > 0, range_m >= 0.
std::string range_bin_name(double range_m, double bin_m);

/// When the scripted approach of `receiver` ends, seconds from the start of the run: the
/// c12_receiver's c12_approach_end_time_s, a pseudo_receiver's start_delay_s +
/// approach_distance_m / approach_speed_mps; nullopt for any other entity.
std::optional<double> receiver_approach_end_s(const EntitySpec& receiver);

/// Registers `type: boom_lidar_registration`.
void register_boom_lidar_registration(Extensions& extensions);

}  // namespace vtr
