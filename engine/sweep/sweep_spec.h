// The sweep file: a base scenario, fixed overrides and the axes to vary (see README, "Sweeps").
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "engine/sweep/parameter_axes.h"

namespace vtr {

/// Runs a sweep may plan unless its file raises `max_runs` (at most kMaxSweepRuns, 10^6, of
/// engine/sweep/sweep_plan.h).
inline constexpr std::uint64_t kDefaultSweepMaxRuns = 100000;

/// A parsed sweep file. Nothing is expanded yet.
struct SweepSpec {
  std::string name;                     ///< names the sweep (results, report titles)
  std::string file;                     ///< the sweep file as given
  std::string scenario;                 ///< base scenario as written (relative to the sweep file)
  std::string scenario_path;            ///< base scenario file, absolute
  std::vector<std::string> set;         ///< fixed overrides "PATH=VALUE", applied before the axes
  std::vector<GridAxis> grid;           ///< crossed with each other, in file order
  std::uint64_t random_samples = 0;     ///< points drawn jointly over random_axes (0 = none)
  std::uint64_t random_seed = 1;        ///< seed of the sampled values (not of the runs)
  std::vector<RandomAxis> random_axes;  ///< sampled together, one value per axis per sample
  std::vector<std::uint64_t> seeds;     ///< run seeds; empty = the scenario's own seed
  std::uint64_t max_runs = kDefaultSweepMaxRuns;  ///< most runs it may plan (key `max_runs`)
};

/// True for a usable sweep name: one or more of A-Z, a-z, 0-9, '_' and '-' (it names a
/// directory, so "..", "." and anything with a separator are refused).
bool is_sweep_name(const std::string& name);

/// Reads and checks a sweep file. Throws InputError naming the file, line:column and key.
SweepSpec load_sweep_file(const std::string& path);

/// Same, from text; `base_dir` resolves the relative scenario path.
SweepSpec load_sweep_text(const std::string& text, const std::string& file_label,
                          const std::string& base_dir);

}  // namespace vtr
