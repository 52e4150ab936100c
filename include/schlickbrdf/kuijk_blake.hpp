#pragma once
// Three-quadratic lobe: a piecewise-quadratic approximation of Phong's lobe in the lobe angle, on
// three intervals (the paper attributes it to Bishop).
//
//     alpha = acos(u),   a = (n + 5.6) / (n (0.09 n + 5.2)),   b = (n + 65) / (5 n + 31.7)
//     lobe(u, n) = 1 - alpha^2 / (a b)               for alpha < a
//                  (alpha - b)^2 / (b (b - a))       for a <= alpha < b
//                  0                                 for alpha >= b
//     kuijk_blake:      u = R.V,   kuijk_blake_half: u = N.H;   coef(n) E(n) = 1 at normal incidence
//
// The value and the slope agree at alpha = a ((b - a) / b and -2 / b) and at alpha = b (0 and 0),
// so the lobe is C^1, peaks at lobe(1, n) = 1 and decreases in alpha. As n -> infinity, a -> 0
// (like 11.1 / n) while b -> 0.2: the lobe does not narrow to a delta but tends to
// (1 - alpha / 0.2)^2 on alpha < 0.2, and coef tends to a constant (48.0 reflect, 12.2 half).
// For small n, b exceeds pi/2 (n below 2.22) and a does too (n below 0.80): the support is cut at
// the horizon u = 0.
//
// Citation: Kuijk and Blake 1989, "Faster Phong Shading via Angular Interpolation", Computer
// Graphics Forum 8(4), with the constants a, b as corrected by Kuijk in comp.graphics.research,
// 1991. GLSL twin: shaders/schlickbrdf/kuijk_blake.glsl
//
// Parameters: u in [0, 1]; n in [specularity_min, specularity_max] (clamped like the
// normalizations), stated accuracy on [1e-3, 1e8].
// Small n: a < b only above n_min = 0.629186262923246772552, the positive root of
// a(n) = b(n), i.e. of 0.09 n^3 + 6.05 n^2 + 278.3 n - 177.52 = 0 (below it the middle interval
// would have negative length and the lobe would jump). Every function here clamps n up to n_min:
// the model is the same for every n <= n_min (lobe 1 - alpha^2 / b^2 on alpha < b = 1.883, cut at
// the horizon), and a is held at b where rounding puts it above (n within a rounding of n_min).
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1; n < 0, NaN and n <= n_min behave like
// n_min; n = +infinity and n > 1e10 like n = 1e10 (clamp_specularity), 1 at u = 1 and the limit
// lobe above. The float twin takes alpha from acos_poly (2.2e-8 absolute, common.hpp), as the
// Gaussian lobe does, because the driver's acos is worse (docs/gpu-precision.md).
//
// Normalization (docs/normalization.md, section 9): E(n) = pi J(a, b) (reflect), pi J(2a, 2b)
// (half), J(a, b) = integral_0^{pi/2} lobe(alpha) sin(2 alpha) d alpha, in closed form per piece,
// every term non-negative:
//   a >= pi/2:  J = 1 - (pi^2/8 - 1/2) / (a b)
//   else        J = [(b - a) a sin^2(a) + W(a)] / (a b) + P2,   W(a) = (a^2 - a sin 2a + sin^2 a) / 2,
//     b >= pi/2:  P2 = [S2(h) + 2 s0 S1(h) + s0^2 S0(h)] / (b (b - a)),  h = pi/2 - a, s0 = b - pi/2,
//                 Sk(h) = integral_0^h r^k sin(2r) dr
//     b <  pi/2:  P2 = [sin(2a) Uc(d) + cos(2a) Us(d)] / (b d),  d = b - a,
//                 Uc(d) = (2d - sin 2d) / 4,  Us(d) = (2 d^2 - 1 + cos 2d) / 4.
// Every argument of W, Sk, Uc, Us, sin 2a, cos 2a lies in [0, pi/2), where the closed forms
// cancel (W ~ a^4 / 2, Uc ~ d^3 / 3 for small arguments) but the Taylor series in the argument
// converge with terms at most 1.7 times the sum: all of them are summed from one series
// (detail::kuijk_blake_series), so the normalization uses + - * / only (0 ULP in GLSL).
// Measured against mpmath: 8.8e-16 relative in double on [1e-3, 1e10] (tests/test_kuijk_blake.cpp
// holds it to 1e-14).
// No fast normalization: the exact one costs three 15-term (8 in float) series of + - * / and no
// transcendental call, once per material (docs/fast_norm.md).
//
// Sampling (the density of u, lobe(alpha) sin(alpha) d alpha, has a closed-form CDF in alpha but
// no closed-form inverse): a proposal in alpha that replaces sin(alpha) by alpha, drawn exactly,
// with its exact density p(u) and the ratio lobe / p:
//   q(alpha) = alpha lobe(alpha) for alpha < a: the CDF is quadratic in alpha^2, inverted with one
//              sqrt; lobe / p = Z sin(alpha) / alpha, in [2 Z / pi, Z];
//   q(alpha) = alpha lobe(a) (b^2 - alpha^2) / (b^2 - a^2) for a <= alpha < b: continuous at a,
//              0 at b like the lobe (a density that jumps to 0 at b defeats the quadrature of
//              the half-vector pdf over the sphere); linear in alpha^2, inverted with one sqrt;
//              lobe / p = Z (sin(alpha) / alpha) (b - alpha) (b + a) / ((b - a) (b + alpha)),
//              in (0, Z];
// Z = the mass of q.

#include <cmath>
#include <limits>

#include "common.hpp"
#include "detail/sampling_math.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

namespace detail {

// n_min: the positive root of 0.09 n^3 + 6.05 n^2 + 278.3 n - 177.52 (a(n) = b(n)), 21 digits
// (mpmath.findroot at 40 digits, tools/make_references.py kb_n_min).
template <class T>
inline constexpr T kuijk_blake_n_min = T(0.629186262923246772552);
// pi^2 / 8 - 1/2 = integral_0^{pi/2} alpha^2 sin(2 alpha) d alpha, 21 digits: J for a >= pi/2.
template <class T>
inline constexpr T kuijk_blake_full_moment = T(0.733700550136169827354);
// Terms of kuijk_blake_series: the j-th term is at most pi^(2j) / (2j+1)! of the leading one
// (argument below pi/2); the first omitted one is below eps / 8 of the sum: j = 8 in float
// (pi^16 / 17! = 2.5e-7, times the factor 1 / ((2j+2)(2j+4)) <= 1/360), 15 in double
// (pi^30 / 31! = 1e-19), 18 in long double (pi^36 / 37! = 6e-26).
SBRDF_FUNC constexpr int kuijk_blake_terms(int digits) { return digits <= 24 ? 8 : digits <= 53 ? 15 : 18; }

template <class T>
struct kuijk_blake_breaks {
  T a;  // end of the inner quadratic
  T b;  // end of the support
};

// a and b of the clamped n (clamp_specularity, then up to n_min); a held at b.
template <class T>
SBRDF_FUNC kuijk_blake_breaks<T> kuijk_blake_ab(T n) {
  T nc = clamp_specularity(n);
  nc = nc > kuijk_blake_n_min<T> ? nc : kuijk_blake_n_min<T>;
  T a = (nc + T(5.6)) / (nc * (T(0.09) * nc + T(5.2)));
  T b = (nc + T(65)) / (T(5) * nc + T(31.7));
  a = a < b ? a : b;  // n within a rounding of n_min
  return {a, b};
}

// The integrals J is made of, at one argument x in [0, pi/2), from one Taylor series
// f_j = (-2x)^(2j) / (2j+1)! (sin(2x) = 2x sum f_j):
//   s0 = integral_0^x sin 2r dr = sin^2 x,   s1 = integral_0^x r sin 2r dr,   s2 = integral_0^x r^2 sin 2r dr,
//   w = integral_0^x (x^2 - r^2) sin 2r dr,  uc = integral_0^x (x - r)^2 cos 2r dr,
//   us = integral_0^x (x - r)^2 sin 2r dr,   sin2 = sin 2x,   cos2 = cos 2x.
template <class T>
struct kuijk_blake_sums {
  T s0, s1, s2, w, uc, us, sin2, cos2;
};

template <class T>
SBRDF_FUNC kuijk_blake_sums<T> kuijk_blake_series(T x) {
  T z = -(T(2) * x) * (T(2) * x);
  T f = T(1);
  T s0 = T(0), s1 = T(0), s2 = T(0), w = T(0), uc = T(0), us = T(0), sn = T(0), cs = T(0);
  for (int j = 0; j < kuijk_blake_terms(std::numeric_limits<T>::digits); ++j) {
    T k = T(2 * j);
    s0 = s0 + f / (k + T(2));
    s1 = s1 + f / (k + T(3));
    s2 = s2 + f / (k + T(4));
    w = w + f / ((k + T(2)) * (k + T(4)));
    uc = uc + f / ((k + T(2)) * (k + T(3)));
    us = us + f / ((k + T(2)) * (k + T(3)) * (k + T(4)));
    sn = sn + f;
    cs = cs + f * (k + T(1));
    f = f * z / ((k + T(2)) * (k + T(3)));
  }
  T x2 = x * x;
  return {T(2) * x2 * s0, T(2) * x2 * x * s1, T(2) * x2 * x2 * s2, T(4) * x2 * x2 * w,
          T(2) * x2 * x * uc, T(4) * x2 * x2 * us, T(2) * x * sn, cs};
}

// J(a, b) = integral_0^{pi/2} lobe(alpha) sin(2 alpha) d alpha for breakpoints a <= b (file comment).
template <class T>
SBRDF_FUNC T kuijk_blake_moment(T a, T b) {
  const T half_pi = T(0.5) * pi_v<T>;
  T ab = a * b;
  if (a >= half_pi) return (ab - kuijk_blake_full_moment<T>) / ab;
  const kuijk_blake_sums<T> A = kuijk_blake_series(a);
  T d = b - a;  // > 0: a < pi/2 needs n > 0.80, where b - a > 1
  T bd = b * d;
  T p1 = (d * a * A.s0 + A.w) / ab;
  T p2;
  if (b >= half_pi) {
    T h = half_pi - a;
    T s0 = b - half_pi;
    const kuijk_blake_sums<T> H = kuijk_blake_series(h);
    p2 = (H.s2 + T(2) * s0 * H.s1 + s0 * s0 * H.s0) / bd;
  } else {
    const kuijk_blake_sums<T> D = kuijk_blake_series(d);
    p2 = (A.sin2 * D.uc + A.cos2 * D.us) / bd;
  }
  return p1 + p2;
}

}  // namespace detail

template <class T>
SBRDF_FUNC T kuijk_blake_lobe(T u, T n) {
  check_floating<T>();
  T uc = saturate(u);
  T alpha = lobe_acos(uc);
  const detail::kuijk_blake_breaks<T> br = detail::kuijk_blake_ab(n);
  T inner = T(1) - alpha * alpha / (br.a * br.b);
  T e = alpha - br.b;
  // b - a floored: 0 at n = n_min, where the middle interval is empty and never selected.
  T outer = e * e / (br.b * floor_denominator(br.b - br.a));
  T value = alpha < br.a ? inner : alpha < br.b ? outer : T(0);
  return uc > T(0) ? value : T(0);
}

// Normal-incidence energy of `kuijk_blake` (coef = 1): pi J(a, b).
template <class T>
SBRDF_FUNC T kuijk_blake_energy(T n) {
  check_floating<T>();
  const detail::kuijk_blake_breaks<T> br = detail::kuijk_blake_ab(n);
  return pi_v<T> * detail::kuijk_blake_moment(br.a, br.b);
}

// Normal-incidence energy of `kuijk_blake_half` (coef = 1): with beta the angle of H,
// E = 2 pi integral_0^{pi/4} lobe(beta) sin(4 beta) d beta = pi J(2a, 2b) (gamma = 2 beta).
template <class T>
SBRDF_FUNC T kuijk_blake_half_energy(T n) {
  check_floating<T>();
  const detail::kuijk_blake_breaks<T> br = detail::kuijk_blake_ab(n);
  return pi_v<T> * detail::kuijk_blake_moment(T(2) * br.a, T(2) * br.b);
}

// Exact normalization of `kuijk_blake`: 1 / E(n).
template <class T>
SBRDF_FUNC T kuijk_blake_norm(T n) {
  check_floating<T>();
  return T(1) / kuijk_blake_energy(n);
}

// Exact normalization of `kuijk_blake_half`: 1 / E(n).
template <class T>
SBRDF_FUNC T kuijk_blake_half_norm(T n) {
  check_floating<T>();
  return T(1) / kuijk_blake_half_energy(n);
}

namespace detail {

// The two-piece proposal of the lobe angle (file comment): q(alpha) = alpha lobe(alpha) below a1,
// alpha scale (b^2 - alpha^2) from a1 to b1, 0 beyond; a1 = min(a, pi/2), b1 = min(b, pi/2) (the
// horizon cuts both), lobe(a) = (b - a) / b = la, scale = la / (b^2 - a^2); the masses
// m1 = integral_0^{a1} alpha (1 - alpha^2 / (a b)) = a1^2 / 2 - a1^4 / (4 a b) and
// m2 = scale span (c0 + c1) / 4 (0 where a >= pi/2), span = b1^2 - a1^2, c0 = b^2 - a1^2,
// c1 = b^2 - b1^2.
// Relative width of the band below b1 where neither the sampler nor the pdf puts density: 2^-12
// in float, 2^-26 in double (sqrt(eps), like sampling_min_cosine). The proposal falls to 0 at b,
// so there the float acos_poly error (2.2e-8) of the pdf's alpha is large relative to b - alpha;
// draws in the band are invalid (weight 0) and the pdf is 0 there too.
// The band holds a proposal mass below 2^-12 b1 la b1 / Z (float), 2^-26 ... (double: < 1e-8), and
// a lobe below (2^-12 b)^2 / (b (b - a)), i.e. it loses no energy at double precision.
template <class T>
inline constexpr T kuijk_blake_end_band = T(std::numeric_limits<T>::digits <= 24 ? 0.000244140625 : 1.4901161193847656e-08);

template <class T>
struct kuijk_blake_proposal {
  T a, b, a1, b1, la, m1, m2, span, c0, c1, scale;
  T end;  // where the proposal's support ends: b1 less the end band where b < pi/2, else b1
};

template <class T>
SBRDF_FUNC kuijk_blake_proposal<T> kuijk_blake_proposal_of(T n) {
  const T half_pi = T(0.5) * pi_v<T>;
  const kuijk_blake_breaks<T> br = kuijk_blake_ab(n);
  T a1 = br.a < half_pi ? br.a : half_pi;
  T b1 = br.b < half_pi ? br.b : half_pi;
  T y1 = a1 * a1;
  T m1 = T(0.5) * y1 - T(0.25) * y1 * y1 / (br.a * br.b);
  T la = (br.b - br.a) / br.b;
  T span = (b1 - a1) * (b1 + a1);  // 0 where the outer piece is beyond the horizon
  // Outer piece: q(alpha) / alpha = la (b^2 - alpha^2) / (b^2 - a^2), la at a, 0 at b; in
  // s = alpha^2 its density is linear, c(s) = b^2 - s runs from c0 (at a1) to c1 (at b1).
  T c0 = (br.b - a1) * (br.b + a1);
  T c1 = (br.b - b1) * (br.b + b1);
  T scale = la / floor_denominator((br.b - br.a) * (br.b + br.a));
  T m2 = T(0.25) * scale * span * (c0 + c1);
  // The band only where the outer piece reaches b: where the horizon cuts it first (b >= pi/2,
  // n <= 2.22), q(b1) > 0 and rounding moves p by r' 2.2e-8 at most, so no band is needed there
  // (there it only cut a sliver of density off the horizon, below 1e-14 of the pdf's integral).
  T end = br.b < half_pi ? b1 - b1 * kuijk_blake_end_band<T> : b1;
  return {br.a, br.b, a1, b1, la, m1, m2, span, c0, c1, scale, end};
}

}  // namespace detail

// Importance sampling of the lobe cosine (sampling.hpp says how a sample is made): draw u from xi
// and the density of u per du on [0, 1] (0 for u <= 0, u > 1 read as 1).
// kuijk_blake (file comment): t = x Z, Z = m1 + m2. Inner piece (t <= m1): alpha^2 = y with
// y - y^2 / (2 a b) = 2 t, y = 4 t / (1 + sqrt(1 - 4 t / (a b))) (no cancellation; the root's
// argument is (1 - y / (a b))^2 >= 0, held at 0 against rounding), alpha held at a1.
// Outer piece: alpha^2 = a1^2 + v span, v = (t - m1) / m2 held at 1.
// With r = alpha / sin(alpha) (1 at alpha = 0): p = r q(alpha) / alpha / Z, i.e. r lobe / Z (inner)
// and r la / Z (outer); lobe / p = Z / r (inner) and Z lobe / (la r) (outer). q is continuous and
// > 0 up to b1, so p(u) is continuous and a rounding of alpha (float acos_poly: 2.2e-8) moves it by
// a relative r'(alpha) 2.2e-8 at most (a proposal ~ b - alpha that vanished at b was tried first:
// its density had a relative error 2.2e-8 / (b - alpha), 1.7e-4 at xi = 1 - 2^-24, beyond the
// sampler's consistency tolerance).
template <class T>
SBRDF_FUNC lobe_sample<T> kuijk_blake_sample_lobe(T xi, T n) {
  check_floating<T>();
  const detail::kuijk_blake_proposal<T> p = detail::kuijk_blake_proposal_of(n);
  T x = saturate(xi);
  T Z = p.m1 + p.m2;
  T t = x * Z;
  T ab = p.a * p.b;
  T alpha, level;
  // One decision for the piece, used by every select below (a rounding can then not put the
  // angle of one piece with the lobe of the other; the parity suite's interval model also
  // explores each ambiguous comparison once instead of three times).
  const bool inner_piece = t <= p.m1;
  if (inner_piece) {
    T y = T(4) * t / (T(1) + std::sqrt(nonnegative(T(1) - T(4) * t / ab)));
    alpha = std::sqrt(y);
    alpha = alpha < p.a1 ? alpha : p.a1;
    level = T(1);
  } else {
    T v = (t - p.m1) / p.m2;  // m2 > 0 here: t > m1
    v = v < T(1) ? v : T(1);
    // c^2 = (1 - v) c0^2 + v c1^2, s = b^2 - c = a1^2 + v span (c0 + c1) / (c0 + c): the second
    // form has no cancellation where alpha is small (large n: a -> 0 while b -> 0.2).
    T c = std::sqrt((T(1) - v) * p.c0 * p.c0 + v * p.c1 * p.c1);
    alpha = std::sqrt(p.a1 * p.a1 + v * p.span * (p.c0 + p.c1) / floor_denominator(p.c0 + c));
    level = p.scale * (p.b - alpha) * (p.b + alpha);
  }
  T s = std::sin(alpha);
  T r = s > T(0) ? alpha / s : T(1);  // alpha / sin(alpha) -> 1 at alpha = 0
  T inner = T(1) - alpha * alpha / ab;
  T e = alpha - p.b;
  T outer = e * e / (p.b * floor_denominator(p.b - p.a));
  T lobe = inner_piece ? inner : outer;
  T q = inner_piece ? inner : alpha < p.end ? level : T(0);  // q(alpha) / alpha
  T density = r * q / Z;
  T ratio = Z * lobe / (floor_denominator(q) * r);
  T u = saturate(std::cos(alpha));  // cos(float(pi/2)) = -4.4e-8: held at 0
  return {u, s, density, ratio};
}

// Density of kuijk_blake_sample_lobe's u: (alpha / sin(alpha)) q(alpha) / (alpha Z) at alpha = acos(u).
template <class T>
SBRDF_FUNC T kuijk_blake_lobe_pdf(T u, T n) {
  check_floating<T>();
  const detail::kuijk_blake_proposal<T> p = detail::kuijk_blake_proposal_of(n);
  T uc = saturate(u);
  T alpha = lobe_acos(uc);
  T s = std::sqrt((T(1) - uc) * (T(1) + uc));
  T Z = p.m1 + p.m2;
  T r = s > T(0) ? alpha / s : T(1);
  T inner = T(1) - alpha * alpha / (p.a * p.b);
  T outer = p.scale * (p.b - alpha) * (p.b + alpha);
  T q = alpha < p.a1 ? inner : alpha < p.end ? outer : T(0);
  T density = r * q / Z;
  return uc > T(0) ? density : T(0);
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
