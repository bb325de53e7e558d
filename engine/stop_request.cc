#include "engine/stop_request.h"

namespace vtr {

namespace {
// Constant-initialised, so a handler never meets a guarded (locking) static initialisation.
constinit std::atomic<bool> g_stop_request{false};
static_assert(std::atomic<bool>::is_always_lock_free);
}  // namespace

std::atomic<bool>& stop_request() {
  return g_stop_request;
}

StopRequested::StopRequested(const std::string& stage)
    : std::runtime_error("interrupted by a signal while " + stage + "; nothing was written") {}

void throw_if_stop_requested(const std::string& stage) {
  if (stop_request().load(std::memory_order_relaxed)) throw StopRequested(stage);
}

}  // namespace vtr
