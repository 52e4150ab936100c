#pragma once
// Inputs of the GLSL parity suite: stratified grids (every stratum gets one seeded, jittered
// point) plus the edge cases named in docs/parity.md. Everything is built from mt19937's raw
// output (fully specified by the standard, unlike the distributions), so every standard library
// produces the same inputs. All values are finite floats.

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <random>
#include <vector>

namespace schlickbrdf::parity {

// Uniform in [0, 1) from 24 raw bits.
inline double unit_random(std::mt19937& gen) { return double(gen() >> 8) * 0x1p-24; }

inline float float_from_bits(std::uint32_t b) {
  float f;
  std::memcpy(&f, &b, sizeof f);
  return f;
}

// k consecutive floats on each side of x (x included).
inline void add_float_neighbours(std::vector<float>& v, float x, int k) {
  float lo = x, hi = x;
  v.push_back(x);
  for (int i = 0; i < k; ++i) {
    lo = std::nextafter(lo, -FLT_MAX);
    hi = std::nextafter(hi, FLT_MAX);
    v.push_back(lo);
    v.push_back(hi);
  }
}

// count points, one per stratum of [a, b) (linear), jittered.
inline void add_linear_strata(std::vector<float>& v, double a, double b, int count, std::mt19937& gen) {
  for (int i = 0; i < count; ++i) v.push_back(float(a + (b - a) * (i + unit_random(gen)) / count));
}

// count points, one per stratum of [log10 a, log10 b) (logarithmic), jittered.
inline void add_log_strata(std::vector<float>& v, double a, double b, int count, std::mt19937& gen) {
  const double la = std::log10(a), lb = std::log10(b);
  for (int i = 0; i < count; ++i) v.push_back(float(std::pow(10.0, la + (lb - la) * (i + unit_random(gen)) / count)));
}

// Lobe-cosine edge cases: 0, tiny, subnormal, just below 1, 1, slightly above 1, negative.
inline std::vector<float> cosine_edges() {
  const float below1 = std::nextafter(1.0f, 0.0f);
  return {0.0f,         -0.0f,        1e-30f,           1e-20f,          1e-10f,         1e-7f,
          FLT_MIN,      1e-40f,       FLT_TRUE_MIN,     0x1p-140f,       0.5f,           0.70710677f,
          0.70710683f,  0.9f,         0.99f,            0.999f,          1.0f - 1e-5f,   1.0f - 1e-6f,
          below1,       std::nextafter(below1, 0.0f), 1.0f, std::nextafter(1.0f, 2.0f), 1.0f + 1e-6f,
          1.0001f,      1.5f,         2.0f,             -1e-30f,         -1e-7f,         -FLT_TRUE_MIN,
          -0.5f,        -1.0f,        -2.0f};
}

// Specularity edge cases: the stated domain ends, near 1 and 1.25, the clamp ends and beyond,
// the series / closed-form switch points of the rational moments (|z| = 1/2 at n = C/3 and 3C
// for s0 = 0, n = 7.828 C for s0 = 1/sqrt 2) and the Gaussian series thresholds 16 and 64.
inline std::vector<float> specularity_edges() {
  return {1e-3f,   1.0f,     1.0f - 1e-4f, 1.0f + 1e-4f, 1.0f - 1e-7f, 1.0f + 1e-7f, 1.25f, 1.25f - 1e-4f,
          1.25f + 1e-4f, 1.25f - 1e-7f, 1.25f + 1e-7f, 1e6f, 1e8f, 1e-6f, 1e10f,
          std::nextafter(1e-6f, 0.0f), std::nextafter(1e10f, FLT_MAX), 1e-7f, 1e11f, 0.0f, -1.0f, 1e-30f,
          1.25f / 3.0f, 3.75f, 1.0f / 3.0f, 3.0f, 9.7855339f, 7.8284271f, 16.0f, std::nextafter(16.0f, 0.0f),
          64.0f, std::nextafter(64.0f, 0.0f), 2.0f, 8.8f, 10.0f, 100.0f, 1000.0f, 1e4f, 1e5f, 1e7f, 1e9f};
}

// Special points of n around which every float of a neighbourhood is taken.
inline std::vector<float> specularity_special_points() {
  return {1.0f, 1.25f, 1.25f / 3.0f, 3.75f, 1.0f / 3.0f, 3.0f, 9.7855339f, 7.8284271f, 16.0f, 64.0f, 1e-6f, 1e10f};
}

// 1-D list of specularities: edges, float neighbourhoods of the special points, then
// logarithmic strata over [1e-7, 1e11] up to `total`.
inline std::vector<float> specularity_list(std::size_t total, int neighbours, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::vector<float> v = specularity_edges();
  for (float p : specularity_special_points()) add_float_neighbours(v, p, neighbours);
  if (v.size() < total) add_log_strata(v, 1e-7, 1e11, int(total - v.size()), gen);
  v.resize(total);
  return v;
}

// 1-D list of lobe cosines for the (u, n) grid: edges, then linear strata over [0, 1], strata
// of 1 - u over [1e-8, 1] and of u over [1e-12, 1] (logarithmic), up to `total`.
inline std::vector<float> cosine_list(std::size_t total, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::vector<float> v = cosine_edges();
  const int rest = int(total - v.size());
  add_linear_strata(v, 0.0, 1.0, rest / 3, gen);
  std::vector<float> t;
  add_log_strata(t, 1e-8, 1.0, rest / 3, gen);
  for (float x : t) v.push_back(float(1.0 - double(x)));
  add_log_strata(v, 1e-12, 1.0, int(total - v.size()), gen);
  v.resize(total);
  return v;
}

// 1-D list of arguments of the scalar helpers (saturate, acos_poly, ...): edges, every float
// near 0, +-1 and +-FLT_MIN, linear strata over [-1.1, 1.1] and logarithmic magnitudes over
// [2^-149, 2^60] of both signs.
inline std::vector<float> scalar_list(std::size_t total, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::vector<float> v = cosine_edges();
  for (float x : {0.0f, 1.0f, -1.0f, FLT_MIN, -FLT_MIN, 0.5f, -0.5f}) add_float_neighbours(v, x, 1000);
  for (float x : {FLT_MAX, -FLT_MAX, 1e30f, -1e30f, 1e10f, 1e-6f}) v.push_back(x);
  const std::size_t rest = total - v.size();
  add_linear_strata(v, -1.1, 1.1, int(rest / 2), gen);
  std::vector<float> m;
  add_log_strata(m, 0x1p-149, 0x1p60, int(total - v.size()), gen);
  for (std::size_t i = 0; i < m.size(); ++i) v.push_back(i % 2 ? -m[i] : m[i]);
  v.resize(total);
  return v;
}

struct cosine_triple {
  float NoL, NoV, LoV;
};

// Cosine triples (N.L, N.V, L.V): physical configurations from stratified directions (cosines
// computed in double from unit vectors), the mirror and retro-reflection peaks (R.V = 1, N.H = 1),
// L = -V, grazing and below-horizon cosines (0, tiny, subnormal, negative), and inconsistent
// triples such as unnormalized vectors give.
inline std::vector<cosine_triple> cosine_triples(std::size_t total, std::uint32_t seed) {
  std::mt19937 gen(seed);
  std::vector<cosine_triple> v;
  const double pi = 3.14159265358979323846;
  auto physical = [](double cl, double cv, double dphi) {
    const double sl = std::sqrt(std::fmax(0.0, 1 - cl * cl)), sv = std::sqrt(std::fmax(0.0, 1 - cv * cv));
    return cosine_triple{float(cl), float(cv), float(sl * sv * std::cos(dphi) + cl * cv)};
  };
  const std::vector<float> grazing = {0.0f, -0.0f, 1e-30f, FLT_MIN, 1e-40f, FLT_TRUE_MIN, 1e-7f, -1e-7f, -1e-30f, -0.3f};
  // Edges: grazing / below horizon in either cosine, both, against a few partners.
  for (float g : grazing)
    for (float c : {0.5f, 1.0f, 1e-3f}) {
      v.push_back({g, c, 0.0f});
      v.push_back({c, g, 0.0f});
      v.push_back({g, c, -c});
      v.push_back({g, g, 1.0f});
      v.push_back({g, c, std::nextafter(1.0f, 0.0f)});
    }
  // Mirror (R.V = 1: dphi = pi, equal angles), coincident L = V (N.H = 1 at normal incidence),
  // and L = -V (|L + V| = 0).
  for (double c : {1.0, 0.999999, 0.9, 0.5, 0.1, 1e-3, 1e-6}) {
    v.push_back(physical(c, c, pi));
    v.push_back(physical(c, c, 0.0));
    v.push_back({float(c), float(-c), -1.0f});
    v.push_back({float(c), float(c), 1.0f});
  }
  // Inconsistent triples (unnormalized vectors, rounding): 10% of the budget.
  const std::size_t random_count = total / 10;
  for (std::size_t i = 0; i < random_count; ++i)
    v.push_back({float(2.4 * unit_random(gen) - 1.2), float(2.4 * unit_random(gen) - 1.2),
                 float(2.4 * unit_random(gen) - 1.2)});
  // Stratified physical directions: cos(theta_l), cos(theta_v) over [-0.1, 1], dphi over [0, pi],
  // with a quarter of the budget concentrated near the peak (dphi near pi, equal angles).
  // (A total below the edge configurations, the smoke size's 128, keeps edges only: no underflow.)
  const std::size_t peak = v.size() < total ? (total - v.size()) / 4 : 0;
  for (std::size_t i = 0; i < peak; ++i) {
    const double c = 1.0 - std::pow(10.0, -6.0 * unit_random(gen));
    const double d = std::pow(10.0, -4.0 * unit_random(gen) - 1.0);
    v.push_back(physical(c, std::fmin(1.0, c + d * (unit_random(gen) - 0.5)), pi - d * unit_random(gen)));
  }
  const std::size_t rest = v.size() < total ? total - v.size() : 0;
  const int side = int(std::cbrt(double(rest))) + 1;
  for (int a = 0; a < side && v.size() < total; ++a)
    for (int b = 0; b < side && v.size() < total; ++b)
      for (int c = 0; c < side && v.size() < total; ++c) {
        const double cl = -0.1 + 1.1 * (a + unit_random(gen)) / side;
        const double cv = -0.1 + 1.1 * (b + unit_random(gen)) / side;
        v.push_back(physical(cl, cv, pi * (c + unit_random(gen)) / side));
      }
  while (v.size() < total) v.push_back(physical(unit_random(gen), unit_random(gen), pi * unit_random(gen)));
  v.resize(total);
  return v;
}

// Normalization coefficients that multiply a lobe: 1, small and large values, 0.
inline float coefficient_for(std::size_t i) {
  static const float coefs[] = {1.0f, 0.31830987f, 2.5f, 0.0123f, 47.0f, 1e-3f, 1234.5f, 0.0f, 3.3e5f, 0.77f, 6.1f};
  return coefs[i % (sizeof coefs / sizeof coefs[0])];
}

}  // namespace schlickbrdf::parity
