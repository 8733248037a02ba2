#pragma once

// Random draws with fixed algorithms. The standard library's distributions
// (std::uniform_real_distribution, std::normal_distribution, std::bernoulli_distribution) are
// implementation-defined, so the same seed would give other scenes and other sensor noise with
// another standard library; std::mt19937_64 itself is fully specified. Every random choice in
// the simulator draws through these functions from a generator passed in explicitly.
#include <Eigen/Core>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>

namespace oabench {

// Uniform in [0, 1): the generator's top 53 bits.
inline double UniformUnit(std::mt19937_64& rng) {
  return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

// Uniform in [lo, hi).
inline double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * UniformUnit(rng);
}

// True with probability p (p <= 0: never, p >= 1: always). One draw.
inline bool Bernoulli(std::mt19937_64& rng, double p) { return UniformUnit(rng) < p; }

// Normal with mean 0 and standard deviation `stddev`, by Box-Muller from two draws (the
// second value of the pair is not kept: every call consumes exactly two draws).
inline double Gaussian(std::mt19937_64& rng, double stddev) {
  const double u1 = 1.0 - UniformUnit(rng);  // in (0, 1]: log(u1) is finite
  const double u2 = UniformUnit(rng);
  return stddev * std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

// A vector of N draws, draw(i) giving component i, drawn last component first. The order in which
// a function's arguments are evaluated is unspecified (gcc: right to left, clang: left to right),
// so `Vector3d(d(rng), d(rng), d(rng))` would be another vector with another compiler; last first
// is the order the gcc builds used before, so their scenes and results stay as they were.
template <int N, class Draw>
Eigen::Matrix<double, N, 1> DrawLastFirst(Draw&& draw) {
  Eigen::Matrix<double, N, 1> v;
  for (int i = N - 1; i >= 0; --i) v[i] = draw(i);
  return v;
}

}  // namespace oabench
