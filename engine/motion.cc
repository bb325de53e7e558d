#include "engine/motion.h"

#include <algorithm>
#include <cmath>

#include "engine/rotation.h"

namespace vtr {
namespace {

constexpr double kTwoPi = 6.283185307179586;

}  // namespace

KinematicTrajectory::KinematicTrajectory(const MotionSpec& motion, const PoseSpec& base_pose)
    : motion_(motion) {
  if (motion_.waypoints.empty()) {
    motion_.waypoints.push_back({0.0, base_pose.xyz_m, base_pose.rpy_deg});
  }
  const auto& w = motion_.waypoints;
  const std::size_t n = w.size();
  tangents_.assign(n, Eigen::Vector3d::Zero());
  for (std::size_t k = 1; k + 1 < n; ++k) {
    tangents_[k] = (w[k + 1].xyz_m - w[k - 1].xyz_m) / (w[k + 1].t_s - w[k - 1].t_s);
  }
  for (const auto& waypoint : w) rotations_.push_back(quaternion_from_rpy_deg(waypoint.rpy_deg));
}

Eigen::Vector3d KinematicTrajectory::path_position(double t_s, Eigen::Vector3d* velocity) const {
  const auto& w = motion_.waypoints;
  *velocity = Eigen::Vector3d::Zero();
  if (t_s <= w.front().t_s) return w.front().xyz_m;
  if (t_s >= w.back().t_s) return w.back().xyz_m;
  const auto after = std::upper_bound(w.begin(), w.end(), t_s,
                                      [](double t, const WaypointSpec& p) { return t < p.t_s; });
  const std::size_t k = static_cast<std::size_t>(after - w.begin()) - 1;
  const double h = w[k + 1].t_s - w[k].t_s;
  const double s = (t_s - w[k].t_s) / h;
  const Eigen::Vector3d& p0 = w[k].xyz_m;
  const Eigen::Vector3d& p1 = w[k + 1].xyz_m;
  if (motion_.interpolation == MotionSpec::Interpolation::kLinear) {
    *velocity = (p1 - p0) / h;
    return p0 + s * (p1 - p0);
  }
  // Cubic Hermite basis on s in [0, 1] with tangents scaled by the segment length h.
  const Eigen::Vector3d m0 = tangents_[k] * h;
  const Eigen::Vector3d m1 = tangents_[k + 1] * h;
  const double s2 = s * s, s3 = s2 * s;
  const double h00 = 2 * s3 - 3 * s2 + 1, h10 = s3 - 2 * s2 + s;
  const double h01 = -2 * s3 + 3 * s2, h11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1;
  const double d01 = -6 * s2 + 6 * s, d11 = 3 * s2 - 2 * s;
  *velocity = (d00 * p0 + d10 * m0 + d01 * p1 + d11 * m1) / h;
  return h00 * p0 + h10 * m0 + h01 * p1 + h11 * m1;
}

Eigen::Quaterniond KinematicTrajectory::path_orientation(double t_s) const {
  const auto& w = motion_.waypoints;
  if (t_s <= w.front().t_s) return rotations_.front();
  if (t_s >= w.back().t_s) return rotations_.back();
  const auto after = std::upper_bound(w.begin(), w.end(), t_s,
                                      [](double t, const WaypointSpec& p) { return t < p.t_s; });
  const std::size_t k = static_cast<std::size_t>(after - w.begin()) - 1;
  const double s = (t_s - w[k].t_s) / (w[k + 1].t_s - w[k].t_s);
  return rotations_[k].slerp(s, rotations_[k + 1]);
}

Eigen::Quaterniond KinematicTrajectory::orientation_at(double t_s) const {
  Eigen::Vector3d offset_deg = Eigen::Vector3d::Zero();
  for (const auto& sinusoid : motion_.sinusoids) {
    const int axis = static_cast<int>(sinusoid.axis) - static_cast<int>(SinusoidSpec::Axis::kRoll);
    if (axis < 0) continue;
    offset_deg[axis] += sinusoid.amplitude * std::sin(kTwoPi * sinusoid.frequency_hz * t_s +
                                                      deg_to_rad(sinusoid.phase_deg));
  }
  return (path_orientation(t_s) * quaternion_from_rpy_deg(offset_deg)).normalized();
}

KinematicState KinematicTrajectory::evaluate(double t_s) const {
  KinematicState state;
  state.p_W_m = path_position(t_s, &state.v_W_mps);
  Eigen::Vector3d offset = Eigen::Vector3d::Zero(), rate = Eigen::Vector3d::Zero();
  for (const auto& sinusoid : motion_.sinusoids) {
    const int axis = static_cast<int>(sinusoid.axis);
    if (axis > 2) continue;
    const double omega = kTwoPi * sinusoid.frequency_hz;
    const double phase = omega * t_s + deg_to_rad(sinusoid.phase_deg);
    offset[axis] += sinusoid.amplitude * std::sin(phase);
    rate[axis] += sinusoid.amplitude * omega * std::cos(phase);
  }
  if (motion_.sinusoids_in_body_frame) {
    const Eigen::Matrix3d R = rotations_.front().toRotationMatrix();
    offset = R * offset;
    rate = R * rate;
  }
  state.p_W_m += offset;
  state.v_W_mps += rate;
  state.q_WB = orientation_at(t_s);
  // Angular velocity by a central difference of the orientation: w = 2 * vec(dq * q^-1) / dt.
  constexpr double kHalfSpan = 1e-5;
  const Eigen::Quaterniond q_minus = orientation_at(t_s - kHalfSpan);
  const Eigen::Quaterniond q_plus = orientation_at(t_s + kHalfSpan);
  Eigen::Quaterniond dq = q_plus * q_minus.conjugate();
  if (dq.w() < 0) dq.coeffs() *= -1.0;
  const Eigen::AngleAxisd delta(dq);
  state.w_W_radps = delta.axis() * delta.angle() / (2 * kHalfSpan);
  return state;
}

}  // namespace vtr
