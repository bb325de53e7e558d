// vtr-onboard's main loop: the host side of the Peregrine protocol (seed 002 Sec. 3.2: configure,
// run-at-rate; Sec. 3.8: frames reassembled from their packets and stamped at the first packet,
// incomplete ones dropped) feeding the flight program, whose commands go out on the vehicle link.
//
// Clock "wall" (hardware, free-running SIL): stamps from the host's steady clock, the latest
// feedback. Clock "lockstep" (SIL): the simulation's frame_clock message gives the stamp and its
// feedback comes with it; every frame the simulation announces is answered, with a command or
// frame_skipped when its packets did not all arrive within frame_wait_s.
#pragma once

#include <atomic>
#include <cstdint>
#include <ostream>

#include "onboard/onboard_config.h"

namespace vtr {

/// What a run of the host did.
struct OnboardRunSummary {
  int exit_code = 0;                   ///< 0: the vehicle ended the run normally; 1: error
  std::uint64_t frames_completed = 0;  ///< frames reassembled
  std::uint64_t frames_dropped = 0;    ///< frames given up incomplete
  std::uint64_t packets_rejected = 0;  ///< camera datagrams refused
  std::uint64_t commands_sent = 0;     ///< commands written to the vehicle link
  std::uint64_t frames_skipped = 0;    ///< lockstep: frame_skipped answers
  std::uint64_t link_errors = 0;       ///< vehicle-link frames with a bad CRC or form
};

/// Runs until the vehicle sends end_of_run, `stop` becomes true, or nothing arrives for
/// idle_timeout_s. Progress and errors go to `log`. Throws std::runtime_error when a socket or
/// device cannot be opened.
OnboardRunSummary run_onboard(const OnboardConfig& config, std::ostream& log,
                              const std::atomic<bool>& stop);

}  // namespace vtr
