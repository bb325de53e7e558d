// Deterministic random streams: one root seed per run, one independent stream per named
// consumer (sensor, disturbance), derived from (seed, stable name). No global state.
#pragma once

#include <pcg_random.hpp>

#include <cstdint>
#include <string_view>

namespace vtr {

/// SplitMix64 finaliser: a bijective 64-bit mix.
std::uint64_t mix64(std::uint64_t x);

/// Seed of the stream called `name` under `root_seed` (FNV-1a of the name, mixed with the root).
std::uint64_t derive_stream_seed(std::uint64_t root_seed, std::string_view name);

/// A reproducible stream of uniform and normal variates: PCG64 (pcg-cpp) bits, a 53-bit uniform
/// written here and Boost.Random's ziggurat normal. Neither transform is a std::*_distribution,
/// so values are identical across standard libraries.
class RandomStream {
 public:
  /// Stream `name` of the run seeded with `root_seed`.
  RandomStream(std::uint64_t root_seed, std::string_view name);

  std::uint64_t next_u64() { return engine_(); }  ///< raw 64-bit draw
  double uniform();                               ///< uniform in [0, 1), 53-bit resolution
  double uniform(double lo, double hi);           ///< uniform in [lo, hi)
  double normal();                                ///< standard normal (ziggurat)
  double normal(double mean, double sigma);       ///< normal with the given mean and sigma

 private:
  pcg64 engine_;
};

}  // namespace vtr
