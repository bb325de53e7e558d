// The process-wide stop request: set by `vtr`'s handler for SIGINT, SIGTERM and SIGHUP, and read
// at interruption points while loading and validating (the runner reads it between physics steps
// through RunOptions::stop).
#pragma once

#include <atomic>
#include <stdexcept>
#include <string>

namespace vtr {

/// The flag a signal handler sets; lock-free, so it may be stored to from a handler.
std::atomic<bool>& stop_request();

/// Thrown at an interruption point once a stop was requested; `vtr` exits 130 on it.
class StopRequested : public std::runtime_error {
 public:
  /// `stage` says what was interrupted ("loading", "validating", "planning the sweep").
  explicit StopRequested(const std::string& stage);
};

/// Throws StopRequested(stage) if a stop has been requested; cheap enough for every loop pass.
void throw_if_stop_requested(const std::string& stage);

}  // namespace vtr
