// Shared helpers of the schlickbrdf core: the precise qualifier, constants, the selects every
// lobe uses, the two lobe-cosine parametrizations, and the one integral behind every closed-form
// normalization of the rational lobes (detail::rational_moment).
// GLSL twin of include/schlickbrdf/common.hpp and include/schlickbrdf/detail/rational_moment.hpp
//
// Library file: no #version, no #extension. Include it (or shaders/schlickbrdf.glsl) after your
// #version line; with glslang, `#extension GL_GOOGLE_include_directive : require` and
// -I<share/schlickbrdf/shaders>. OpenGL without include support: use schlickbrdf_all.glsl.
//
// How the twins stay comparable (docs/gpu-precision.md): every function is the C++ float instantiation written
// with the same operation order and the same decimal constants (C++ `T(1.25)` <-> GLSL `1.25`,
// both rounded decimal -> double -> float), and every arithmetic intermediate is SBRDF_PRECISE,
// so the driver may neither fuse a*b+c nor re-associate (Vulkan allows both without it). The C++
// side must be built with -ffp-contract=off to match. Selects are written `cond ? a : b` as in C++.
// Constants folded by glslang (both operands constant) are only ever exact: products with powers
// of two, and 2/1.25 = 1.6, -2/1.25, 4/1.25, whose double-then-float rounding equals float division.

#ifndef SBRDF_COMMON_GLSL
#define SBRDF_COMMON_GLSL

// `precise` (SPIR-V NoContraction) exists in GLSL >= 4.00 and GLSL ES >= 3.20; OpenGL GLSL 3.30
// has no such keyword (nor does Vulkan GLSL below 4.00 in glslang), so it expands to nothing
// there and the driver may contract. Define SBRDF_PRECISE yourself before the include to override.
#ifndef SBRDF_PRECISE
#if __VERSION__ >= 400 || (defined(GL_ES) && __VERSION__ >= 320)
#define SBRDF_PRECISE precise
#else
#define SBRDF_PRECISE
#endif
#endif

// Precision for GLSL ES (OpenGL ES 3, WebGL2): every float and int the library declares
// (parameters, returns, locals, constants, struct members) says SBRDF_HIGHP, which is `highp`
// under GL_ES, so the library computes in 32-bit floats and ints even in a shader that declares
// `precision mediump float;` (mediump would hold neither its constants, 1e10 and 2^-126, nor the
// float arithmetic the C++ twin is held to), and needs no default precision of its own in a
// fragment shader. Desktop GLSL: empty (its float is 32-bit whatever the qualifier). Define
// SBRDF_HIGHP yourself before the include to override.
#ifndef SBRDF_HIGHP
#ifdef GL_ES
#define SBRDF_HIGHP highp
#else
#define SBRDF_HIGHP
#endif
#endif

// The two constructs GLSL and HLSL spell differently, as macros, so that one source compiles as
// both (shaders/schlickbrdf.hlsl defines the HLSL spellings before including this file):
// SBRDF_CONST starts a global constant (GLSL `const`; HLSL `static const`, since a global `const`
// there is a uniform whose initializer is ignored), and a constant array is written
// `SBRDF_ARRAY_BEGIN(float, N) a, b, ... SBRDF_ARRAY_END` (GLSL's constructor `float[N](a, b, ...)`,
// which GLSL ES 3.00 needs: it has no `{...}` initializer lists; HLSL's `{a, b, ...}`).
#ifndef SBRDF_CONST
#define SBRDF_CONST const
#endif
#ifndef SBRDF_ARRAY_BEGIN
#define SBRDF_ARRAY_BEGIN(type, size) type[size](
#define SBRDF_ARRAY_END )
#endif

// pi to 21 significant digits; the literal rounds decimal -> double -> float exactly as C++
// T(...) does, so both twins see the same constant (no f-suffixed literals here).
SBRDF_CONST SBRDF_HIGHP float sbrdf_pi_v = 3.14159265358979323846;

// std::numeric_limits<float>::min() = FLT_MIN = 2^-126, the smallest normal float. GLSL has no
// numeric_limits and no hex floats; 9 significant digits round-trip every float, so this literal
// is exactly 2^-126.
SBRDF_CONST SBRDF_HIGHP float sbrdf_float_min = 1.17549435e-38;
// std::numeric_limits<float>::epsilon() = FLT_EPSILON = 2^-23, written with enough digits to
// round to exactly 2^-23.
SBRDF_CONST SBRDF_HIGHP float sbrdf_float_epsilon = 1.1920929e-07;

// Clamp to [0, 1] written as selects (not max/min): compilers turn these into blend
// instructions, so loops over the lobes vectorize. The lower select comes first so that NaN
// (every comparison false) maps to 0, i.e. "below the horizon", never to the lobe peak.
SBRDF_HIGHP float sbrdf_saturate(SBRDF_HIGHP float x) {
  SBRDF_HIGHP float y = x > 0.0 ? x : 0.0;
  return y < 1.0 ? y : 1.0;
}

// max(x, 0) as a select; NaN maps to 0. Used for the specularity n inside evaluation, so a
// negative or NaN n behaves like n = 0 (documented per lobe) instead of producing NaN.
SBRDF_HIGHP float sbrdf_nonnegative(SBRDF_HIGHP float x) {
  return x > 0.0 ? x : 0.0;
}

// The largest finite float, FLT_MAX = (2 - 2^-23) 2^127; 9 significant digits round to it exactly.
SBRDF_CONST SBRDF_HIGHP float sbrdf_float_max = 3.40282347e38;

// The specularity as a lobe uses it: max(n, 0) capped at the largest finite value, as selects.
// NaN and n < 0 behave like n = 0; n = +infinity behaves like the largest finite n, so the lobe
// tends to its n -> infinity limit instead of forming infinity * 0 = NaN at u = 1. (A driver
// that does not preserve Inf and NaN, i.e. without SignedZeroInfNanPreserve, may do anything with
// them; C++ guarantees this, GLSL only where the driver keeps infinities.)
SBRDF_HIGHP float sbrdf_lobe_specularity(SBRDF_HIGHP float n) {
  SBRDF_HIGHP float m = n > 0.0 ? n : 0.0;
  return m < sbrdf_float_max ? m : sbrdf_float_max;
}

// Domain of the specularity n in which every normalization is accurate and finite in float
// and double. The closed forms are stated and tested on [1e-3, 1e8]; the wider domain keeps
// their intermediate powers finite in float (x^3 with x = w / (C - n), b^2 with b ~ n).
// Validation (C++ validate.hpp) rejects n outside it; evaluation clamps into it.
SBRDF_CONST SBRDF_HIGHP float sbrdf_specularity_min = 1e-6;
SBRDF_CONST SBRDF_HIGHP float sbrdf_specularity_max = 1e10;

// Clamps n into [specularity_min, specularity_max] with selects; NaN maps to the minimum.
SBRDF_HIGHP float sbrdf_clamp_specularity(SBRDF_HIGHP float n) {
  SBRDF_HIGHP float m = n > sbrdf_specularity_min ? n : sbrdf_specularity_min;
  return m < sbrdf_specularity_max ? m : sbrdf_specularity_max;
}

// 1/sqrt(2): the lower end of u = N.H at normal incidence (theta_v = pi/2 gives H at pi/4).
SBRDF_CONST SBRDF_HIGHP float sbrdf_inv_sqrt2_v = 0.707106781186547524401;

// Floors a positive denominator at the smallest normal number: lobes divide by it, and the
// floor keeps every quotient of a numerator in [0, 2] finite (2 / FLT_MIN = 1.7e38 < FLT_MAX)
// where the true value would overflow (n -> 0 with u -> 0). Values above the floor are untouched.
SBRDF_HIGHP float sbrdf_floor_denominator(SBRDF_HIGHP float x) {
  SBRDF_HIGHP float lo = sbrdf_float_min;
  return x > lo ? x : lo;
}

// Inverse cosine on [-1, 1] from + - * / sqrt only, Abramowitz & Stegun 1964, "Handbook of
// Mathematical Functions", eq. 4.4.46: acos(x) = sqrt(1-x) * (a0 + a1 x + ... + a7 x^7) on
// [0, 1], |error| <= 2.2e-8 absolute (A&S quote 2e-8;
// 2.18e-8 measured at x = 0 with these 10-digit coefficients; 1.5e-8 relative near x = 1), and acos(-x) = pi - acos(x).
// Why: lavapipe's GLSL acos is off by 1.56e-4 (docs/gpu-precision.md), so the float twins both use this.
// Cost: 7 multiply-adds of the Horner chain plus one multiply (8 FMA-shaped operations, kept
// unfused by precise), one sqrt and four selects, against a single built-in acos.
// Input is clamped to [-1, 1].
SBRDF_HIGHP float sbrdf_acos_poly(SBRDF_HIGHP float x) {
  SBRDF_HIGHP float xc = x < 1.0 ? x : 1.0;
  xc = xc > -1.0 ? xc : -1.0;
  SBRDF_HIGHP float ax = xc < 0.0 ? -xc : xc;
  SBRDF_PRECISE SBRDF_HIGHP float p = -0.0012624911;
  p = p * ax + 0.0066700901;
  p = p * ax + -0.0170881256;
  p = p * ax + 0.0308918810;
  p = p * ax + -0.0501743046;
  p = p * ax + 0.0889789874;
  p = p * ax + -0.2145988016;
  p = p * ax + 1.5707963050;
  SBRDF_PRECISE SBRDF_HIGHP float r = sqrt(1.0 - ax) * p;
  SBRDF_PRECISE SBRDF_HIGHP float pi_minus_r = sbrdf_pi_v - r;
  return xc < 0.0 ? pi_minus_r : r;
}

// The inverse cosine the core uses: in C++ acos_poly for float (the GLSL twin's precision) and
// std::acos for double and long double (the reference); GLSL is float only, so always acos_poly.
SBRDF_HIGHP float sbrdf_lobe_acos(SBRDF_HIGHP float x) {
  return sbrdf_acos_poly(x);
}

// Lobe cosine of the reflection parametrization: u = R.V with R = 2(N.L)N - L the mirror of L
// about N; expanded, R.V = 2 (N.L)(N.V) - L.V, so it needs only the three cosines.
// Phong 1975 and the paper use this one.
SBRDF_HIGHP float sbrdf_reflect_cosine(SBRDF_HIGHP float NoL, SBRDF_HIGHP float NoV, SBRDF_HIGHP float LoV) {
  // 2 * (NoL * NoV), not (2 * NoL) * NoV: the product first keeps the expression symmetric in
  // L and V even where 2 * NoL overflows (the fuzzer found NoL = 3e38, NoV = 1e-45); for other
  // inputs both orders are bitwise equal, since scaling by 2 is exact.
  SBRDF_PRECISE SBRDF_HIGHP float u = 2.0 * (NoL * NoV) - LoV;
  return u;
}

// Lobe cosine of the half-vector parametrization: u = N.H with H = (L+V)/|L+V|;
// |L+V| = sqrt(2 + 2 L.V) for unit L and V. Blinn 1977 uses this one.
// The squared length is floored at the smallest normal number: L = -V gives |L+V| = 0, and then
// N.L + N.V = 0 too, so the floor turns 0/0 into 0 instead of NaN. Written `len2 < min ? min :
// len2` (not floor_denominator) so that a NaN L.V stays NaN and reads as 0 in the lobe, as in C++.
SBRDF_HIGHP float sbrdf_half_cosine(SBRDF_HIGHP float NoL, SBRDF_HIGHP float NoV, SBRDF_HIGHP float LoV) {
  SBRDF_PRECISE SBRDF_HIGHP float len2 = 2.0 + 2.0 * LoV;
  SBRDF_HIGHP float len2f = len2 < sbrdf_float_min ? sbrdf_float_min : len2;
  SBRDF_PRECISE SBRDF_HIGHP float u = (NoL + NoV) / sqrt(len2f);
  return u;
}

// True when both directions are strictly above the horizon; a BRDF is 0 otherwise.
bool sbrdf_above_horizon(SBRDF_HIGHP float NoL, SBRDF_HIGHP float NoV) {
  return NoL > 0.0 && NoV > 0.0;
}

// ---------------------------------------------------------------------------------------------
// detail/rational_moment.hpp
//
// The one integral behind every closed-form normalization of the rational lobes:
//
//     I = integral_{s0}^{1} P(s) / w(s)^k ds,   w(s) = n (1 - s) + C s,   k = 1 or 2,
//
// with P a polynomial of degree D (coefficients p[0..D], p[i] multiplies s^i). The modified
// Schlick lobe has C = 1.25, k = 2; Schlick's has C = 1, k = 1; s0 = 0 for the reflection
// parametrization and 1/sqrt(2) for the half-vector one (docs/normalization.md derives the P).
// GLSL has no templates: the degree D, a template parameter of rational_moment<T, D>, is an
// argument of sbrdf_rational_moment, and p has room for the largest degree the core uses (4).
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
// relative for all four normalizations; the threshold 1/2 was chosen from 0.3..0.7 as the one
// where both branches stay below 1.5e-15.

// |z| below this uses the series (see above for why 1/2).
SBRDF_CONST SBRDF_HIGHP float sbrdf_rational_moment_series_limit = 0.5;

// Upper bound on series terms: at |z| < 1/2, double needs 57, long double 67; 200 leaves room
// (float stops after about 24).
SBRDF_CONST SBRDF_HIGHP int sbrdf_rational_moment_max_terms = 200;

// x^e for e >= 0 by repeated multiplication (detail::integer_power).
SBRDF_HIGHP float sbrdf_integer_power(SBRDF_HIGHP float x, SBRDF_HIGHP int e) {
  SBRDF_PRECISE SBRDF_HIGHP float r = 1.0;
  for (SBRDF_HIGHP int i = 0; i < e; ++i) r *= x;
  return r;
}

// detail::rational_moment<float, D>(p, n, C, k, s0) with D = degree in [0, 4]; p[i] multiplies
// s^i, entries above the degree are not read (pad with 0.0).
SBRDF_HIGHP float sbrdf_rational_moment(SBRDF_HIGHP float p[5], SBRDF_HIGHP int degree, SBRDF_HIGHP float n, SBRDF_HIGHP float C, SBRDF_HIGHP int k, SBRDF_HIGHP float s0) {
  SBRDF_HIGHP int D = clamp(degree, 0, 4);  // an index past p[4] would be undefined behaviour in GLSL
  SBRDF_PRECISE SBRDF_HIGHP float w0 = n * (1.0 - s0) + C * s0;  // same stable form as the lobe
  SBRDF_HIGHP float w1 = C;
  SBRDF_PRECISE SBRDF_HIGHP float z = (C - n) * (1.0 - s0) / (w0 + w1);

  if (abs(z) < sbrdf_rational_moment_series_limit) {
    SBRDF_PRECISE SBRDF_HIGHP float sm = 0.5 * (1.0 + s0);
    SBRDF_PRECISE SBRDF_HIGHP float hs = 0.5 * (1.0 - s0);
    SBRDF_PRECISE SBRDF_HIGHP float m = 0.5 * (w0 + w1);
    // r_i: coefficients of R(v) = P(sm + hs v) = sum_j p_j (sm + hs v)^j.
    SBRDF_HIGHP float r[5];
    SBRDF_HIGHP float rmax = 0.0;
    SBRDF_PRECISE SBRDF_HIGHP float hs_i = 1.0;
    for (SBRDF_HIGHP int i = 0; i <= D; ++i) {
      SBRDF_PRECISE SBRDF_HIGHP float acc = 0.0;
      SBRDF_PRECISE SBRDF_HIGHP float binom = 1.0;  // binom(j, i), starting at j = i
      SBRDF_PRECISE SBRDF_HIGHP float sm_pow = 1.0;  // sm^(j - i)
      for (SBRDF_HIGHP int j = i; j <= D; ++j) {
        acc += p[j] * binom * sm_pow;
        binom = binom * float(j + 1) / float(j + 1 - i);
        sm_pow *= sm;
      }
      SBRDF_PRECISE SBRDF_HIGHP float ri = acc * hs_i;
      r[i] = ri;
      hs_i *= hs;
      SBRDF_HIGHP float ar = abs(r[i]);
      rmax = ar > rmax ? ar : rmax;
    }
    SBRDF_PRECISE SBRDF_HIGHP float total = 0.0;
    SBRDF_PRECISE SBRDF_HIGHP float zj = 1.0;  // (-z)^j
    SBRDF_PRECISE SBRDF_HIGHP float stop = sbrdf_float_epsilon / 8.0;
    for (SBRDF_HIGHP int j = 0; j < sbrdf_rational_moment_max_terms; ++j) {
      SBRDF_PRECISE SBRDF_HIGHP float inner = 0.0;
      for (SBRDF_HIGHP int i = 0; i <= D; ++i) {
        SBRDF_HIGHP int q = i + j;
        if (q % 2 == 0) inner += r[i] * (2.0 / float(q + 1));
      }
      SBRDF_HIGHP float cj = k == 2 ? float(j + 1) : 1.0;
      total += cj * zj * inner;
      // Remaining terms are bounded by a geometric tail of ratio |z| < 1/2, i.e. at most about
      // twice the next one; stop once that is below eps/8 of the sum.
      SBRDF_PRECISE SBRDF_HIGHP float tail = abs(cj * zj) * rmax;
      SBRDF_PRECISE SBRDF_HIGHP float bound = stop * abs(total);
      if (j > D && tail < bound) break;
      zj *= -z;
    }
    SBRDF_PRECISE SBRDF_HIGHP float mk = k == 2 ? m * m : m;
    SBRDF_PRECISE SBRDF_HIGHP float series = hs * total / mk;
    return series;
  }

  SBRDF_PRECISE SBRDF_HIGHP float b = C - n;
  SBRDF_PRECISE SBRDF_HIGHP float ss = -n / b;
  // e_q: Taylor coefficients of P about ss, by repeated synthetic division.
  SBRDF_HIGHP float a[5];
  for (SBRDF_HIGHP int i = 0; i <= D; ++i) a[i] = p[i];
  SBRDF_HIGHP float e[5];
  for (SBRDF_HIGHP int q = 0; q <= D; ++q) {
    SBRDF_HIGHP int top = D - q;
    SBRDF_HIGHP float acc = a[top];
    for (SBRDF_HIGHP int i = top - 1; i >= 0; --i) {
      SBRDF_PRECISE SBRDF_HIGHP float next = a[i] + acc * ss;
      a[i + 1] = acc;  // quotient coefficient of s^i stored one place up
      acc = next;
    }
    e[q] = acc;
    for (SBRDF_HIGHP int i = 0; i < top; ++i) a[i] = a[i + 1];
  }
  SBRDF_PRECISE SBRDF_HIGHP float x0 = w0 / b;
  SBRDF_PRECISE SBRDF_HIGHP float x1 = w1 / b;
  SBRDF_PRECISE SBRDF_HIGHP float total = 0.0;
  for (SBRDF_HIGHP int q = 0; q <= D; ++q) {
    SBRDF_HIGHP int ex = q - k + 1;
    SBRDF_PRECISE SBRDF_HIGHP float X;
    if (ex == 0) {
      X = log(w1 / w0);
    } else if (ex < 0) {
      X = (sbrdf_integer_power(1.0 / x1, -ex) - sbrdf_integer_power(1.0 / x0, -ex)) / float(ex);
    } else {
      X = (sbrdf_integer_power(x1, ex) - sbrdf_integer_power(x0, ex)) / float(ex);
    }
    total += e[q] * X;
  }
  SBRDF_PRECISE SBRDF_HIGHP float bk = k == 2 ? b * b : b;
  SBRDF_PRECISE SBRDF_HIGHP float closed = total / bk;
  return closed;
}

#endif  // SBRDF_COMMON_GLSL
