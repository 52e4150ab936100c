#pragma once
// Fast normalizations: branch-free fitted approximations of the exact normalizations, for shaders
// in which n varies per pixel (the exact ones switch between a series and a closed form and loop).
//
//     rational lobes:  coef(n) ~ m / (P(x) + log(m) Q(x))     m = n + K, x = 1/m
//     Gaussian lobes:  coef(n) ~ m P(x)
//
// Citation: fits (tools/fit_fast_norm.py) of the exact normalizations of the modified Schlick paper
// (see docs/paper.md), Schlick 1994, "A Fast Alternative to Phong's Specular Model" and Ward 1992,
// "Measuring and Modeling Anisotropic Reflection" (docs/normalization.md, docs/fast_norm.md).
// GLSL twin: shaders/schlickbrdf/fast_norm.glsl
//
// Why these forms: for every rational lobe 1/coef is exactly alpha(n) log(w0) + beta(n) with
// rational alpha, beta (the energy integral produces one logarithm), so one log and two short
// polynomials reproduce it; the closed form itself is 0/0 at n = C. The Gaussian normalizations
// have no logarithm in their asymptotics (coef ~ (n + 2/3)/pi, (n + 8/3)/(4 pi)), so m P(x) does.
// Polynomials are in x = 1/(n + K), which lies in (0, 1/K] for every n > 0: Horner never
// overflows in float (a rational in n itself would reach n^5 = 1e50 at n = 1e10).
// Accuracy per operation (docs/fast_norm.md has the survey): the best rational in n (MATH.md's
// (5,4), 10 mul, 10 add, 2 div) reaches 3.4e-5 for modified_schlick but only 5e-4 for schlick,
// whose coef ~ n / (2 pi (ln n - 3/2)) needs the log; the forms below reach 2e-5..4e-5 with
// 6-7 mul, 7 add, 2 div and 1 log (rational lobes) or 5-7 mul+add and 1 div (Gaussians).
// Cost of the log: a native GPU instruction on the transcendental unit (log2 at 1/4 to 1/8 of the
// FMA rate, times ln 2), i.e. about the cost of the division 1/m. Vulkan allows
// it 3 ULP for m outside [0.5, 2], which holds here for n >= 1 (m >= 2.5).
//
// Parameters: n = specularity; clamped with clamp_specularity into [1e-6, 1e10] like the exact
// normalizations (NaN -> 1e-6), so every input gives a finite, positive value.
// Accuracy: max relative error vs the exact <model>_norm below 5e-5 on n in [1, 1e4] for every
// model (table below; tests/test_fast_norm.cpp checks each bound on 12001 points in double and
// float). Outside it the error is larger for n < 1 (reflect lobes: their exact 1/coef has an
// n ln n (modified Schlick) or n^2 ln n (Schlick) term near n = 0 that log(n + K) cannot follow)
// and smaller for n > 1e4 (P(0), Q(0) are the exact n -> infinity limits, so the
// relative error tends to 0 there):
//
//   model                  K    deg P,Q  mul add div log  [1, 1e4]            [1e-3, 1)  (1e4, 1e8]
//   modified_schlick       1.5  3, 3      7   7   2   1   3.3e-5 (3.08e-5)    0.23       1.1e-5
//   modified_schlick_half  8    3, 3      7   7   2   1   2.2e-5 (2.02e-5)    7.3e-4     1.1e-5
//   schlick                2.5  3, 2      6   7   2   1   4.1e-5 (3.82e-5)    5.3e-2     6.0e-6
//   schlick_half           9.5  3, 2      6   7   2   1   4.1e-5 (3.87e-5)    8.4e-4     1.4e-5
//   gaussian               3    4         5   5   1   0   4.5e-5 (4.25e-5)    2.7e-2     6.5e-7
//   gaussian_half          6    6         7   7   1   0   3.2e-5 (2.96e-5)    3.3e-4     1.5e-6
//
// Errors: the bounds tests/test_fast_norm.cpp checks (the larger of the double and the float
// maximum + 5%, rounded up), measured maximum in parentheses; ops exclude the clamp's two selects.
// In float the coefficients round to float and every operation rounds; the float result stays
// within one FLT_EPSILON times the condition number sum|terms| / |P + log(m) Q| (<= 20) of the
// double one (measured; the test allows 4).
// Constants: K puts the pole of x = 1/(n + K) at n = -K, outside the domain, and was chosen on a
// grid of 0.5 as the most accurate shift for the degree; P(0) and Q(0) are the exact limits named
// at each function; the other coefficients are the minimax fit of the relative error over a
// 12001-point log grid of [1, 1e4] (an LP), printed with 17 significant digits by
// `python3 tools/fit_fast_norm.py`.
// No f-suffixed literals: T(...) rounds decimal -> double -> T like glslang (common.hpp).

#include <cmath>

#include "common.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// The stated accuracy of a fast normalization against the exact <model>_norm: the relative-error
// bounds of the table above (the larger of the double and the float maximum + 5%, rounded up to
// two digits), which tests/test_fast_norm.cpp checks, and the condition number of the final sum
// P + log(m) Q (or P), max over [1e-6, 1e10] of sum |terms| / |result|, rounded up, which bounds
// how far float may be from double. model_traits<M>::fast_accuracy reads <model>_norm_fast_accuracy.
struct fast_norm_accuracy {
  double in_range;   // n in [1, 1e4]
  double below;      // n in [1e-3, 1)
  double above;      // n in (1e4, 1e8]
  double condition;
};

inline constexpr fast_norm_accuracy modified_schlick_norm_fast_accuracy{3.3e-5, 0.23, 1.1e-5, 19};
inline constexpr fast_norm_accuracy modified_schlick_half_norm_fast_accuracy{2.2e-5, 7.3e-4, 1.1e-5, 20};
inline constexpr fast_norm_accuracy schlick_norm_fast_accuracy{4.1e-5, 5.3e-2, 6.0e-6, 10};
inline constexpr fast_norm_accuracy schlick_half_norm_fast_accuracy{4.1e-5, 8.4e-4, 1.4e-5, 16};
inline constexpr fast_norm_accuracy gaussian_norm_fast_accuracy{4.5e-5, 2.7e-2, 6.5e-7, 7};
inline constexpr fast_norm_accuracy gaussian_half_norm_fast_accuracy{3.2e-5, 3.3e-4, 1.5e-6, 8};

// Fast `modified_schlick_norm`: m / (P(x) + log(m) Q(x)), m = n + 1.5.
// P(0) = 2.56 pi = 4 pi / c^2 and Q(0) = 0: 1/coef ~ 2 pi * 1.28 / n with no ln(n)/n term.
// Relative error <= 3.3e-5 on [1, 1e4] (measured 3.08e-5; extrema at n = 1 and 5.8).
template <class T>
SBRDF_FUNC T modified_schlick_norm_fast(T n) {
  check_floating<T>();
  T m = clamp_specularity(n) + T(1.5);
  T x = T(1) / m;
  T log_m = std::log(m);
  T p = -T(122.64457811885626);
  p = p * x + T(87.617432973844032);
  p = p * x + T(44.718725959581690);
  p = p * x + T(8.0424771931898711);
  T q = -T(83.536495183713669);
  q = q * x - T(95.287746348876226);
  q = q * x - T(19.804150264787680);
  q = q * x;  // Q(0) = 0
  return m / (p + log_m * q);
}

// Fast `modified_schlick_half_norm`: m / (P(x) + log(m) Q(x)), m = n + 8.
// P(0) = 10.24 pi = 16 pi / c^2 and Q(0) = 0: 1/coef ~ 8 pi (2 / c) / (c n).
// Relative error <= 2.2e-5 on [1, 1e4] (measured 2.02e-5 in float, 1.84e-5 in double).
template <class T>
SBRDF_FUNC T modified_schlick_half_norm_fast(T n) {
  check_floating<T>();
  T m = clamp_specularity(n) + T(8);
  T x = T(1) / m;
  T log_m = std::log(m);
  T p = -T(664.87324149723281);
  p = p * x + T(9431.1665323223951);
  p = p * x + T(848.24607619130416);
  p = p * x + T(32.169908772759484);
  T q = -T(14429.588622441530);
  q = q * x - T(4160.3081877112227);
  q = q * x - T(238.82750424594943);
  q = q * x;  // Q(0) = 0
  return m / (p + log_m * q);
}

// Fast `schlick_norm`: m / (P(x) + log(m) Q(x)), m = n + 2.5.
// P(0) = -3 pi and Q(0) = 2 pi: 1/coef ~ 2 pi (ln n - 3/2) / n.
// Relative error <= 4.1e-5 on [1, 1e4] (measured 3.82e-5, at n ~ 39).
template <class T>
SBRDF_FUNC T schlick_norm_fast(T n) {
  check_floating<T>();
  T m = clamp_specularity(n) + T(2.5);
  T x = T(1) / m;
  T log_m = std::log(m);
  T p = T(109.72133079511754);
  p = p * x - T(11.226690519863270);
  p = p * x - T(49.516859302116735);
  p = p * x - T(9.4247779607693793);
  T q = T(91.295621986104251);
  q = q * x + T(33.671740260967056);
  q = q * x + T(6.2831853071795862);
  return m / (p + log_m * q);
}

// Fast `schlick_half_norm`: m / (P(x) + log(m) Q(x)), m = n + 9.5.
// Q(0) = 8 pi and P(0) = 8 pi (ln(1 - 1/sqrt2) - 55/24 + 2 sqrt2 / 3): 1/coef ~ 8 pi (ln(n (1 - s0))
// + integral_{s0}^1 (P(s) - 1) / (1 - s) ds) / n with P(s) = 2 s^4 - s^2, s0 = 1/sqrt2.
// Relative error <= 4.1e-5 on [1, 1e4] (measured 3.87e-5, at n ~ 4.4).
template <class T>
SBRDF_FUNC T schlick_half_norm_fast(T n) {
  check_floating<T>();
  T m = clamp_specularity(n) + T(9.5);
  T x = T(1) / m;
  T log_m = std::log(m);
  T p = T(12019.537488997450);
  p = p * x - T(4051.8488253513942);
  p = p * x - T(1038.3463412531635);
  p = p * x - T(64.762168295238780);
  T q = T(3304.8156278107208);
  q = q * x + T(404.00357080976511);
  q = q * x + T(25.132741228718345);
  return m / (p + log_m * q);
}

// Fast `gaussian_norm`: m P(x), m = n + 3.
// P(0) = 1/pi: coef ~ (n + 2/3 + 8/(45 n)) / pi.
// Relative error <= 4.5e-5 on [1, 1e4] (measured 4.25e-5, at n ~ 53).
template <class T>
SBRDF_FUNC T gaussian_norm_fast(T n) {
  check_floating<T>();
  T m = clamp_specularity(n) + T(3);
  T x = T(1) / m;
  T p = T(3.9498652889953236);
  p = p * x - T(0.64763460281794583);
  p = p * x + T(0.12460310448394060);
  p = p * x - T(0.74441767028140338);
  p = p * x + T(0.31830988618379069);
  return m * p;
}

// Fast `gaussian_half_norm`: m P(x), m = n + 6.
// P(0) = 1/(4 pi): coef ~ (n + 8/3) / (4 pi).
// Relative error <= 3.2e-5 on [1, 1e4] (measured 2.96e-5, at n ~ 190).
template <class T>
SBRDF_FUNC T gaussian_half_norm_fast(T n) {
  check_floating<T>();
  T m = clamp_specularity(n) + T(6);
  T x = T(1) / m;
  T p = T(1604.7982533326328);
  p = p * x - T(804.55266029975235);
  p = p * x + T(129.90655331681123);
  p = p * x - T(5.1081119870798126);
  p = p * x + T(0.37282294098145868);
  p = p * x - T(0.26630254071623088);
  p = p * x + T(0.079577471545947673);
  return m * p;
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
