// `model: c12_receiver` — a C-12-class twin turboprop (Beechcraft King Air 200 / C-12C, seed 003
// Sec. 4.1's receiver): 16.16 m span (seed 003 Eq. 5), 13.34 m long, low straight tapered wing,
// T-tail, two nacelles with spinners and exhaust stacks, as meshes authored in models/assets/
// (scripts/make_c12_receiver_gltf.py). It flies a scripted relative motion in the tanker's body
// frame: held at start_xyz_m, then a straight closure at closure_speed_mps to contact_xyz_m, where
// it stays, always at the tanker's attitude. In the tanker's trim frame (the world,
// models/tanker.h) that is a kinematic body moving only at the closure speed, i.e. flying at the
// tanker's airspeed. `approach` picks instead one of seed 002 Sec. 3.8's three approaches (out to
// turn_xyz_m and back to start_xyz_m; the same with stops; the same with a yaw weave).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "engine/extensions.h"

namespace vtr {

/// The C-12's wingspan as the assets are authored, metres: seed 003 Eq. 5's 16.16 m for the
/// C-12A's 54 ft 6 in (which is strictly 16.61 m; vtr keeps the seed's number).
inline constexpr double kC12WingspanM = 16.16;
/// The C-12's overall length as authored (43 ft 9 in), metres.
inline constexpr double kC12LengthM = 13.34;

/// Resolved parameters. The body frame is x forward, y left, z up, with its origin at the
/// receiver's IMU: on the fuselage centreline at the wing root's quarter chord (the nose is
/// 5.60 m ahead, the tail cone 7.74 m behind, the wing's chord plane 0.45 m below at the root).
/// The entity's pose is not used: the tanker's pose and the offsets below place the receiver.
struct C12ReceiverParams {
  std::string tanker;  ///< the tanker entity (defined above this one) whose frame the offsets use
  /// Where the receiver's IMU starts, tanker body frame (x forward, y left, z up), metres.
  Eigen::Vector3d start_xyz_m{-75.0, 0.0, -25.5};
  /// Where the closure ends (the contact position), tanker body frame, metres (approach closure).
  Eigen::Vector3d contact_xyz_m{-47.0, 0.0, -14.0};
  /// Speed along every straight leg, m/s. Seed 002 Sec. 1.3 assumes < 2 m/s relative to the
  /// tanker; that is an assumption of the seed, not a bound.
  double closure_speed_mps = 1.5;
  double hold_s = 0.0;  ///< held at start_xyz_m this long before moving, seconds
  /// The scripted approach: "closure" (start -> contact, stay), or seed 002 Sec. 3.8's three:
  /// "out_and_back" (start -> turn_xyz_m -> start, stay), "stops" (the same, pausing stop_s every
  /// stop_spacing_m along each leg and at the turn) and "yawing" (out_and_back with a yaw weave).
  std::string approach = "closure";
  /// The far end of the out-and-back approaches, tanker body frame, metres (!= start_xyz_m).
  Eigen::Vector3d turn_xyz_m{-65.5, 0.0, -21.8};
  double stop_s = 5.0;             ///< approach stops: pause at each reference point, seconds
  double stop_spacing_m = 10.0;    ///< approach stops: reference points this far apart per leg, m
  double yaw_amplitude_deg = 2.0;  ///< approach yawing: weave amplitude (seed 002 Sec. 1.3), deg
  /// Approach yawing: weave period, seconds. The weave is a MotionSpec yaw sinusoid about the IMU
  /// relative to the tanker's attitude, yaw = A sin(2 pi (t - hold_s) / T): zero at the end of
  /// the hold, but (sinusoids being unbounded in time, engine/motion.cc) weaving during the hold
  /// and after the return too.
  double yaw_period_s = 10.0;
  std::string airframe_material = "default";  ///< fuselage, wing, fin and stabiliser
  std::string engine_material = "default";    ///< the nacelles and spinners (warm in IR)
  std::string exhaust_material = "default";   ///< the four exhaust stacks (hot in IR)
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, C12ReceiverParams& p);

/// When the receiver reaches contact_xyz_m, seconds from the start of the run:
/// hold_s + |contact_xyz_m - start_xyz_m| / closure_speed_mps.
double c12_contact_time_s(const C12ReceiverParams& p);

/// When the receiver is at its final position for good, seconds from the start of the run:
/// closure: c12_contact_time_s; out_and_back and yawing: hold_s + 2 L / closure_speed_mps with
/// L = |turn_xyz_m - start_xyz_m|; stops: that plus stop_s times the number of stops.
double c12_approach_end_time_s(const C12ReceiverParams& p);

/// The approach's path as (time, position) corners in the tanker body frame: straight
/// constant-speed segments between them (a pause where two corners share a position). For
/// closure: start (and the end of the hold) and contact. The yaw weave is not part of it.
struct C12PathCorner {
  double t_s = 0.0;                                 ///< seconds from the start of the run
  Eigen::Vector3d xyz_m = Eigen::Vector3d::Zero();  ///< the IMU, tanker body frame, metres
};
std::vector<C12PathCorner> c12_approach_path(const C12ReceiverParams& p);

/// The registry entry. Parts ENTITY/airframe (the root: truth.csv origin = the IMU),
/// ENTITY/nacelles and ENTITY/exhausts, all kinematic on one trajectory with the entity frame as
/// body frame; other bodies pass through them.
ModelType c12_receiver_model_type();

}  // namespace vtr
