// Running a helper program (sbatch, squeue) to its end with its output captured and a time
// limit, and finding one on PATH.
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace vtr {

/// What a finished (or killed) program left.
struct ProgramOutput {
  int exit_code = -1;      ///< exit status; 128 + N when killed by signal N; -1 when not started
  std::string out;         ///< its stdout, at most kMaxProgramOutputBytes kept
  std::string err;         ///< its stderr, at most kMaxProgramOutputBytes kept
  bool timed_out = false;  ///< killed (SIGKILL) because it ran past the time limit
  bool stopped = false;    ///< ended (SIGTERM, then SIGKILL after 2 s) because `stop` was set
};

/// Bytes of each stream that run_program keeps (the rest is read and dropped), 1 MiB.
inline constexpr std::size_t kMaxProgramOutputBytes = 1 << 20;

/// The absolute path of the executable `name` in the directories of $PATH; empty when there is
/// none. A name with a '/' is returned as it is when that file is executable.
std::string find_on_path(const std::string& name);

/// Runs argv[0] (a path) with argv[1..], stdin from /dev/null, the environment of this process
/// without the variables named in `unset`, until it exits or `timeout_s` seconds (wall clock)
/// have passed: then it is killed with SIGKILL. Never throws for the program's own failure (see
/// exit_code); throws runtime_error when it cannot be started. When `stop` is given and becomes
/// true (a signal to this process), the program gets SIGTERM, and SIGKILL 2 s later.
ProgramOutput run_program(const std::vector<std::string>& argv, double timeout_s,
                          const std::vector<std::string>& unset = {},
                          const std::atomic<bool>* stop = nullptr);

}  // namespace vtr
