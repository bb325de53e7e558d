// The multicopter airframe as the flight code and the simulator both see it: rotor layout, motor
// constants, the rotor-speed command and the motor feedback (seed 004 Sec. 3, Eq. 3). Plain types,
// Eigen only: the mixer (controllers/multicopter_mixer.h) and `model: multicopter` share them.
//
// Body frame x forward, y left, z up (REP-103); every rotor lies in the body's z = 0 plane and
// thrusts along +z. Rotors are numbered counter-clockwise seen from above: in the plus layout
// rotor 0 sits on +x, in the x layout half a spacing (pi/N) to the left of +x. Even rotors spin
// counter-clockwise seen from above (angular velocity +z, spin = +1), odd rotors clockwise
// (spin = -1); a rotor's reaction torque on the body is -spin * k_M * k_F * w^2 about z
// (RotorS's convention), so the counter-clockwise set yaws the body clockwise.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace vtr {

/// Arrangement of the arms around the body.
enum class MulticopterLayout {
  kX,     ///< no rotor on the nose: rotor 0 at azimuth pi/N (front left)
  kPlus,  ///< rotor 0 on the nose (+x)
};

/// What the flight code knows about the airframe (the model's `params:` carry the same values).
struct MulticopterAirframe {
  int rotors = 6;                                    ///< N: 4, 6 or 8
  double arm_length_m = 0.215;                       ///< centre to rotor axis, metres
  MulticopterLayout layout = MulticopterLayout::kX;  ///< arm arrangement
  double motor_constant = 8.54858e-6;                ///< k_F: thrust = k_F w^2, N/(rad/s)^2
  double moment_constant_m = 0.016;                  ///< k_M: drag torque = k_M * thrust, metres
  double max_rotor_speed_radps = 838.0;              ///< motor saturation, rad/s
};

/// One rotor's place on the airframe.
struct RotorGeometry {
  Eigen::Vector3d p_BR_m = Eigen::Vector3d::Zero();  ///< rotor hub in the body frame, metres
  int spin = 1;  ///< +1 counter-clockwise seen from above (w along +z_B), -1 clockwise
};

/// The N rotors in the numbering of the header comment. Precondition: rotors is 4, 6 or 8 and
/// arm_length_m > 0.
std::vector<RotorGeometry> multicopter_rotors(const MulticopterAirframe& airframe);

/// Rotor-speed command to the motor controllers (ESCs), one entry per rotor in rotor order.
struct MulticopterRotorCommand {
  double stamp_s = 0.0;                   ///< time the command was issued, seconds
  std::vector<double> rotor_speed_radps;  ///< commanded speed magnitudes, rad/s (>= 0)
};

/// What the motor controllers report back.
struct MulticopterRotorFeedback {
  double stamp_s = 0.0;                   ///< time of the reading, seconds
  std::vector<double> rotor_speed_radps;  ///< actual speed magnitudes after the motor lag, rad/s
};

}  // namespace vtr
