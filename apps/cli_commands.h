// The `vtr` subcommands. Each returns the process exit code: 0 ok, 1 runtime failure,
// 2 bad input, 130 interrupted.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vtr {

/// Options of `vtr run`.
struct RunCommand {
  std::string scenario;               ///< file or shipped name; empty = default
  std::string out_dir;                ///< run directory; empty = runs/NAME-UTCSTAMP
  std::optional<std::uint64_t> seed;  ///< overrides the scenario seed
  std::vector<std::string> set;       ///< --set PATH=VALUE
  bool overwrite = false;             ///< replace a finished run in out_dir
};

/// `vtr run`: prints the run directory on stdout.
int run_command(const RunCommand& command, const std::atomic<bool>& stop);
/// `vtr validate`: parse and validate only.
int validate_command(const std::string& scenario, const std::vector<std::string>& set);
/// `vtr scenarios`: the shipped scenarios with one line each.
int scenarios_command();

/// Options of `vtr pixels-on-target`.
struct PixelsOnTargetCommand {
  std::string out_dir = "figures";          ///< where the CSV and pictures go
  std::vector<double> fovs_deg = {30, 45};  ///< lenses (seed 000 Fig. 2: 30 and 45 deg)
};
/// `vtr pixels-on-target`: Fig. 2 from 15 to 50 ft in 0.5 ft steps; prints the CSV path.
int pixels_on_target_command(const PixelsOnTargetCommand& command);

}  // namespace vtr
