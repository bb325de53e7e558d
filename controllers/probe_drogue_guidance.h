// Receiver guidance for probe-and-drogue refuelling on the drogue estimate (flight code: Eigen
// only). Phases as flown in practice and in the issue-6 approach: astern / pre-contact, the probe
// `precontact_distance_m` (10-15 ft) behind the drogue, held for `settle_s`; closure at
// `closure_speed_mps` relative to the drogue while the lateral and vertical errors are nulled;
// then contact (the probe passes the drogue plane) and a short push-in before holding position.
//
// Issue 18 item 5: the drogue is tracked by a Kalman filter whose motion model is the hose-drogue
// pendulum mode driven by turbulence (DrogueMotionFilter); the receiver is steered by an
// acceleration-level tracking law on the filter's predicted drogue position, velocity and
// acceleration, turned into the velocity command of the receiver's first-order velocity loop by
// inverting its assumed time constant; the final push starts only when the filter predicts that
// the receiver can follow the drogue until contact, and a closure whose tracking error grows is
// broken off back to pre-contact.
#pragma once

#include <Eigen/Core>
#include <optional>

namespace vtr {

/// The drogue's motion model, one axis: p = m + d. The pendulum offset d is a damped
/// oscillator (the hose-drogue mode) driven by the turbulence's force per unit mass f, a
/// first-order Gauss-Markov process (the gust as the drogue meets it), plus a little white
/// acceleration; the trail position m drifts as a random walk:
///   d'' = -w^2 d - 2 zeta w d' + f + a(t),   f' = -f / T_f + c(t),   m' = b(t),
///   E[a a] = accel_psd, E[c c] = 2 sigma_f^2 / T_f, E[b b] = mean_psd (white, delta-correlated).
struct DrogueMotionModel {
  double period_s = 4.0;          ///< pendulum period 2 pi / w, seconds
  double damping_ratio = 0.09;    ///< pendulum damping ratio zeta, 1
  double force_sigma_mps2 = 1.0;  ///< turbulence force per unit mass, 1 sigma, m/s^2
  double force_time_s = 1.0;      ///< its correlation time T_f, seconds
  double accel_psd_m2ps3 = 0.01;  ///< spectral density of the white acceleration, m^2/s^3
  double mean_psd_m2ps = 0.002;   ///< spectral density of the trail position's drift, m^2/s
  double sigma_m = 0.02;          ///< measurement noise (1 sigma), metres
};

/// A drogue's predicted kinematics on one axis.
struct AxisKinematics {
  double p_m = 0.0;     ///< position, metres
  double v_mps = 0.0;   ///< velocity, m/s
  double a_mps2 = 0.0;  ///< acceleration, m/s^2
};

/// A linear Kalman filter on one axis of the drogue's position, state (d, d', f, m) in
/// (m, m/s, m/s^2, m).
/// The model is discretised exactly (matrix exponential; Van Loan for the process noise).
class DrogueMotionFilter {
 public:
  using Vector = Eigen::Vector4d;  ///< state (d m, d' m/s, f m/s^2, m m)
  using Matrix = Eigen::Matrix4d;  ///< covariance, transition or system matrix

  /// An empty filter on `model` (reset() starts it).
  explicit DrogueMotionFilter(const DrogueMotionModel& model) : model_(model) {}

  /// Starts at a first fix z (metres): d = 0, m = z, with a prior of `spread_m` (1 sigma) on the
  /// pendulum offset, `speed_mps` on its rate and the model's sigma on the force.
  void reset(double z_m, double spread_m = 0.5, double speed_mps = 0.5);
  /// Propagates the state dt seconds ahead (process noise added).
  void predict(double dt_s);
  /// Measurement update with a fix z (metres).
  void update(double z_m);
  /// The kinematics dt seconds ahead of the current state (no update), metres, m/s, m/s^2.
  AxisKinematics ahead(double dt_s) const;
  /// State transition and process noise over dt seconds (exact discretisation).
  void discretise(double dt_s, Matrix* F, Matrix* Q) const;
  /// Continuous system matrix A of the model (x' = A x + noise), 1/s and 1/s^2 entries.
  Matrix system_matrix() const;

  const Vector& state() const { return x_; }         ///< (d m, d' m/s, f m/s^2, m m)
  const Matrix& covariance() const { return P_; }    ///< state covariance
  bool initialised() const { return initialised_; }  ///< reset() has been called

 private:
  DrogueMotionModel model_;
  bool initialised_ = false;
  Vector x_ = Vector::Zero();
  Matrix P_ = Matrix::Identity();
};

/// Approach phase.
enum class RefuellingPhase { kAstern, kClosure, kContact, kDone };

/// "astern", "closure", "contact", "done".
const char* refuelling_phase_name(RefuellingPhase phase);

/// Tuning.
struct ProbeDrogueGuidanceParams {
  double precontact_distance_m = 3.66;  ///< pre-contact station behind the drogue (12 ft), m
  double station_tolerance_m = 0.15;    ///< at station: along and cross errors below this, m
  double settle_s = 2.0;                ///< time at station before closure, seconds
  double closure_speed_mps = 1.2;       ///< closure rate relative to the drogue, m/s
  double approach_speed_mps = 3.0;      ///< along-track speed limit before closure, m/s
  double along_gain_per_s = 0.5;        ///< along-track position gain, 1/s
  double push_in_s = 3.0;               ///< keep closing this long after contact, seconds
  // The drogue estimator (Kalman filter).
  double drogue_period_s = 4.0;          ///< drogue pendulum period of the motion model, s
  double drogue_damping_ratio = 0.09;    ///< drogue pendulum damping ratio of the model, 1
  double drogue_force_sigma_mps2 = 1.0;  ///< turbulence force per unit mass, 1 sigma, m/s^2
  double drogue_force_time_s = 1.0;      ///< correlation time of that force, seconds
  double drogue_accel_psd_m2ps3 = 0.01;  ///< white-acceleration density, m^2/s^3
  double drogue_drift_psd_m2ps = 0.002;  ///< drift density of the mean trail position, m^2/s
  double cross_sigma_m = 0.02;           ///< fix noise across the track, metres
  double range_sigma_m = 0.06;           ///< fix noise along the track (LiDAR range), metres
  double lead_time_s = 0.02;  ///< aim at the drogue predicted this far ahead (latency), s
  // The receiver and the tracking law.
  double receiver_time_constant_s = 0.6;   ///< assumed receiver velocity-loop lag, seconds
  double max_accel_mps2 = 2.5;             ///< commanded acceleration limit, m/s^2
  double max_jerk_mps3 = 10.0;             ///< commanded acceleration rate limit, m/s^3
  double track_bandwidth_radps = 3.0;      ///< cross-track tracking-loop natural frequency, rad/s
  double track_damping_ratio = 0.8;        ///< cross-track tracking-loop damping ratio, 1
  double along_velocity_gain_per_s = 1.5;  ///< along-track velocity gain, 1/s
  // Timing the final push.
  double push_gate_m = 0.08;         ///< closure starts with the cross tracking error below this, m
  double push_accel_fraction = 0.8;  ///< ... and the predicted drogue acceleration until
                                     ///< contact below this fraction of max_accel_mps2, 1
  double abort_cross_error_m = 0.2;  ///< closure breaks off above this cross error, metres
  double abort_distance_m = 0.8;     ///< ... while the probe is farther than this, metres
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
  Eigen::Vector3d v_N_mps = Eigen::Vector3d::Zero();          ///< receiver velocity, m/s
  Eigen::Vector3d track_axis_N = Eigen::Vector3d::UnitX();    ///< tanker flight direction, unit
  Eigen::Vector3d reference_velocity_N_mps = Eigen::Vector3d::Zero();  ///< tanker velocity, m/s
};

/// The guidance state machine.
class ProbeDrogueGuidance {
 public:
  /// Astern, no drogue fix yet.
  explicit ProbeDrogueGuidance(const ProbeDrogueGuidanceParams& params);

  /// One LiDAR frame: returns the velocity command in N, m/s. A frame without an estimate
  /// propagates the drogue filter without an update.
  Eigen::Vector3d update(const DrogueFix& fix, const ReceiverNavigation& nav);

  RefuellingPhase phase() const { return phase_; }  ///< the current phase
  /// The filtered drogue position, if any fix has arrived, metres.
  std::optional<Eigen::Vector3d> drogue_estimate_N_m() const;
  /// The drogue's predicted position, velocity and acceleration dt_s ahead (N; m, m/s, m/s^2).
  void predict_drogue(double dt_s, Eigen::Vector3d* p_N_m, Eigen::Vector3d* v_N_mps,
                      Eigen::Vector3d* a_N_mps2) const;
  /// Time the (last) closure began, seconds.
  std::optional<double> closure_started_s() const { return closure_started_s_; }
  /// Closures broken off before contact (back to pre-contact), count.
  int aborted_closures() const { return aborts_; }

 private:
  ProbeDrogueGuidanceParams p_;
  RefuellingPhase phase_ = RefuellingPhase::kAstern;
  bool tracking_ = false;
  Eigen::Matrix3d R_NT_ = Eigen::Matrix3d::Identity();  // track frame T: x along, z up
  DrogueMotionFilter axes_[3];
  Eigen::Vector3d a_cmd_ = Eigen::Vector3d::Zero();
  int aborts_ = 0;
  std::optional<double> last_stamp_s_, at_station_since_s_, closure_started_s_, contact_s_;
};

}  // namespace vtr
