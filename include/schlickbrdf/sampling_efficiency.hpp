#pragma once
// How well the library's importance sampling does (C++ only, no GLSL twin): the white-furnace
// estimator of the directional albedo with the samplers of sampling.hpp, its relative standard
// deviation per sample (the report's section "Sampling efficiency"; docs/sampling.md).

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>

#include <glm/vec3.hpp>

#include "models.hpp"
#include "sampling.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// Sampling efficiency (C++ only): the white-furnace estimator of the directional albedo,
// rho(theta_i) ~ mean of weight(L_k) over `samples` draws with coef = norm(m, n), N = (0, 0, 1),
// V = (sin theta_i, 0, cos theta_i).

namespace detail {

// SplitMix64 (Steele, Lea, Flood 2014, "Fast Splittable Pseudorandom Number Generators"): a
// fixed, portable sequence for a seed, so efficiency numbers reproduce on every platform.
struct splitmix64 {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9e3779b97f4a7c15ull);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
};

}  // namespace detail

template <class T>
struct sampling_efficiency_result {
  T relative_std;      // standard deviation of one sample's weight / mean: the report's number
  T mean;              // the estimate of rho(theta_i)
  T standard_error;    // of the mean: std / sqrt(samples)
  T invalid_fraction;  // share of samples with valid == false (weight 0)
  std::size_t samples;
};

// Relative standard deviation per sample of the white-furnace estimator of model m at specularity
// n and incidence theta_i (radians, [0, pi/2)); deterministic for a seed. samples >= 2.
// A relative_std of s means s^2 / samples relative variance of the mean: samples for a 1%
// estimate = (100 s)^2. Infinite when the estimate is 0 (theta_i at or past the horizon).
template <class T>
sampling_efficiency_result<T> sampling_efficiency(model m, T n, T theta_i, std::size_t samples, std::uint64_t seed) {
  check_floating<T>();
  const glm::vec<3, T> N(T(0), T(0), T(1));
  const glm::vec<3, T> V(std::sin(theta_i), T(0), std::cos(theta_i));
  const T coef = norm(m, n);
  detail::splitmix64 rng{seed};
  // Welford's running mean and sum of squared deviations, in double or wider.
  using acc = decltype(T(0) + 0.0);
  acc mean = 0, m2 = 0;
  std::size_t invalid = 0;
  visit_model(m, [&](auto tag) {
    constexpr model M = decltype(tag)::value;
    for (std::size_t i = 0; i < samples; ++i) {
      T xi1 = static_cast<T>(rng.uniform());
      T xi2 = static_cast<T>(rng.uniform());
      sample_result<T> s = sample<M>(N, V, n, coef, xi1, xi2);
      if (!s.valid) ++invalid;
      acc d = acc(s.weight) - mean;
      mean += d / acc(i + 1);
      m2 += d * (acc(s.weight) - mean);
    }
  });
  const acc count = acc(samples);
  const acc var = samples > 1 ? m2 / (count - 1) : acc(0);
  const acc sd = std::sqrt(var);
  const acc rel = mean > 0 ? sd / mean : detail::infinity_v<acc>;
  return {T(rel), T(mean), T(sd / std::sqrt(count)), T(acc(invalid) / count), samples};
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
