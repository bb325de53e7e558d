// The `vtr run` progress bar on a terminal's stderr.
#pragma once

#include <cstdint>
#include <string>

namespace vtr {

/// One redraw of the bar: "\r[####    ] 39%" for step of total steps (no newline). `last` is
/// the call after the run has ended: it draws the bar once more and ends the line, so that what
/// is printed next starts on a line of its own. A run that ended early but complete (every
/// pipeline finished) is passed as step == total by the runner.
std::string progress_bar_text(std::int64_t step, std::int64_t total, bool last);

}  // namespace vtr
