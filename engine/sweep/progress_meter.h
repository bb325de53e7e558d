// Progress of long work (sweeps, datasets) on stderr: a bar with count, rate and ETA on a
// terminal, plain lines otherwise (logs, batch jobs).
#pragma once

#include <chrono>
#include <cstdint>
#include <ostream>
#include <string>

namespace vtr {

/// Reports `done` of `total` items. Not thread-safe; call from one thread.
class ProgressMeter {
 public:
  /// label: what is counted ("runs", "frames"); bar: draw a bar (a TTY) instead of lines.
  ProgressMeter(std::ostream& out, std::string label, std::uint64_t total, bool bar);
  /// Records that `done` items are finished in total; `note` is appended (e.g. "3 skipped").
  void update(std::uint64_t done, const std::string& note = "");
  /// Ends the bar's line.
  void finish();

  /// "12/90 runs, 0.83 runs/s, ETA 1m34s" (the text of one update).
  static std::string describe(std::uint64_t done, std::uint64_t total, const std::string& label,
                              double elapsed_s, std::uint64_t counted_from);

 private:
  std::ostream& out_;
  std::string label_;
  std::uint64_t total_;
  bool bar_;
  std::uint64_t first_done_ = 0;  ///< items already done when timing started (skipped)
  bool started_ = false;
  std::chrono::steady_clock::time_point start_;
  std::chrono::steady_clock::time_point last_line_;
};

}  // namespace vtr
