// Evaluation of scripted kinematic trajectories (MotionSpec).
#pragma once

#include <Eigen/Geometry>

#include "engine/scenario.h"

namespace vtr {

/// Pose and velocity of a scripted body at one instant, world frame.
struct KinematicState {
  Eigen::Vector3d p_W_m = Eigen::Vector3d::Zero();           ///< position, metres
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  ///< orientation
  Eigen::Vector3d v_W_mps = Eigen::Vector3d::Zero();         ///< linear velocity, m/s
  Eigen::Vector3d w_W_radps = Eigen::Vector3d::Zero();       ///< angular velocity, rad/s
};

/// A scripted trajectory. Positions interpolate linearly or with a C1 cubic Hermite spline whose
/// tangents are finite differences of the neighbouring waypoints (zero at the two ends);
/// orientations slerp between waypoints; sinusoids add on top (positions in the world frame,
/// angles as a body-frame Rz Ry Rx offset).
class KinematicTrajectory {
 public:
  /// base_pose is used when the motion has no waypoints.
  KinematicTrajectory(const MotionSpec& motion, const PoseSpec& base_pose);

  /// State at time t_s (seconds). Holds the end poses outside the waypoint span.
  KinematicState evaluate(double t_s) const;

 private:
  Eigen::Vector3d path_position(double t_s, Eigen::Vector3d* velocity) const;
  Eigen::Quaterniond path_orientation(double t_s) const;
  Eigen::Quaterniond orientation_at(double t_s) const;

  MotionSpec motion_;
  std::vector<Eigen::Vector3d> tangents_;
  std::vector<Eigen::Quaterniond> rotations_;
};

}  // namespace vtr
