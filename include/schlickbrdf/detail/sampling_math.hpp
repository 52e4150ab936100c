#pragma once
// The arithmetic the lobes' importance samplers share (each lobe's own draw of the lobe cosine and
// its density live in the lobe's header, <lobe>_sample_lobe and <lobe>_lobe_pdf): the series that
// replace the cancelling exp(x) - 1 and ln(1 + x), the linear second-stage warp of the rational
// lobes and their two closed-form proposals, and the result type lobe_sample.
// GLSL twin: shaders/schlickbrdf/sampling_math.glsl. How a sample is made: sampling.hpp; choices
// and measurements: docs/sampling.md.
//
// Float accuracy and the GLSL twin: every transcendental the twin calls appears here in the same
// place; exp(x) - 1 and ln(p / q) near their zeros are series in + - * / only (the driver's exp and
// log are least accurate there, docs/gpu-precision.md). Build the C++ with -ffp-contract=off to
// compare with the GLSL `precise` code.

#include <cmath>
#include <limits>

#include "../common.hpp"

#include "fp_push.hpp"

namespace schlickbrdf {

// One draw of the lobe cosine.
template <class T>
struct lobe_sample {
  T cos_theta;  // u, the lobe cosine (R.L or N.H), in [0, 1]
  T sin_theta;  // sqrt(1 - u^2), from an accurate 1 - u
  T density;    // p(u), the density of u per du on [0, 1]
  T ratio;      // lobe(u, n) / p(u)
};

namespace detail {

// The series below are used for |argument| < 1/2: there exp(x) - 1 and ln(1 + x) lose up to all
// their digits to cancellation, while the series converge at least like 2^-k (exprel) and 4^-k
// (atanh). Each sums a fixed number of terms, the first whose remainder at |argument| = 1/2 is
// below eps/8 of the sum: exprel 0.5^k / (k+1)! < eps/8 needs k < 9 in float, 16 in double, 18 in
// long double; atanh 0.25^k / (2k+1) < eps/8 needs k < 12, 26, 32. A fixed count (no early exit)
// gives the GPU a loop without divergence and both twins the same operations for every input.
// Outside, exp(x) - 1 loses at most a factor 1 / (1 - e^-1/2) = 2.5 of relative accuracy and
// log(p/q) has |result| >= ln 3.
template <class T>
inline constexpr T sampling_series_limit = T(0.5);
SBRDF_FUNC constexpr int exprel_terms(int digits) { return digits <= 24 ? 9 : digits <= 53 ? 16 : 18; }
SBRDF_FUNC constexpr int atanh_series_terms(int digits) { return digits <= 24 ? 12 : digits <= 53 ? 26 : 32; }

// exprel(x) = (exp(x) - 1) / x, 1 at x = 0: the Taylor series sum_k x^k / (k+1)! for |x| < 1/2,
// (exp(x) - 1) / x elsewhere. Finite for every x below ln(FLT_MAX) = 88.7.
template <class T>
SBRDF_FUNC T exprel(T x) {
  check_floating<T>();
  T ax = x < T(0) ? -x : x;
  if (ax < sampling_series_limit<T>) {
    T term = T(1);
    T sum = T(1);
    for (int k = 1; k < exprel_terms(std::numeric_limits<T>::digits); ++k) {
      term = term * x / T(k + 1);
      sum = sum + term;
    }
    return sum;
  }
  return (std::exp(x) - T(1)) / x;
}

// atanh(z) / z = sum_k z^(2k) / (2k + 1) for |z| < 1/2 (the series only; log_ratio() switches).
template <class T>
SBRDF_FUNC T atanh_series(T z) {
  check_floating<T>();
  T z2 = z * z;
  T power = T(1);
  T sum = T(1);
  for (int k = 1; k < atanh_series_terms(std::numeric_limits<T>::digits); ++k) {
    power = power * z2;
    T term = power / T(2 * k + 1);
    sum = sum + term;
  }
  return sum;
}

// ln(p / q) for p, q > 0, accurate also when p / q is near 1: with z = (p - q) / (p + q),
// ln(p / q) = 2 atanh(z) = 2 z atanh_series(z) for |z| < 1/2 (p / q in (1/3, 3)), else log(p / q).
template <class T>
SBRDF_FUNC T log_ratio(T p, T q) {
  check_floating<T>();
  T z = (p - q) / (p + q);
  T az = z < T(0) ? -z : z;
  if (az < sampling_series_limit<T>) return T(2) * z * atanh_series(z);
  return std::log(p / q);
}

// A draw of a variable on [0, 1] with its complement kept separately (no cancellation near 1).
template <class T>
struct unit_draw {
  T v;
  T omv;  // 1 - v
};

// The second stage of the rational lobes: v on [0, 1] with the linear density
// lambda + 2 (1 - lambda) v (lambda in [0, 1]: 1 uniform, 0 the density 2v). Its CDF
// (1 - lambda) v^2 + lambda v = x gives v = 2x / (lambda + sqrt(lambda^2 + 4 (1 - lambda) x)) (the
// root without cancellation) and 1 - v = (1 - x) / ((1 - lambda)(1 + v) + lambda), whose
// denominator is >= 1. The 0/0 at lambda = x = 0 is selected to v = 0; v is held at 1, which the
// quotient exceeded by one rounding at x = 1 (float, 1 + 2^-23 for modified Schlick at n < c,
// where v is the lobe cosine itself; the fuzzer).
template <class T>
SBRDF_FUNC unit_draw<T> linear_warp(T x, T lambda) {
  T oml = T(1) - lambda;
  T den = lambda + std::sqrt(lambda * lambda + T(4) * oml * x);
  T v = den > T(0) ? T(2) * x / den : T(0);
  v = v < T(1) ? v : T(1);
  T omv = (T(1) - x) / (oml * (T(1) + v) + lambda);
  return {v, omv};
}

// Density of linear_warp's v.
template <class T>
SBRDF_FUNC T linear_warp_density(T v, T lambda) {
  return lambda + T(2) * (T(1) - lambda) * v;
}

// A draw of u from q(u) = k / w (inverse_linear) or k / w^2 (inverse_square) on [0, 1],
// w = n (1 - u) + C u, with 1 - u kept separately.
template <class T>
struct proposal_draw {
  T u;
  T omu;  // 1 - u
  T w;    // n (1 - u) + C u
  T k;    // the density's constant: q(u) = k / w or k / w^2
};

// q(u) = n C / w^2 on [0, 1]: CDF Q(u) = C u / w, so for v = Q(u): u = v n / (C (1 - v) + v n) and
// 1 - u = C (1 - v) / (C (1 - v) + v n); both terms of the denominator are >= 0 (no cancellation,
// never 0 for n > 0, C > 0). docs/sampling.md; Schlick 1994's sampling formula.
template <class T>
SBRDF_FUNC proposal_draw<T> inverse_square_draw(T v, T omv, T n, T C) {
  T d = C * omv + v * n;
  T u = v * n / d;
  T omu = C * omv / d;
  T w = n * omu + C * u;
  return {u, omu, w, n * C};
}

// q(u) = k / w on [0, 1], k = (C - n) / l, l = ln(C / n) (given, != 0): CDF Q(u) = ln(w / n) / l,
// so for v = Q(u): u = (exp(v l) - 1) / (exp(l) - 1) = v exprel(v l) / exprel(l) and
// 1 - u = (1 - v) exp(v l) exprel((1 - v) l) / exprel(l), exp(v l) = 1 + v l exprel(v l).
// Where 1 - u < 1/2, u is taken as 1 - (1 - u) (as accurate, and <= 1 exactly): the quotient
// came out one rounding above 1 (u = 1 + 2^-23 for schlick in float at n ~ 1e9, the fuzzer).
// exp(v l) is std::exp where v l < -1/2: there 1 + v l exprel(v l) cancels (l = ln(1/n) is -23 at
// n = 1e10, exp(v l) down to 1e-10 against the 1), which lost every digit of 1 - u, and where the
// compiler fused v l exprel(v l) + 1 into an FMA (-march=native) it came out negative: u > 1 and a
// negative density (the contract fuzzer at -O3 -march=native, schlick in float at n ~ 1e9 to 1e12).
template <class T>
SBRDF_FUNC proposal_draw<T> inverse_linear_draw(T v, T omv, T n, T C, T l) {
  T e1 = exprel(l);
  T vl = v * l;
  T ev = exprel(vl);
  T eo = exprel(omv * l);
  T evl = vl < -sampling_series_limit<T> ? std::exp(vl) : T(1) + vl * ev;
  T omu = omv * evl * eo / e1;
  T u = omu < T(0.5) ? T(1) - omu : v * ev / e1;
  T w = n * omu + C * u;
  T k = (C - n) / l;
  return {u, omu, w, k};
}

// The draws that end here give u in [0, 1] by construction: linear_warp's v held at 1,
// inverse_square_draw's v n / d with d >= v n, inverse_linear_draw's 1 - (1 - u) for u > 1/2,
// cosine_power's exp(t) <= 1 and 1 - (1 - u). (A clamp here instead costs the parity suite's interval model a decision at u = 1
// for every narrow lobe, more than its path limit allows.)
template <class T>
SBRDF_FUNC lobe_sample<T> finish_lobe_sample(T u, T omu, T density, T ratio) {
  T s = std::sqrt(omu * (T(1) + u));
  // A -ffast-math build may form omu (1 + u) in another order and exceed 1 by a rounding (GCC and
  // Clang did, at u ~ 1e-5 in float): held at 1 there. Only under the bit guards, so the IEEE
  // build keeps the twins' operations.
  if constexpr (bit_guards) s = s < T(1) ? s : T(1);
  return {u, s, density, ratio};
}

}  // namespace detail
}  // namespace schlickbrdf

#include "fp_pop.hpp"
