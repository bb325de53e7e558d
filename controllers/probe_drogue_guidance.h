// Receiver guidance for probe-and-drogue refuelling on the drogue estimate (flight code: Eigen
// only). Phases as flown in practice and in the issue-6 approach: astern / pre-contact, the probe
// `precontact_distance_m` (10-15 ft) behind the drogue, held for `settle_s`; closure at
// `closure_speed_mps` relative (1-1.5 m/s) while the lateral and vertical errors are nulled; then
// contact (the probe passes the drogue plane) and a short push-in before holding position.
// The drogue estimate is smoothed by an alpha-beta filter (position and velocity); its velocity
// is fed forward across the track so that the probe follows a moving drogue.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace vtr {

/// Approach phase.
enum class RefuellingPhase { kAstern, kClosure, kContact, kDone };

/// "astern", "closure", "contact", "done".
const char* refuelling_phase_name(RefuellingPhase phase);

/// Tuning.
struct ProbeDrogueGuidanceParams {
  double precontact_distance_m = 3.66;  ///< pre-contact station behind the drogue (12 ft), m
  double station_tolerance_m = 0.15;    ///< at station: along and cross errors below this, m
  double settle_s = 2.0;                ///< time at station before closure, seconds
  double closure_speed_mps = 1.2;       ///< closure rate relative to the reference, m/s
  double approach_speed_mps = 3.0;      ///< along-track speed limit before closure, m/s
  double along_gain_per_s = 0.5;        ///< along-track position gain, 1/s
  double cross_gain_per_s = 1.2;        ///< lateral / vertical position gain, 1/s
  double max_cross_speed_mps = 2.5;     ///< lateral / vertical speed limit, m/s
  double push_in_s = 1.5;               ///< keep closing this long after contact, seconds
  double smoothing_time_s = 0.25;       ///< alpha-beta time constant of the drogue estimate, s
  double lead_time_s = 0.0;  ///< aim across the track where the drogue will be this long ahead, s
};

/// One drogue fix in the navigation frame N (the receiver's INS frame), metres.
struct DrogueFix {
  double stamp_s = 0.0;                             ///< frame time, seconds
  bool valid = false;                               ///< false: no estimate in this frame
  Eigen::Vector3d p_N_m = Eigen::Vector3d::Zero();  ///< drogue (canopy ring) centre
};

/// What the receiver knows of itself and the formation, navigation frame N.
struct ReceiverNavigation {
  Eigen::Vector3d p_probe_tip_N_m = Eigen::Vector3d::Zero();  ///< probe tip position, m
  Eigen::Vector3d track_axis_N = Eigen::Vector3d::UnitX();    ///< tanker flight direction, unit
  Eigen::Vector3d reference_velocity_N_mps = Eigen::Vector3d::Zero();  ///< tanker velocity, m/s
};

/// The guidance state machine.
class ProbeDrogueGuidance {
 public:
  explicit ProbeDrogueGuidance(const ProbeDrogueGuidanceParams& params) : p_(params) {}

  /// One LiDAR frame: returns the velocity command in N, m/s. A frame without an estimate keeps
  /// the last smoothed drogue position (non-tracking: no extrapolation).
  Eigen::Vector3d update(const DrogueFix& fix, const ReceiverNavigation& nav);

  RefuellingPhase phase() const { return phase_; }
  /// The smoothed drogue position, if any fix has arrived, metres.
  std::optional<Eigen::Vector3d> drogue_estimate_N_m() const;
  /// Time closure began, seconds.
  std::optional<double> closure_started_s() const { return closure_started_s_; }

 private:
  ProbeDrogueGuidanceParams p_;
  RefuellingPhase phase_ = RefuellingPhase::kAstern;
  bool tracking_ = false;
  Eigen::Vector3d p_hat_ = Eigen::Vector3d::Zero(), v_hat_ = Eigen::Vector3d::Zero();
  std::optional<double> last_stamp_s_, at_station_since_s_, closure_started_s_, contact_s_;
};

}  // namespace vtr
