// `model: multicopter` — an N-rotor multicopter (N = 4, 6, 8; x or plus layout) as one Bullet
// rigid body flown by rotor speed commands: seed 004 Eq. 3's rigid-body dynamics (Bullet
// integrates m a = F and I dw/dt + w x I w = tau, gyroscopic term included), a first-order lag
// per motor with saturation at max_rotor_speed_radps, per-rotor thrust k_F w^2 along +z_B at the
// rotor hub, the reaction yaw torque -spin * k_M * k_F w^2 (rotor numbering and spin convention of
// interfaces/multicopter.h: even rotors counter-clockwise seen from above), RotorS's rotor drag
// -c_rd |w| v_perp (air-relative velocity of the hub in the rotor plane) at each hub, and linear
// body drag against the environment's air (World port "air"). Its rotors blow a downwash wake
// (engine/rotor_wake.h) into that air, which the other bodies feel (its own wake is left out), and
// it may carry red markers for the marker-based pose (seed 004 Sec. 2; part ENTITY/markers).
// The flight code writes MulticopterRotorCommand to World port "ENTITY" and reads the motor
// feedback there; pose and velocity truth are the body's state (ENTITY/body).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

#include "engine/extensions.h"
#include "engine/rotor_wake.h"
#include "interfaces/multicopter.h"
#include "interfaces/receiver_markers.h"

namespace vtr {

/// Optional marker set (`markers:`; absent = none): spheres fixed to the body.
struct MulticopterMarkers {
  bool enabled = false;  ///< true when `markers:` is given
  std::vector<Eigen::Vector3d> layout_m =
      default_receiver_marker_layout_m();  ///< sphere centres in the body frame, metres
  double radius_m = 0.025;                 ///< sphere radius, metres
  std::string material;                    ///< scenario material (red for seed 004's detector)
};

/// Resolved parameters. Body frame x forward, y left, z up, origin at the centre of mass and in
/// the rotor plane. Defaults: the hexacopter preset (RotorS's AscTec Firefly).
struct MulticopterParams {
  std::string preset = "hexacopter";  ///< preset the defaults came from (hexacopter, octocopter)
  int rotors = 6;                     ///< N: 4, 6 or 8
  std::string frame_layout = "x";     ///< x (no rotor on the nose) or plus (rotor 0 on +x)
  double arm_length_m = 0.215;        ///< centre to rotor axis, metres
  double mass_kg = 1.5;               ///< total mass, kg
  Eigen::Vector3d inertia_kgm2{0.0347563, 0.0458929, 0.0977};  ///< principal Ixx, Iyy, Izz
  double motor_constant = 8.54858e-6;          ///< k_F: rotor thrust = k_F w^2, N/(rad/s)^2
  double moment_constant = 0.016;              ///< k_M: rotor drag torque = k_M * thrust, metres
  double motor_time_constant_s = 0.0125;       ///< first-order motor lag (up and down), seconds
  double max_rotor_speed_radps = 838.0;        ///< motor saturation, rad/s
  double rotor_drag_coefficient = 8.06428e-5;  ///< c_rd: F = -c_rd |w| v_perp, N s^2/m
  double rotor_radius_m = 0.1;                 ///< propeller disc radius (mesh, collision), m
  Eigen::Vector3d body_drag_nspm{0.1, 0.1, 0.15};  ///< linear body drag per body axis, N/(m/s)
  bool start_at_hover = true;              ///< rotors start (and are commanded) at hover speed
  std::string body_material = "default";   ///< centre body and arms
  std::string rotor_material = "default";  ///< rotor discs
  bool downwash = true;                    ///< its rotors' wake blows on other bodies
  MulticopterMarkers markers;              ///< red markers (none unless `markers:` is given)
};

/// Names of the presets: hexacopter (RotorS firefly) and octocopter (scaled from it).
std::vector<std::string> multicopter_preset_names();

/// Defaults of a preset. Precondition: the name is one of multicopter_preset_names().
MulticopterParams multicopter_preset(const std::string& name);

/// Every key of the model's `params:` with unit, default, bounds and doc (engine/params.h).
/// Parsing starts from multicopter_preset(preset), so the preset sets the defaults.
void visit_params(ParamVisitor& v, MulticopterParams& p);

/// The keys of `markers:` (layout_m, radius_m, material); `enabled` is set by its presence.
void visit_params(ParamVisitor& v, MulticopterMarkers& m);

/// The airframe the flight code (the mixer) needs, from resolved params.
MulticopterAirframe multicopter_airframe(const MulticopterParams& p);

/// The multicopter's run-time interface, World port "ENTITY".
struct MulticopterPort {
  std::size_t body = 0;          ///< ENTITY/body: pose and velocity truth
  MulticopterAirframe airframe;  ///< layout and motor constants (for the mixer)
  double mass_kg = 0.0;          ///< total mass, kg
  Eigen::Vector3d inertia_kgm2 = Eigen::Vector3d::Zero();  ///< principal inertia, kg m^2
  double hover_rotor_speed_radps = 0.0;                    ///< sqrt(m |g| / (N k_F)), rad/s
  MulticopterRotorCommand command;    ///< written by the flight code (N entries)
  MulticopterRotorFeedback feedback;  ///< rotor speeds after the motor lag, every substep
  /// Truth marker centres in the body frame (the pose solver's model points), metres; empty
  /// without `markers:`.
  std::vector<Eigen::Vector3d> marker_layout_B_m;
  double marker_radius_m = 0.0;  ///< marker sphere radius, metres (0 without markers)
  /// Its source in the air's rotor wake (AirMass::rotor_wake()); kNoSource when downwash is off.
  /// Ask the air with it to leave its own wake out.
  std::size_t wake_source = RotorWake::kNoSource;
};

/// The registry entry. Parts: ENTITY/body (dynamic; centre body, arms and rotor discs collide;
/// mount sensors here), ENTITY/rotors (the discs drawn in rotor_material, riding on the body) and,
/// with `markers:`, ENTITY/markers (the spheres in their material, riding on the body, no
/// collision).
ModelType multicopter_model_type();

}  // namespace vtr
