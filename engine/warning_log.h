// Run-time warnings counted per kind, after MuJoCo's mj_warning habit: every warning is counted,
// the first of each kind is printed once, and summary.json lists the counts under "warnings".
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <string>

namespace vtr {

/// Kinds of warning the engine and the shipped models raise (summary.json `warnings{}` keys).
namespace warning_kind {
inline constexpr const char* kMeshLoad = "mesh_load";          ///< a mesh loader reported a problem
inline constexpr const char* kValueClamped = "value_clamped";  ///< a run-time value was clamped
inline constexpr const char* kConstraintError = "constraint_error";  ///< a joint came apart
inline constexpr const char* kFrameSkipped = "frame_skipped";        ///< a sensor missed a frame
}  // namespace warning_kind

/// Counts warnings per kind and prints the first of each kind through a sink. Not thread-safe:
/// one log belongs to one run (the World owns it).
class WarningLog {
 public:
  /// Receives one printable line (no trailing newline) for the first warning of each kind.
  using Sink = std::function<void(const std::string& line)>;

  /// A log that prints to stderr as "vtr: warning: KIND: MESSAGE ...".
  WarningLog();
  /// A log that hands its printed lines to `sink` (tests); a null sink prints nothing.
  explicit WarningLog(Sink sink);

  /// Counts one warning of `kind`; prints `message` when it is the first of its kind.
  void warn(const std::string& kind, const std::string& message);
  /// Counts `count` (>= 0) warnings of `kind` at once; prints `message` when they are the first.
  void warn(const std::string& kind, std::int64_t count, const std::string& message);

  /// Warnings counted so far per kind (only kinds that occurred), sorted by kind.
  const std::map<std::string, std::int64_t>& counts() const { return counts_; }
  /// Warnings of one kind counted so far.
  std::int64_t count(const std::string& kind) const;

 private:
  Sink sink_;
  std::map<std::string, std::int64_t> counts_;
};

}  // namespace vtr
