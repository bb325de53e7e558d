#include "engine/sweep/sweep_plan.h"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <map>

#include "engine/random_stream.h"
#include "engine/stop_request.h"

namespace vtr {

std::vector<std::string> SweepRun::overrides(const SweepSpec& spec) const {
  std::vector<std::string> all = spec.set;
  for (const auto& [path, value] : params) all.push_back(path + "=" + value);
  return all;
}

std::string sweep_run_id(const std::string& scenario, const std::vector<std::string>& overrides,
                         std::optional<std::uint64_t> seed) {
  std::map<std::string, std::string> by_path;  // sorted; a later override of a path wins
  for (const std::string& setting : overrides) {
    const std::size_t eq = setting.find('=');
    by_path[setting.substr(0, eq)] = eq == std::string::npos ? "" : setting.substr(eq + 1);
  }
  std::string canonical = "vtr-run-v1\nscenario=" + scenario + "\n";
  for (const auto& [path, value] : by_path) canonical += "set " + path + "=" + value + "\n";
  canonical += "seed=" + (seed ? std::to_string(*seed) : std::string("scenario")) + "\n";
  std::uint64_t hash = 1469598103934665603ull;  // FNV-1a 64 offset basis
  for (unsigned char c : canonical) {
    hash ^= c;
    hash *= 1099511628211ull;  // FNV-1a 64 prime
  }
  hash = mix64(hash);  // spread FNV's weak low-order avalanche over every digit
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

bool is_sweep_run_id(const std::string& id) {
  if (id.size() != 16) return false;
  for (const char c : id)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

bool in_shard(std::size_t index, int shard, int count) {
  return static_cast<int>(index % static_cast<std::size_t>(count)) == shard - 1;
}

std::uint64_t sweep_run_count(const SweepSpec& spec) {
  std::uint64_t count = 1;
  const auto times = [&count](std::uint64_t n) {
    n = std::max<std::uint64_t>(n, 1);
    count = count > UINT64_MAX / n ? UINT64_MAX : count * n;
  };
  for (const GridAxis& axis : spec.grid) times(axis.values.size());
  times(spec.random_samples);
  times(spec.seeds.size());
  return count;
}

SweepPlan plan_sweep(const SweepSpec& spec) {
  if (const std::uint64_t runs = sweep_run_count(spec); runs > kMaxSweepRuns) {
    SourceLocation loc;
    loc.file = spec.file;
    std::string parts;
    for (const GridAxis& axis : spec.grid)
      parts += (parts.empty() ? "grid " : " x ") + std::to_string(axis.values.size());
    if (spec.random_samples > 0)
      parts += (parts.empty() ? "" : ", ") + std::to_string(spec.random_samples) + " samples";
    if (!spec.seeds.empty())
      parts += (parts.empty() ? "" : ", ") + std::to_string(spec.seeds.size()) + " seeds";
    throw InputError(loc, "",
                     "the sweep has " + (runs == UINT64_MAX ? "over 2^64" : std::to_string(runs)) +
                         " runs (" + parts + "); at most " + std::to_string(kMaxSweepRuns));
  }
  SweepPlan plan;
  plan.spec = spec;
  for (const GridAxis& axis : spec.grid) plan.axes.push_back(axis.path);
  for (const RandomAxis& axis : spec.random_axes) plan.axes.push_back(axis.path);

  // Grid points in row-major order: the last axis varies fastest.
  std::vector<std::vector<std::pair<std::string, std::string>>> points(1);
  for (const GridAxis& axis : spec.grid) {
    std::vector<std::vector<std::pair<std::string, std::string>>> next;
    for (const auto& point : points) {
      for (const std::string& value : axis.values) {
        next.push_back(point);
        next.back().emplace_back(axis.path, value);
      }
    }
    points = std::move(next);
  }
  // Random samples are shared by every grid point, so cells are compared on the same draws.
  std::vector<std::vector<std::pair<std::string, std::string>>> samples(1);
  if (spec.random_samples > 0) {
    samples.assign(spec.random_samples, {});
    for (std::uint64_t s = 0; s < spec.random_samples; ++s) {
      for (const RandomAxis& axis : spec.random_axes)
        samples[s].emplace_back(axis.path, sample_axis(axis, spec.random_seed, s, "sweep/random"));
    }
  }
  std::vector<std::optional<std::uint64_t>> seeds;
  for (std::uint64_t seed : spec.seeds) seeds.emplace_back(seed);
  if (seeds.empty()) seeds.emplace_back(std::nullopt);

  std::map<std::string, std::size_t> seen;
  for (const auto& point : points) {
    for (const auto& sample : samples) {
      for (const auto& seed : seeds) {
        throw_if_stop_requested("planning the sweep");
        SweepRun run;
        run.index = plan.runs.size();
        run.params = point;
        run.params.insert(run.params.end(), sample.begin(), sample.end());
        run.seed = seed;
        run.id = sweep_run_id(spec.scenario, run.overrides(spec), seed);
        const auto [it, fresh] = seen.emplace(run.id, run.index);
        if (!fresh) {
          SourceLocation loc;
          loc.file = spec.file;
          throw InputError(loc, "",
                           "runs " + std::to_string(it->second) + " and " +
                               std::to_string(run.index) +
                               " are identical (a grid axis lists a value twice?)");
        }
        plan.runs.push_back(std::move(run));
      }
    }
  }
  return plan;
}

}  // namespace vtr
