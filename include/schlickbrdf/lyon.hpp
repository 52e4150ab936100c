#pragma once
// Lyon's lobe: Phong's cos^n rewritten for hardware without pow, as a power of the squared chord.
//
//     lobe(u, n) = max(0, 1 - n (1 - u) / g)^g,   g = 2^k (k squarings, no pow, no divide)
//     lyon:      u = R.V,  coef = 1 / (2 pi I(n)),  I(n) = integral_0^1 lobe(u) u du            (exact)
//     lyon_half: u = N.H,  coef = 1 / (8 pi J(n)),  J(n) = integral_{1/sqrt2}^1 lobe(s) s (2 s^2 - 1) ds
//                                                                                              (exact)
// 2 (1 - u) = |R - L|^2 is the squared chord between the unit vectors, so the lobe is a function
// of a dot product only. For g -> infinity it tends to exp(-n (1 - u)), which is u^n to first order
// in 1 - u: like Phong's lobe near the peak, but the chord replaces the angle accurately only for
// small angles (Lyon says so; the paper repeats it). The models use g = 8 (lyon_g).
//
// Citation: Lyon 1993, "Phong Shading Reformulation for Hardware Renderer Simplification", Apple
// Technical Report #43. Normalizations, sampling: this library (docs/normalization.md section 8,
// docs/sampling.md).
// GLSL twin: shaders/schlickbrdf/lyon.glsl (g = 8 only)
//
// Parameters: u = lobe cosine, meaningful in [0, 1]; n >= 0; stated accuracy on [1e-3, 1e8]. The
// lobe's support is 1 - u < g / n: the whole hemisphere for n <= g (reflect) or n <= g / (1 - 1/sqrt2)
// = 27.3 (half), a cap of half-angle acos(1 - g/n) above. lobe(1, n) = 1 for every n.
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1; n < 0 or NaN behaves like n = 0 (lobe 1 for
// every u > 0); n = +infinity like the largest finite n (1 at u = 1, 0 below). Every value is in
// [0, 1]. n -> infinity: a delta at u = 1 with coef ~ 9 n / (16 pi) (lyon), 9 n / (64 pi) (lyon_half).
// Normalizations: exact only, a few multiply-adds with no transcendental (no `fast` form: it would
// not be cheaper, docs/fast_norm.md).

#include <cmath>
#include <limits>

#include "common.hpp"
#include "detail/sampling_math.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

namespace detail {

// log2 of a power of two g >= 1: the number of squarings that raise x to the power g.
SBRDF_FUNC constexpr int log2_of(int g) { return g > 1 ? 1 + log2_of(g / 2) : 0; }

}  // namespace detail

// g of the lyon and lyon_half models (lyon_lobe's default).
inline constexpr int lyon_g = 8;

// The lobe for any g = G = 2^k >= 1: x = 1 - (n / G)(1 - u), clamped at 0, squared k times.
// n / G is n times the exact constant 1 / G (a power of two), so no divide and no rounding.
template <int G = lyon_g, class T>
SBRDF_FUNC T lyon_lobe(T u, T n) {
  static_assert(G >= 1 && (G & (G - 1)) == 0, "schlickbrdf: lyon_lobe's G must be a power of two");
  check_floating<T>();
  T uc = saturate(u);
  // lobe_specularity: n <= 0 and NaN -> 0, +infinity -> the largest finite value, so w * (1 - uc)
  // stays finite (at most max / G).
  T w = lobe_specularity(n) * (T(1) / T(G));
  T x = T(1) - w * (T(1) - uc);
  // The support's edge: beyond 1 - u = G / n the chord term exceeds 1 and the lobe is 0 (x^G of a
  // negative x would be positive again).
  x = x > T(0) ? x : T(0);
  // A counted loop (a linear induction variable and a constant trip count): GCC 12 unrolls it
  // completely and the batch loop around it vectorizes; written as `k = G; k > 1; k /= 2` it was
  // left as an inner loop, so brdf_batch<lyon> ran at scalar speed (3.9 ns, docs/performance.md).
  for (int s = 0; s < detail::log2_of(G); ++s) x = x * x;
  // uc <= 0 (u <= 0 or NaN, which saturate maps to 0) gives 0: x may still be > 0 there. uc, not
  // u: under -ffast-math a compiler may take u > 0 as true for NaN u; uc is 0 by the bit guards.
  return uc > T(0) ? x : T(0);
}

namespace detail {

// 1 - 1/sqrt(2): the range of t = 1 - s of the half-vector moment (s = N.H >= 1/sqrt2 at L = N).
template <class T>
inline constexpr T lyon_half_t_max = T(0.292893218813452475599);

}  // namespace detail

// I(n) = integral_0^1 lobe(u, n) u du for g = 8, w = n / 8 (docs/normalization.md section 8):
//     w <= 1:  I = sum_{j=0}^{8} (9 - j) m^j / 90,   m = 1 - w   (every term >= 0)
//     w >= 1:  I = x (10 - x) / 90,                    x = 1 / w   (support inside the hemisphere)
// Both are 1/10 at w = 1; neither cancels, so the relative error is a few ulps for every n.
template <class T>
SBRDF_FUNC T lyon_moment(T n) {
  check_floating<T>();
  // clamp_specularity: n in [1e-6, 1e10] (NaN -> 1e-6), so x = 1 / w is finite and > 0.
  T w = clamp_specularity(n) * T(0.125);
  if (w < T(1)) {
    T m = T(1) - w;
    T s = T(1);  // Horner from the highest power: coefficients 1, 2, ..., 9 of m^8, ..., m^0
    for (int c = 2; c <= 9; ++c) s = s * m + T(c);
    return s / T(90);
  }
  T x = T(1) / w;
  return x * (T(10) - x) / T(90);
}

// Exact normalization of `lyon`: coef(n) = 1 / (2 pi I(n)).
template <class T>
SBRDF_FUNC T lyon_norm(T n) {
  check_floating<T>();
  return T(1) / (T(2) * pi_v<T> * lyon_moment(n));
}

// J(n) = integral_{1/sqrt2}^1 lobe(s, n) s (2 s^2 - 1) ds for g = 8 (docs/normalization.md section 8):
//     w T0 < 1:  J = sum_j c_j M^j,  M = 1 - w T0, T0 = 1 - 1/sqrt2   (nine constants, all > 0)
//     w T0 >= 1: J = x (220 - 110 x + 24 x^2 - 2 x^3) / 1980,  x = 1 / w   (support inside [1/sqrt2, 1]; the
//                terms fall by at least 3.4x each, so they cancel by at most 1.2x)
template <class T>
SBRDF_FUNC T lyon_half_moment(T n) {
  check_floating<T>();
  T w = clamp_specularity(n) * T(0.125);
  T wt = w * detail::lyon_half_t_max<T>;
  if (wt < T(1)) {
    // c_j of J = sum_j c_j M^j (docs/normalization.md section 8: the Bernstein form, every c_j > 0),
    // c_0 first; 21 digits, computed with mpmath at 50 digits. A local array, not a namespace-scope
    // constexpr one: CUDA device code may not index the latter at run time.
    const T c[9] = {T(0.0280749049265497869915), T(0.0238958123732246264598), T(0.0199989796699225562457),
                    T(0.0163769731672691169010), T(0.0130223592158898489778), T(0.00992770416641029302788),
                    T(0.00708557436945598960322), T(0.00448853617565247925574), T(0.00212915593562530253736)};
    T M = T(1) - wt;
    T s = c[8];
    for (int j = 7; j >= 0; --j) s = s * M + c[j];
    return s;
  }
  T x = T(1) / w;
  T p = ((T(-2) * x + T(24)) * x - T(110)) * x + T(220);
  return x * p / T(1980);
}

// Exact normalization of `lyon_half`: coef(n) = 1 / (8 pi J(n)).
template <class T>
SBRDF_FUNC T lyon_half_norm(T n) {
  check_floating<T>();
  return T(1) / (T(8) * pi_v<T> * lyon_half_moment(n));
}

namespace detail {

// Below this y = 1 - w (1 - u) a draw is returned with density 0, i.e. as an invalid sample
// (sampling.hpp): sqrt(eps) as a power of two (2^-12 float, 2^-26 double, 2^-32 long double), the
// rule of sampling_min_cosine. The lobe y^8 is not recoverable from a direction there: u comes back
// from L with an absolute rounding of a few eps, which moves y by w times that, i.e. by a relative
// w eps / y, and the density by 8 times more (at xi1 = 0, y = FLT_MIN^(1/9) = 5.8e-5, pdf(N, V, L)
// came back 0 for the sampler's 6.9e-34 at n = 20 in float). The band holds a share y^9 / D <=
// 2^-108 (float) of the draws.
template <class T>
inline constexpr T lyon_min_base = std::numeric_limits<T>::digits <= 24   ? T(0x1p-12)
                                   : std::numeric_limits<T>::digits <= 53 ? T(0x1p-26)
                                                                          : T(0x1p-32);

// D / w for the lobe's u-distribution (g = 8): D = 1 - m^9 = w sum_{j=0}^{8} m^j with m = 1 - w for
// w < 1 (support covers [0, 1]), D = 1 for w >= 1; the sampled lobe / density is D / (9 w).
template <class T>
SBRDF_FUNC T lyon_mass_over_w(T w) {
  if (w < T(1)) {
    T m = T(1) - w;
    T s = T(1);
    for (int j = 1; j <= 8; ++j) s = s * m + T(1);
    return s;
  }
  return T(1) / w;
}

}  // namespace detail

// Importance sampling of the lobe cosine (sampling.hpp says how a sample is made): draw u from xi
// and the density of u per du on [0, 1] (0 for u <= 0, u > 1 read as 1).
// lyon lobe y^8, y = 1 - w t, t = 1 - u, w = n / 8, on t in [0, a], a = min(1, 1 / w): exact inversion.
// The CDF from u = 1 down is F(t) = (1 - y^9) / D, D = 1 - m^9, m = 1 - w a; with F(t) = 1 - x,
//     y^9 = p = x + (1 - x) m^9,   1 - p = e = (1 - x) D,   p(u) = 9 w y^8 / D,   lobe / p = D / (9 w).
// ln p comes from e without cancellation (2 atanh(-e / (2 - e)) as a series for e < 2/3, log(p)
// above, p floored at the smallest normal number so that it is finite); then with s = ln(p) / 9,
// 1 - y = -s exprel(s) and t = (1 - y) / w, as cosine_power's u = x^(1/(n+1)).
template <class T>
SBRDF_FUNC lobe_sample<T> lyon_sample_lobe(T xi, T n) {
  check_floating<T>();
  T x = saturate(xi);
  T w = clamp_specularity(n) * T(0.125);
  T mass = detail::lyon_mass_over_w(w);  // D / w
  T m = w < T(1) ? T(1) - w : T(0);
  T m2 = m * m;
  T m9 = m2 * m2;
  m9 = m9 * m9 * m;
  T D = w < T(1) ? w * mass : T(1);
  T e = (T(1) - x) * D;
  T p = x + (T(1) - x) * m9;
  const T lo = detail::min_v<T>;
  p = p > lo ? p : lo;
  // ln p = 2 atanh(z), z = (p - 1) / (p + 1) = -e / (2 - e) (from e, not from p - 1, which would
  // keep only the rounding of p near 1); the series where |z| < 1/2 (e < 2/3), as log_ratio.
  T z = -e / (T(2) - e);
  T log_p = -z < detail::sampling_series_limit<T> ? T(2) * z * detail::atanh_series(z) : std::log(p);
  T s = log_p / T(9);
  T omy = -s * detail::exprel(s);
  T y = s < -detail::sampling_series_limit<T> ? std::exp(s) : T(1) - omy;
  T t = omy / w;
  t = t < T(1) ? t : T(1);  // t <= a <= 1; held where the quotient's rounding passed 1
  T u = T(1) - t;
  T y2 = y * y;
  T y4 = y2 * y2;
  T ratio = mass / T(9);
  T density = y4 * y4 / ratio;
  density = y < detail::lyon_min_base<T> ? T(0) : density;  // invalid next to the support's edge
  return detail::finish_lobe_sample(u, t, density, ratio);
}

template <class T>
SBRDF_FUNC T lyon_lobe_pdf(T u, T n) {
  check_floating<T>();
  T nc = clamp_specularity(n);
  T ratio = detail::lyon_mass_over_w(nc * T(0.125)) / T(9);
  return lyon_lobe(u, nc) / ratio;
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
