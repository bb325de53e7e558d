// `vtr dataset`.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vtr {

/// Most samples one `vtr dataset` writes (--frames), and the largest --every and
/// --frames-per-episode: every episode's draws are validated before the first is run.
inline constexpr std::uint64_t kMaxDatasetFrames = 10'000'000;

/// Options of `vtr dataset`.
struct DatasetCommand {
  std::string scenario;                      ///< scenario file or shipped name
  std::string out_dir;                       ///< dataset directory (must not hold a dataset)
  std::uint64_t frames = 100;                ///< samples to write
  std::uint64_t every = 1;                   ///< keep every K-th sensor frame
  std::optional<std::uint64_t> seed;         ///< root seed; default the scenario's
  std::vector<std::string> set;              ///< fixed --set overrides
  std::string randomize_file;                ///< YAML with `axes:` drawn per episode; empty = none
  std::optional<std::uint64_t> per_episode;  ///< samples per episode; default: 1 when randomised,
                                             ///< else until the run ends
  std::string sensor;                        ///< flash-LiDAR or camera; empty = the first one
  std::string format = "native";             ///< writer format
  std::vector<double> split = {0.8, 0.1, 0.1};  ///< train, val, test fractions
};

/// Runs episodes until `frames` samples are written; writes the card, splits and index. Prints
/// the dataset directory. Exit 0, 1 (an episode failed) or 130 (stopped; what was written is
/// complete and indexed).
int dataset_command(const DatasetCommand& command, const std::string& command_line,
                    const std::atomic<bool>& stop);

}  // namespace vtr
