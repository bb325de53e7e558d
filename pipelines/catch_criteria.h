// The AARD miss and catch criteria (seed 000 Sec. 3.6, Fig. 16): the probe must stay inside the
// tube of radius R_c coaxial with the drogue while closing, and pass through the drogue plane
// into the hold zone. R_c is 4 in inside the canopy ring.
#pragma once

#include <Eigen/Geometry>
#include <optional>
#include <string>

namespace vtr {

/// Settings of the judge.
struct CatchCriteriaParams {
  double capture_radius_m = 0.3429 - 0.1016;  ///< R_c: outer radius - 4 in, metres
  double tube_length_m = 0.6096;              ///< tube length ahead of the drogue plane, metres
};

/// Follows the probe against the drogue over a run.
class CatchJudge {
 public:
  explicit CatchJudge(const CatchCriteriaParams& params) : params_(params) {}

  /// One sample: time (s), probe point in the world (m), drogue pose (origin = canopy centre,
  /// +x = axis toward the receiver).
  void update(double t_s, const Eigen::Vector3d& p_W_probe, const Eigen::Isometry3d& X_WD);

  /// "captured", "missed" (crossed outside R_c, or left the tube while closing) or "timeout".
  std::string outcome() const;
  /// Radial distance from the drogue axis where the probe crossed the drogue plane, metres.
  std::optional<double> miss_distance_m() const { return miss_distance_m_; }
  /// Time of the crossing, if the probe was captured, seconds.
  std::optional<double> time_to_capture_s() const;
  /// Time the probe crossed the drogue plane (captured or not), seconds.
  std::optional<double> crossing_s() const { return crossing_s_; }
  /// Whether the probe was ever inside the tube's length outside R_c before crossing.
  bool left_tube() const { return left_tube_; }
  double along_m() const { return along_m_; }    ///< last distance ahead of the drogue plane, m
  double radial_m() const { return radial_m_; }  ///< last distance from the drogue axis, m

 private:
  CatchCriteriaParams params_;
  bool has_previous_ = false, left_tube_ = false;
  double t_s_ = 0, along_m_ = 0, radial_m_ = 0;
  std::optional<double> miss_distance_m_, crossing_s_;
};

}  // namespace vtr
