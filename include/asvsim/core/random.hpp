#pragma once
/// \file
/// Seeded random numbers that are identical on every platform and standard
/// library: std::mt19937_64 is specified bit for bit by the standard, but the
/// std distributions are not, so the distributions are written here.

#include <cmath>
#include <cstdint>
#include <random>

#include "asvsim/core/units.hpp"

namespace asvsim {

/// SplitMix64 finaliser: decorrelates a seed and a stream id into a new seed.
inline constexpr std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

/// Reproducible random stream. Copyable: a copy continues identically, which is
/// what snapshots and resets need.
class Rng {
 public:
  explicit Rng(std::uint64_t seed = 0) : engine_(seed) {}

  /// Uniform in [0, 1).
  double uniform() {
    // 53 random bits -> a double in [0, 1)
    return static_cast<double>(engine_() >> 11) * 0x1.0p-53;
  }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }

  /// Standard normal (Box-Muller, both values used in turn).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    double u1 = uniform();
    while (u1 <= 0.0) u1 = uniform();
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(kTwoPi * u2);
    has_spare_ = true;
    return radius * std::cos(kTwoPi * u2);
  }
  double normal(double mean, double std_dev) { return mean + std_dev * normal(); }

  bool operator==(const Rng&) const = default;

  /// The stream's whole state, for stateHash: the engine and the Box-Muller spare.
  const std::mt19937_64& engine() const { return engine_; }
  double spare() const { return spare_; }
  bool hasSpare() const { return has_spare_; }

 private:
  std::mt19937_64 engine_;
  double spare_ = 0.0;
  bool has_spare_ = false;
};

}  // namespace asvsim
