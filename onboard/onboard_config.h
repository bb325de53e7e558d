// vtr-onboard's configuration: where the camera and the vehicle are, which flight program runs and
// every parameter of its flight code. vtr writes it into a run directory as onboard.json, from the
// resolved scenario, so that a SIL run's onboard process flies exactly the in-process settings; a
// team pointing vtr-onboard at a real camera changes camera.address and nothing else.
#pragma once

#include <array>
#include <stdexcept>
#include <string>

#include "controllers/ground_test_guidance.h"
#include "controllers/probe_drogue_guidance.h"
#include "interfaces/frames.h"
#include "interfaces/udp_socket.h"
#include "perception/drogue_centre.h"

namespace vtr {

/// The camera end: the Peregrine UDP protocol (seed 002 Sec. 3.2) and the frame geometry the host
/// knows from its calibration (the wire carries only pixels).
struct OnboardCameraConfig {
  UdpEndpoint camera{"127.0.0.1", 4950};  ///< where the camera listens for commands
  UdpEndpoint local{"127.0.0.1", 0};      ///< the host's socket (frames arrive here); 0 = any port
  int width = 128;                        ///< columns, pixels
  int height = 32;                        ///< rows, pixels
  int packets_per_frame = 11;             ///< Table 2 message 5
  double rate_hz = 10.0;                  ///< frame rate the camera runs at, Hz
  std::array<double, 9> K{};              ///< intrinsics, row-major 3x3, pixels
  std::array<double, 2> distortion{};     ///< radial k1, k2
  double fov_horizontal_rad = 0.0;        ///< full horizontal field of view, radians
  double fov_vertical_rad = 0.0;          ///< full vertical field of view, radians
};

/// The vehicle end: the serial-style command link (interfaces/vehicle_link.h) over UDP or a tty.
struct OnboardVehicleConfig {
  std::string link = "udp";                ///< "udp" or "serial"
  UdpEndpoint address{"127.0.0.1", 4952};  ///< udp: the vehicle's (vtr's) socket
  std::string device;                      ///< serial: the tty path (/dev/ttyACM0, /dev/pts/N)
  int baud = 115200;                       ///< serial: baud rate
};

/// Everything vtr-onboard needs.
struct OnboardConfig {
  /// The flight program: drogue_ground_test (seed 000 ground robot) or probe_drogue_approach
  /// (the airborne receiver).
  std::string program = "drogue_ground_test";
  /// "lockstep": the host clock is the simulation's (frame_clock messages), each frame is
  /// answered; "wall": the host's steady clock, as on hardware.
  std::string clock = "wall";
  double frame_wait_s = 0.5;      ///< lockstep: wait this long for a frame's packets, seconds
  double idle_timeout_s = 30.0;   ///< nothing from camera or vehicle this long: give up, seconds
  OnboardCameraConfig camera;     ///< camera link and frame geometry
  OnboardVehicleConfig vehicle;   ///< vehicle link
  DrogueCentreParams perception;  ///< drogue_ground_test: the Sec. 3.4 estimator
  GroundTestGuidanceParams guidance;  ///< drogue_ground_test: the Sec. 3.5 guidance ("guidance")
  /// probe_drogue_approach: the probe-and-drogue guidance (the file's "guidance" too).
  ProbeDrogueGuidanceParams probe_guidance;
};

/// A bad onboard configuration: the message names the file and the key.
class OnboardConfigError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Parses onboard.json text. Missing keys keep their defaults; unknown keys, wrong types and
/// out-of-range values throw OnboardConfigError("FILE: KEY: what was expected").
OnboardConfig parse_onboard_config(const std::string& json_text, const std::string& file);
/// The configuration as JSON text (every key; doubles with 17 significant digits, so that
/// parse_onboard_config gives back the same bits).
std::string onboard_config_json(const OnboardConfig& config);

/// A frame's host-side fields from the calibration: size, K, distortion and field of view.
void apply_camera_geometry(const OnboardCameraConfig& camera, FlashLidarFrame& frame);

}  // namespace vtr
