#include "engine/random_stream.h"

#include <boost/random/normal_distribution.hpp>

namespace vtr {

std::uint64_t mix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}

std::uint64_t derive_stream_seed(std::uint64_t root_seed, std::string_view name) {
  std::uint64_t hash = 0xcbf29ce484222325ull;  // FNV-1a offset basis
  for (const char c : name) {
    hash ^= static_cast<unsigned char>(c);
    hash *= 0x100000001b3ull;  // FNV prime
  }
  return mix64(mix64(root_seed) ^ hash);
}

RandomStream::RandomStream(std::uint64_t root_seed, std::string_view name)
    : engine_(derive_stream_seed(root_seed, name)) {}

double RandomStream::uniform() {
  return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
}

double RandomStream::uniform(double lo, double hi) {
  return lo + (hi - lo) * uniform();
}

double RandomStream::normal() {
  // Stateless between calls (the ziggurat keeps no spare), so a stream's values depend only on
  // how many bits were drawn before.
  return boost::random::normal_distribution<double>()(engine_);
}

double RandomStream::normal(double mean, double sigma) {
  return mean + sigma * normal();
}

}  // namespace vtr
