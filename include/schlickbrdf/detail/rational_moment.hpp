#pragma once
// The one integral behind every closed-form normalization of the rational lobes:
//
//     I = integral_{s0}^{1} P(s) / w(s)^k ds,   w(s) = n (1 - s) + C s,   k = 1 or 2,
//
// with P a polynomial of degree D (coefficients p[0..D], p[i] multiplies s^i). The modified
// Schlick lobe has C = 1.25, k = 2; Schlick's has C = 1, k = 1; s0 = 0 for the reflection
// parametrization and 1/sqrt(2) for the half-vector one (docs/normalization.md derives the P).
// GLSL twin: shaders/schlickbrdf/common.glsl, sbrdf_rational_moment(p, D, n, C, k, s0) (GLSL has
// no templates: D is an argument there and p a float[5]).
//
// Two evaluations, chosen by z = (w(1) - w(s0)) / (w(1) + w(s0)) = (C - n)(1 - s0) / (w0 + C):
//  * |z| < 1/2: a power series in z. With s = sm + hs v (v in [-1, 1]) w = m (1 + z v), so
//        I = hs m^-k sum_j c_j (-z)^j sum_i r_i M(i + j),  M(q) = 2/(q+1) for even q, else 0,
//    where r_i are the coefficients of P(sm + hs v) in v and c_j = j + 1 (k = 2) or 1 (k = 1).
//    Terms fall like |z|^j: 57 terms reach double rounding at |z| = 1/2, 24 reach float's.
//    This branch covers the removable singularity n = C (z = 0), where the closed form is 0/0.
//  * |z| >= 1/2: the closed form. Expanding P around the pole ss = -n/(C - n) of 1/w
//    (Taylor coefficients e_q by repeated synthetic division, no cancellation) and writing
//    x = s - ss = w / (C - n):
//        I = (C - n)^-k sum_q e_q X_q,  X_q = log(w1/w0) if q = k - 1,
//                                        else (x1^(q-k+1) - x0^(q-k+1)) / (q-k+1).
//    Working in x rather than w keeps every power O(1) or a plain reciprocal, so nothing
//    overflows for n up to 1e10 in float.
// Measured against mpmath (40 digits) over n in [1e-3, 1e8] in double: at most 1.3e-15
// relative for all four normalizations (tools/prototype numbers are in docs/normalization.md);
// the threshold 1/2 was chosen from 0.3..0.7 as the one where both branches stay below 1.5e-15.

#include <cstddef>
#include <cmath>
#include <limits>

#include "../common.hpp"

#include "fp_push.hpp"

namespace schlickbrdf {
namespace detail {

// |z| below this uses the series (see the file comment for why 1/2).
template <class T>
inline constexpr T rational_moment_series_limit = T(0.5);

// Upper bound on series terms: at |z| < 1/2, double needs 57, long double 67; 200 leaves room.
inline constexpr int rational_moment_max_terms = 200;

template <class T>
SBRDF_FUNC T integer_power(T x, int e) {
  T r = T(1);
  for (int i = 0; i < e; ++i) r *= x;
  return r;
}

template <class T, int D>
SBRDF_FUNC T rational_moment(const T (&p)[std::size_t(D) + 1], T n, T C, int k, T s0) {
  check_floating<T>();
  const T w0 = n * (T(1) - s0) + C * s0;  // same stable form as the lobe (docs/normalization.md, section 7)
  const T w1 = C;
  const T z = (C - n) * (T(1) - s0) / (w0 + w1);

  if (std::abs(z) < rational_moment_series_limit<T>) {
    const T sm = T(0.5) * (T(1) + s0);
    const T hs = T(0.5) * (T(1) - s0);
    const T m = T(0.5) * (w0 + w1);
    // r_i: coefficients of R(v) = P(sm + hs v) = sum_j p_j (sm + hs v)^j.
    T r[std::size_t(D) + 1];  // size_t bounds: no sign conversion under -Wsign-conversion
    T rmax = T(0);
    T hs_i = T(1);
    for (int i = 0; i <= D; ++i) {
      T acc = T(0);
      T binom = T(1);  // binom(j, i), starting at j = i
      T sm_pow = T(1);  // sm^(j - i)
      for (int j = i; j <= D; ++j) {
        acc += p[j] * binom * sm_pow;
        binom = binom * T(j + 1) / T(j + 1 - i);
        sm_pow *= sm;
      }
      r[i] = acc * hs_i;
      hs_i *= hs;
      T ar = std::abs(r[i]);
      rmax = ar > rmax ? ar : rmax;
    }
    T total = T(0);
    T zj = T(1);  // (-z)^j
    const T stop = detail::epsilon_v<T> / T(8);
    for (int j = 0; j < rational_moment_max_terms; ++j) {
      T inner = T(0);
      for (int i = 0; i <= D; ++i) {
        int q = i + j;
        if (q % 2 == 0) inner += r[i] * (T(2) / T(q + 1));
      }
      T cj = k == 2 ? T(j + 1) : T(1);
      total += cj * zj * inner;
      // Remaining terms are bounded by a geometric tail of ratio |z| < 1/2, i.e. at most about
      // twice the next one; stop once that is below eps/8 of the sum.
      if (j > D && std::abs(cj * zj) * rmax < stop * std::abs(total)) break;
      zj *= -z;
    }
    T mk = k == 2 ? m * m : m;
    return hs * total / mk;
  }

  const T b = C - n;
  const T ss = -n / b;
  // e_q: Taylor coefficients of P about ss, by repeated synthetic division.
  T a[std::size_t(D) + 1];
  for (int i = 0; i <= D; ++i) a[i] = p[i];
  T e[std::size_t(D) + 1];
  for (int q = 0; q <= D; ++q) {
    int top = D - q;
    T acc = a[top];
    for (int i = top - 1; i >= 0; --i) {
      T next = a[i] + acc * ss;
      a[i + 1] = acc;  // quotient coefficient of s^i stored one place up
      acc = next;
    }
    e[q] = acc;
    for (int i = 0; i < top; ++i) a[i] = a[i + 1];
  }
  const T x0 = w0 / b;
  const T x1 = w1 / b;
  T total = T(0);
  for (int q = 0; q <= D; ++q) {
    int ex = q - k + 1;
    T X;
    if (ex == 0) {
      X = std::log(w1 / w0);
    } else if (ex < 0) {
      X = (integer_power(T(1) / x1, -ex) - integer_power(T(1) / x0, -ex)) / T(ex);
    } else {
      X = (integer_power(x1, ex) - integer_power(x0, ex)) / T(ex);
    }
    total += e[q] * X;
  }
  T bk = k == 2 ? b * b : b;
  return total / bk;
}

}  // namespace detail
}  // namespace schlickbrdf

#include "fp_pop.hpp"
