#include "engine/sweep/progress_meter.h"

#include <cmath>
#include <cstdio>

namespace vtr {
namespace {

std::string duration_text(double seconds) {
  if (!std::isfinite(seconds)) return "?";
  const auto s = static_cast<long long>(std::llround(seconds));
  char text[32];
  if (s >= 3600)
    std::snprintf(text, sizeof text, "%lldh%02lldm", s / 3600, (s / 60) % 60);
  else if (s >= 60)
    std::snprintf(text, sizeof text, "%lldm%02llds", s / 60, s % 60);
  else
    std::snprintf(text, sizeof text, "%llds", s);
  return text;
}

}  // namespace

ProgressMeter::ProgressMeter(std::ostream& out, std::string label, std::uint64_t total, bool bar)
    : out_(out), label_(std::move(label)), total_(total), bar_(bar) {}

std::string ProgressMeter::describe(std::uint64_t done, std::uint64_t total,
                                    const std::string& label, double elapsed_s,
                                    std::uint64_t counted_from) {
  const double worked = static_cast<double>(done - std::min(done, counted_from));
  const double rate = elapsed_s > 0 ? worked / elapsed_s : 0.0;
  const double eta = rate > 0 ? static_cast<double>(total - std::min(total, done)) / rate : NAN;
  char text[160];
  std::snprintf(text, sizeof text, "%llu/%llu %s, %.2f %s/s, ETA %s",
                static_cast<unsigned long long>(done), static_cast<unsigned long long>(total),
                label.c_str(), rate, label.c_str(),
                done >= total ? "0s" : duration_text(eta).c_str());
  return text;
}

void ProgressMeter::update(std::uint64_t done, const std::string& note) {
  const auto now = std::chrono::steady_clock::now();
  if (!started_) {
    started_ = true;
    first_done_ = done;
    start_ = now;
    last_line_ = now - std::chrono::hours(1);
  }
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const std::string text = describe(done, total_, label_, elapsed, first_done_) +
                           (note.empty() ? "" : " (" + note + ")");
  if (bar_) {
    const int width = 30;
    const int filled =
        total_ == 0 ? width : static_cast<int>(width * std::min(done, total_) / total_);
    out_ << "\r[" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(width - filled), '.') << "] " << text << "\033[K"
         << std::flush;
    return;
  }
  // Plain lines: at most one every 2 s, plus the last.
  if (done < total_ && now - last_line_ < std::chrono::seconds(2)) return;
  last_line_ = now;
  out_ << "progress: " << text << '\n' << std::flush;
}

void ProgressMeter::finish() {
  if (bar_ && started_) out_ << '\n' << std::flush;
}

}  // namespace vtr
