#pragma once
/// \file
/// Portable random variates: std::mt19937_64 as the engine, our own distribution code (the
/// standard distributions differ between library implementations), so that a seed gives
/// bit-identical results everywhere.

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace gouge::stats {

/// The engine used throughout gouge::stats.
using Rng = std::mt19937_64;

/// SplitMix64 finaliser: a bijective 64-bit mix, used to derive independent seeds.
[[nodiscard]] constexpr std::uint64_t mix64(std::uint64_t z) noexcept {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30U)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27U)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31U);
}

/// An engine for stream `index` of a run seeded with `seed` (e.g. one bootstrap set), so that
/// work split over threads gives the same numbers whatever the thread count.
[[nodiscard]] inline Rng stream_rng(std::uint64_t seed, std::uint64_t index) {
  return Rng(mix64(mix64(seed) ^ mix64(index + 0x632be59bd9b4e019ULL)));
}

/// Uniform double in [0, 1) from the top 53 bits of one draw.
[[nodiscard]] inline double uniform01(Rng& rng) {
  return static_cast<double>(rng() >> 11U) * 0x1.0p-53;
}

/// Uniform double in (0, 1]: safe to take the logarithm of.
[[nodiscard]] inline double uniform_pos(Rng& rng) {
  return (static_cast<double>(rng() >> 11U) + 1.0) * 0x1.0p-53;
}

/// Uniform integer in [0, n) without modulo bias (draws at or above the largest multiple of n
/// below 2^64 are rejected); n > 0.
[[nodiscard]] inline std::uint64_t uniform_index(Rng& rng, std::uint64_t n) {
  const std::uint64_t excess = (0 - n) % n;  // 2^64 mod n
  for (;;) {
    const std::uint64_t r = rng();
    if (r <= ~excess) return r % n;  // r < 2^64 - excess
  }
}

/// Exponential variate with the given rate (> 0), by inversion.
[[nodiscard]] inline double exponential(Rng& rng, double rate) { return -std::log(uniform_pos(rng)) / rate; }

/// Standard normal variate (Box-Muller, cosine branch; two uniforms per call, no hidden state).
[[nodiscard]] inline double normal(Rng& rng) {
  const double r = std::sqrt(-2.0 * std::log(uniform_pos(rng)));
  return r * std::cos(2.0 * std::numbers::pi * uniform01(rng));
}

/// Continuous power law p(x) ∝ x^-alpha on [xmin, ∞) (alpha > 1), by inversion.
[[nodiscard]] inline double pareto(Rng& rng, double xmin, double alpha) {
  return xmin * std::pow(uniform_pos(rng), -1.0 / (alpha - 1.0));
}

}  // namespace gouge::stats
