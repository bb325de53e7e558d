// `vtr sweep` and `vtr collect`.
#pragma once

#include <atomic>
#include <string>
#include <vector>

namespace vtr {

/// Options of `vtr sweep`.
struct SweepCommand {
  std::string sweep_file;  ///< the sweep YAML
  std::string out_dir;     ///< empty = sweeps/NAME
  int jobs = 1;            ///< parallel runs
  std::string shard;       ///< "I/N" (1-based); empty = the whole sweep
};

/// `vtr sweep`: expands, validates every run, runs the missing ones; prints the results path.
/// Exit code 0 when every run of the shard is complete, 1 when some failed, 130 when stopped.
int sweep_command(const SweepCommand& command, const std::atomic<bool>& stop);

/// `vtr collect DIR [SHARD_DIR...]`: copies complete runs of other shard directories into DIR
/// and rebuilds DIR/results.csv from every complete run; prints its path.
int collect_command(const std::string& sweep_dir, const std::vector<std::string>& shard_dirs);

/// Parses "I/N" (1 <= I <= N). Throws InputError naming --shard.
void parse_shard(const std::string& text, int& shard, int& count);

}  // namespace vtr
