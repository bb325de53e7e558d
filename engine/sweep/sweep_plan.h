// Expanding a sweep into its runs, each named by a stable hash of what it changes.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "engine/sweep/sweep_spec.h"

namespace vtr {

/// One run of a sweep.
struct SweepRun {
  std::size_t index = 0;  ///< position in the expansion (grid-major, then sample, then seed)
  std::vector<std::pair<std::string, std::string>> params;  ///< axis path -> YAML text, axis order
  std::optional<std::uint64_t> seed;  ///< run seed; empty = the scenario's own seed
  std::string id;                     ///< stable hash of scenario, set, params and seed (16 hex)

  /// Run directory relative to the sweep directory: "runs/ID".
  std::string dir() const { return "runs/" + id; }
  /// The --set list of this run: the sweep's fixed set, then the axis values.
  std::vector<std::string> overrides(const SweepSpec& spec) const;
};

/// A sweep with every run listed.
struct SweepPlan {
  SweepSpec spec;
  std::vector<std::string> axes;  ///< axis paths: grid axes, then random axes
  std::vector<SweepRun> runs;     ///< in expansion order
};

/// Most runs one sweep may have: plan_sweep refuses more (a few short lines of grid, samples and
/// seeds could otherwise ask for 10^12 runs and exhaust memory before anything runs).
inline constexpr std::uint64_t kMaxSweepRuns = 1000000;

/// Runs of the expansion: each grid axis's value count x random samples x seeds (each at least
/// 1), saturating at UINT64_MAX.
std::uint64_t sweep_run_count(const SweepSpec& spec);

/// Expands grid x random samples x seeds. Throws InputError past kMaxSweepRuns runs. Deterministic:
/// the same spec gives the same runs, values and ids on every machine. Throws InputError when two
/// runs would be identical.
SweepPlan plan_sweep(const SweepSpec& spec);

/// The stable id of a run: FNV-1a 64 of "vtr-run-v1", the scenario as written, every override
/// sorted by path (later ones win) and the seed, finished with mix64, as 16 lower-case hex
/// digits.
std::string sweep_run_id(const std::string& scenario, const std::vector<std::string>& overrides,
                         std::optional<std::uint64_t> seed);
/// True for a run id as sweep_run_id makes them: exactly 16 lower-case hex digits (so an id read
/// back from a manifest can never name a path outside runs/).
bool is_sweep_run_id(const std::string& id);

/// True when `index` belongs to shard `shard` (1-based) of `count`: index % count == shard - 1.
bool in_shard(std::size_t index, int shard, int count);

}  // namespace vtr
