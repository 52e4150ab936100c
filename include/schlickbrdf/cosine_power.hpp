#pragma once
// Cosine-power lobe: Phong (around the mirror direction) and Blinn-Phong (around the normal, in
// the half vector).
//
//     lobe(u, n) = u^n
//     phong:       u = R.V, coef = (n + 2) / (2 pi)                         (exact)
//     blinn_phong: u = N.H, coef = (n + 2)(n + 4) / (8 pi (2^(-n/2) + n))   (exact)
//                  common alternative (n + 8) / (8 pi) ("blinn8"), above the exact factor for
//                  every n > 0 (+7.5% near n = 8.8), so it does not conserve energy.
//
// Citations: Phong 1975, "Illumination for Computer Generated Pictures"; Blinn 1977, "Models of
// Light Reflection for Computer Synthesized Pictures"; normalizations: Lewis 1994, "Making
// Shaders More Physically Plausible" (Phong), Giesen 2009, "The Blinn-Phong Normalization
// Zoo" (exact Blinn-Phong), Akenine-Moller, Haines, Hoffman 2008, "Real-Time Rendering" (blinn8).
// GLSL twin: shaders/schlickbrdf/cosine_power.glsl
//
// Parameters: u in [0, 1]; n >= 0 (n = 0 is Lambert's lobe), stated accuracy on [1e-3, 1e8].
// Edges: u <= 0 (or NaN) gives 0 (also for n = 0, where pow(0, 0) would be 1); u > 1 is
// treated as 1; n < 0 or NaN behaves like n = 0. n -> infinity: a delta at u = 1 (n = +infinity:
// 1 at u = 1, 0 below).

#include <cmath>

#include "common.hpp"
#include "detail/sampling_math.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

template <class T>
SBRDF_FUNC T cosine_power_lobe(T u, T n) {
  check_floating<T>();
  T uc = saturate(u);
  T value = std::pow(uc, lobe_specularity(n));
  return uc > T(0) ? value : T(0);
}

// Exact normalization of `phong`: E = 2 pi / (n + 2).
template <class T>
SBRDF_FUNC T phong_norm(T n) {
  check_floating<T>();
  return (clamp_specularity(n) + T(2)) / (T(2) * pi_v<T>);
}

// Exact normalization of `blinn_phong`: E = 8 pi (n + 2^(-n/2)) / ((n + 2)(n + 4)).
template <class T>
SBRDF_FUNC T blinn_phong_norm(T n) {
  check_floating<T>();
  T nc = clamp_specularity(n);
  return (nc + T(2)) * (nc + T(4)) / (T(8) * pi_v<T> * (std::exp2(-T(0.5) * nc) + nc));
}

// The common Blinn-Phong normalization (n + 8) / (8 pi); kept for comparison only.
template <class T>
SBRDF_FUNC T blinn_phong_norm_blinn8(T n) {
  check_floating<T>();
  return (clamp_specularity(n) + T(8)) / (T(8) * pi_v<T>);
}

// Importance sampling of the lobe cosine (sampling.hpp says how a sample is made): draw u from xi
// and the density of u per du on [0, 1] (0 for u <= 0, u > 1 read as 1).
// cosine_power lobe u^n: u = x^(1/(n+1)), p = (n + 1) u^n = (n + 1) x / u, lobe / p = 1 / (n + 1).
// With t = ln(x) / (n + 1) <= 0: 1 - u = -t exprel(t), u = 1 - (1 - u) for t >= -1/2 and exp(t)
// below (where u <= 0.61 and 1 - u would cancel). x is floored at the smallest normal number so
// that ln(x) is finite (x = 0 would give u = 0, a point of zero lobe).
template <class T>
SBRDF_FUNC lobe_sample<T> cosine_power_sample_lobe(T xi, T n) {
  check_floating<T>();
  T x = saturate(xi);
  const T lo = detail::min_v<T>;
  x = x > lo ? x : lo;
  T np1 = clamp_specularity(n) + T(1);
  T t = detail::log_ratio(x, T(1)) / np1;
  T omu = -t * detail::exprel(t);
  T u = t < -detail::sampling_series_limit<T> ? std::exp(t) : T(1) - omu;
  T density = np1 * x / u;
  T ratio = T(1) / np1;
  return detail::finish_lobe_sample(u, omu, density, ratio);
}

template <class T>
SBRDF_FUNC T cosine_power_lobe_pdf(T u, T n) {
  check_floating<T>();
  T nc = clamp_specularity(n);
  return (nc + T(1)) * cosine_power_lobe(u, nc);
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
