#include "engine/warning_log.h"

#include <cstdio>

namespace vtr {

WarningLog::WarningLog()
    : sink_([](const std::string& line) { std::fprintf(stderr, "%s\n", line.c_str()); }) {}

WarningLog::WarningLog(Sink sink) : sink_(std::move(sink)) {}

void WarningLog::warn(const std::string& kind, const std::string& message) {
  warn(kind, 1, message);
}

void WarningLog::warn(const std::string& kind, std::int64_t count, const std::string& message) {
  if (count <= 0) return;
  std::int64_t& total = counts_[kind];
  const bool first = total == 0;
  total += count;
  if (first && sink_) {
    sink_("vtr: warning: " + kind + ": " + message + " (each further '" + kind +
          "' is only counted, in summary.json warnings)");
  }
}

std::int64_t WarningLog::count(const std::string& kind) const {
  const auto it = counts_.find(kind);
  return it == counts_.end() ? 0 : it->second;
}

}  // namespace vtr
