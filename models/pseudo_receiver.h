// `model: pseudo_receiver` — seed 003's ground target (Sec. 3.7, Figs. 16-17): a wagon carrying,
// on steel pipes, a wooden platform with a pseudo body board and an angled pseudo wing (1.842 m
// span, Eq. 7), covered in a random-pattern texture for block matching, plus warm parts for the IR
// camera (an engine and a hot exhaust). It drives a scripted approach along its own +x (forward)
// or -x (reverse), optionally yawing (Tables 1-2).
#pragma once

#include <string>

#include "engine/extensions.h"

namespace vtr {

/// Resolved parameters. The entity's origin is the receiver's IMU (seed 003 measures errors
/// there): every part's body frame is the entity frame, and the IMU sits on the platform.
struct PseudoReceiverParams {
  double wingspan_m = 1.842;       ///< pseudo wing span (seed 003 Eq. 7), metres
  double wing_chord_m = 0.45;      ///< wing chord, metres
  double wing_angle_deg = 20.0;    ///< wing pitched up so the cameras see it at an angle, deg
  double body_length_m = 1.5;      ///< pseudo body board along x, metres
  double body_height_m = 0.4;      ///< pseudo body board height, metres
  double platform_height_m = 1.5;  ///< platform top above the ground, metres (IMU height)
  std::string pattern_material = "default";  ///< body and wing (give it a random_shapes pattern)
  std::string frame_material = "default";    ///< wagon, pipes and platform
  std::string engine_material = "default";   ///< the warm engine block (IR)
  std::string exhaust_material = "default";  ///< the hot exhaust (IR)
  std::string direction = "forward";         ///< forward (+x) or reverse (-x) approach
  double approach_distance_m = 12.0;         ///< distance driven, metres (0 = parked)
  double approach_speed_mps = 1.0;           ///< driving speed, m/s
  double start_delay_s = 0.0;                ///< parked this long before driving, seconds
  double yaw_amplitude_deg = 0.0;            ///< yaw weave amplitude while driving, degrees
  double yaw_rate_hz = 0.1;                  ///< yaw weave frequency, Hz
};

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
void visit_params(ParamVisitor& v, PseudoReceiverParams& p);

/// The registry entry. Parts ENTITY/airframe (body and wing), ENTITY/frame, ENTITY/engine and
/// ENTITY/exhaust, all kinematic on one trajectory with the entity frame as body frame.
ModelType pseudo_receiver_model_type();

}  // namespace vtr
