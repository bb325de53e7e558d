// vtr's end of a SIL/HIL run: the pipeline's flight code runs in a separate process (vtr-onboard)
// that receives the sensor's frames over the Peregrine UDP bridge (sensors/peregrine_camera.h) and
// answers with commands on the vehicle link (interfaces/vehicle_link.h), UDP datagrams carrying the
// serial-style frames. vtr plays the vehicle: it sends the feedback of each frame and applies the
// command that comes back.
//
// Lockstep: the simulation does not step past frame k's time + latency_s before the answer to
// frame k has arrived (deterministic; with latency 0 the run is the in-process run). Free-running:
// the simulation is paced by the wall clock (real_time_factor), commands take effect when they
// arrive, and the latency and jitter of every frame are measured.
#pragma once

#include <nlohmann/json.hpp>

#include <chrono>
#include <deque>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "engine/atomic_file.h"
#include "engine/params.h"
#include "interfaces/udp_socket.h"
#include "interfaces/vehicle_link.h"
#include "onboard/onboard_config.h"
#include "sensors/flash_lidar_sensor.h"
#include "sensors/peregrine_camera.h"

namespace vtr {

/// The `flight_code:` mapping of a pipeline.
struct OnboardLinkParams {
  std::string run = "in_process";  ///< "in_process" or "onboard" (a separate vtr-onboard)
  std::string mode = "lockstep";   ///< "lockstep" or "free_running"
  std::string vehicle_address = "127.0.0.1";  ///< address of vtr's vehicle-link socket
  std::int64_t vehicle_port = 4952;           ///< its port; 0 = the OS picks (see onboard.json)
  double latency_s = 0.0;           ///< lockstep: a command acts this long after its frame, s
  double connect_timeout_s = 60.0;  ///< wait this long for vtr-onboard to start streaming, s
  double command_timeout_s = 5.0;   ///< lockstep: wait this long for a frame's answer, s
  double frame_wait_s = 0.05;       ///< onboard lockstep: wait for a frame's packets, s
  double real_time_factor = 1.0;    ///< free-running: simulated seconds per wall second
  /// True when the flight code runs in vtr-onboard.
  bool onboard() const { return run == "onboard"; }
};

/// Every key of `flight_code:`, with unit, default, bounds and doc.
void visit_params(ParamVisitor& v, OnboardLinkParams& p);

/// Parsing: fails at `flight_code` when it runs onboard and `sensor` is not a flash LiDAR with a
/// bridge.
void require_bridged_sensor(ParamVisitor& v, const std::string& sensor, const OnboardLinkParams& p);

class OnboardLink;
/// The link of a pipeline whose flight code runs onboard, fed by `sensor`'s bridge: fills
/// onboard.camera from the sensor (frame size, K, distortion, field of view, rate) and opens the
/// link (see OnboardLink). Throws RunFailure naming the pipeline if the sensor is no bridged
/// flash LiDAR.
std::unique_ptr<OnboardLink> make_onboard_link(const OnboardLinkParams& params,
                                               const std::string& pipeline, SimSensor* sensor,
                                               const std::string& run_dir, OnboardConfig onboard);

/// The vehicle link of one pipeline in onboard mode.
class OnboardLink {
 public:
  /// Binds the vehicle socket, writes RUN_DIR/onboard.json (`onboard` with the camera's and the
  /// vehicle link's actual addresses and the clock of the mode) and waits until vtr-onboard has
  /// configured the camera, started it and said hello on the link. Throws RunFailure on a bind
  /// error or after connect_timeout_s; returns early on a stop request (the run then stops).
  OnboardLink(const OnboardLinkParams& params, const std::string& pipeline, PeregrineCamera& camera,
              const std::string& run_dir, OnboardConfig onboard);
  ~OnboardLink();

  /// Frame `sequence` was captured at stamp_s (and `sent` over the bridge): sends the frame clock
  /// and `feedback` (its frame_sequence set here).
  void frame_captured(std::uint32_t sequence, double stamp_s, bool sent, VehicleMessage feedback);

  /// Called after every physics step at time t_s. Lockstep: waits for the answer of every frame
  /// whose time + latency has come (RunFailure after command_timeout_s); free-running: paces the
  /// run to the wall clock and takes what has arrived. Returns the commands to apply now, oldest
  /// first (a skipped frame gives none).
  std::vector<VehicleMessage> commands_due(double t_s);

  /// The onboard host's latest status (counters and flight state).
  const HostStatusMessage& host_status() const { return status_; }

  /// Tells vtr-onboard the run is over (ok or failed), completes bridge.csv, returns the bridge
  /// metrics for summary.json.
  nlohmann::json finish(bool ok);

 private:
  struct Pending {
    std::uint32_t sequence = 0;
    double due_s = 0.0;                               // simulation time it must be answered by
    std::chrono::steady_clock::time_point sent_wall;  // when the frame clock went out
    bool answered = false;
  };
  void send(const VehicleMessage& message);
  void receive_available(int timeout_ms);
  void handle(const VehicleMessage& message, std::chrono::steady_clock::time_point now);
  void record_answer(std::uint32_t sequence, bool skipped,
                     std::chrono::steady_clock::time_point now);
  [[noreturn]] void fail(const std::string& what) const;

  OnboardLinkParams p_;
  std::string pipeline_;
  PeregrineCamera& camera_;
  std::optional<UdpSocket> socket_;
  std::optional<UdpEndpoint> onboard_;            // where the onboard's datagrams come from
  std::uint64_t crc_errors_ = 0, malformed_ = 0;  // vehicle-link frames refused
  std::deque<Pending> pending_;
  std::vector<VehicleMessage> ready_;  // answers received, not yet handed out
  HostStatusMessage status_;
  std::unique_ptr<StreamedFile> log_;  // bridge.csv
  std::chrono::steady_clock::time_point wall_start_;
  double sim_start_s_ = -1.0;
  std::uint32_t newest_sent_ = 0;
  std::vector<double> latency_ms_;
  std::uint64_t frames_sent_ = 0, frames_not_sent_ = 0, answers_ = 0, skipped_ = 0, late_ = 0;
  std::uint64_t unanswered_ = 0;
  bool finished_ = false;
};

}  // namespace vtr
