// Three-quadratic lobe: a piecewise-quadratic approximation of Phong's lobe in the lobe angle, on
// three intervals (the paper attributes it to Bishop).
//
//     alpha = acos(u),   a = (n + 5.6) / (n (0.09 n + 5.2)),   b = (n + 65) / (5 n + 31.7)
//     lobe(u, n) = 1 - alpha^2 / (a b)               for alpha < a
//                  (alpha - b)^2 / (b (b - a))       for a <= alpha < b
//                  0                                 for alpha >= b
//     kuijk_blake:      u = R.V,   kuijk_blake_half: u = N.H;   coef(n) E(n) = 1 at normal incidence
//
// C^1 at a and b, peak lobe(1, n) = 1; as n -> infinity a -> 0 and b -> 0.2 (no delta: coef tends
// to a constant); the support is cut at the horizon for n below 2.22.
// Citation: Kuijk and Blake 1989, "Faster Phong Shading via Angular Interpolation", Computer
// Graphics Forum 8(4), constants as corrected by Kuijk in comp.graphics.research, 1991.
// GLSL twin of include/schlickbrdf/kuijk_blake.hpp (derivations there and in
// docs/normalization.md, section 9).
//
// Parameters: u in [0, 1]; n clamped into [specularity_min, specularity_max], then up to
// n_min = 0.629186262923246772552 (the root of a(n) = b(n); below it the middle interval would
// have negative length): every n <= n_min gives the same model.
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1; n < 0, NaN and n <= n_min behave like
// n_min, n above 1e10 like 1e10. alpha comes from sbrdf_acos_poly (2.2e-8 absolute), as in C++
// float, because the driver's acos is off by 1.56e-4 near 1 (docs/gpu-precision.md).
// GPU note: the lobe, its normalizations and sbrdf_kuijk_blake_lobe_pdf use only + - * / sqrt and
// selects (0 ULP against C++ float built with -ffp-contract=off); the sampler calls sin and cos.

#ifndef SBRDF_KUIJK_BLAKE_GLSL
#define SBRDF_KUIJK_BLAKE_GLSL

#include "common.glsl"
#include "sampling_math.glsl"

// ---- detail (C++ namespace schlickbrdf::detail) ----

// n_min: the positive root of 0.09 n^3 + 6.05 n^2 + 278.3 n - 177.52 (a(n) = b(n)).
SBRDF_CONST SBRDF_HIGHP float sbrdf_kuijk_blake_n_min = 0.629186262923246772552;
// pi^2 / 8 - 1/2 = integral_0^{pi/2} alpha^2 sin(2 alpha) d alpha: J for a >= pi/2.
SBRDF_CONST SBRDF_HIGHP float sbrdf_kuijk_blake_full_moment = 0.733700550136169827354;
// Terms of sbrdf_kuijk_blake_series in float (C++ detail::kuijk_blake_terms(24)): the first
// omitted term is below eps / 8 of the sum for arguments below pi/2.
SBRDF_CONST SBRDF_HIGHP int sbrdf_kuijk_blake_terms = 8;

struct sbrdf_kuijk_blake_breaks {
  SBRDF_HIGHP float a;  // end of the inner quadratic
  SBRDF_HIGHP float b;  // end of the support
};

// Builds a sbrdf_kuijk_blake_breaks field by field (HLSL has no struct constructors; GLSL and HLSL share this).
sbrdf_kuijk_blake_breaks sbrdf_make_kuijk_blake_breaks(SBRDF_HIGHP float a, SBRDF_HIGHP float b) {
  sbrdf_kuijk_blake_breaks r;
  r.a = a;
  r.b = b;
  return r;
}

// a and b of the clamped n (clamp_specularity, then up to n_min); a held at b.
sbrdf_kuijk_blake_breaks sbrdf_kuijk_blake_ab(SBRDF_HIGHP float n) {
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  nc = nc > sbrdf_kuijk_blake_n_min ? nc : sbrdf_kuijk_blake_n_min;
  SBRDF_PRECISE SBRDF_HIGHP float a = (nc + 5.6) / (nc * (0.09 * nc + 5.2));
  SBRDF_PRECISE SBRDF_HIGHP float b = (nc + 65.0) / (5.0 * nc + 31.7);
  SBRDF_HIGHP float ah = a < b ? a : b;  // n within a rounding of n_min
  return sbrdf_make_kuijk_blake_breaks(ah, b);
}

// The integrals J is made of at one argument x in [0, pi/2), from the Taylor series
// f_j = (-2x)^(2j) / (2j+1)! (C++: detail::kuijk_blake_sums, with the meaning of each member).
struct sbrdf_kuijk_blake_sums {
  SBRDF_HIGHP float s0;
  SBRDF_HIGHP float s1;
  SBRDF_HIGHP float s2;
  SBRDF_HIGHP float w;
  SBRDF_HIGHP float uc;
  SBRDF_HIGHP float us;
  SBRDF_HIGHP float sin2;
  SBRDF_HIGHP float cos2;
};

// Builds a sbrdf_kuijk_blake_sums field by field (HLSL has no struct constructors; GLSL and HLSL share this).
sbrdf_kuijk_blake_sums sbrdf_make_kuijk_blake_sums(SBRDF_HIGHP float s0, SBRDF_HIGHP float s1, SBRDF_HIGHP float s2, SBRDF_HIGHP float w, SBRDF_HIGHP float uc, SBRDF_HIGHP float us, SBRDF_HIGHP float sin2, SBRDF_HIGHP float cos2) {
  sbrdf_kuijk_blake_sums r;
  r.s0 = s0;
  r.s1 = s1;
  r.s2 = s2;
  r.w = w;
  r.uc = uc;
  r.us = us;
  r.sin2 = sin2;
  r.cos2 = cos2;
  return r;
}

sbrdf_kuijk_blake_sums sbrdf_kuijk_blake_series(SBRDF_HIGHP float x) {
  SBRDF_PRECISE SBRDF_HIGHP float z = -(2.0 * x) * (2.0 * x);
  SBRDF_PRECISE SBRDF_HIGHP float f = 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float s0 = 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float s1 = 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float s2 = 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float w = 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float uc = 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float us = 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float sn = 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float cs = 0.0;
  for (SBRDF_HIGHP int j = 0; j < sbrdf_kuijk_blake_terms; ++j) {
    SBRDF_HIGHP float k = float(2 * j);
    s0 = s0 + f / (k + 2.0);
    s1 = s1 + f / (k + 3.0);
    s2 = s2 + f / (k + 4.0);
    w = w + f / ((k + 2.0) * (k + 4.0));
    uc = uc + f / ((k + 2.0) * (k + 3.0));
    us = us + f / ((k + 2.0) * (k + 3.0) * (k + 4.0));
    sn = sn + f;
    cs = cs + f * (k + 1.0);
    f = f * z / ((k + 2.0) * (k + 3.0));
  }
  SBRDF_PRECISE SBRDF_HIGHP float x2 = x * x;
  SBRDF_PRECISE SBRDF_HIGHP float r0 = 2.0 * x2 * s0;
  SBRDF_PRECISE SBRDF_HIGHP float r1 = 2.0 * x2 * x * s1;
  SBRDF_PRECISE SBRDF_HIGHP float r2 = 2.0 * x2 * x2 * s2;
  SBRDF_PRECISE SBRDF_HIGHP float rw = 4.0 * x2 * x2 * w;
  SBRDF_PRECISE SBRDF_HIGHP float rc = 2.0 * x2 * x * uc;
  SBRDF_PRECISE SBRDF_HIGHP float rs = 4.0 * x2 * x2 * us;
  SBRDF_PRECISE SBRDF_HIGHP float rn = 2.0 * x * sn;
  return sbrdf_make_kuijk_blake_sums(r0, r1, r2, rw, rc, rs, rn, cs);
}

// J(a, b) = integral_0^{pi/2} lobe(alpha) sin(2 alpha) d alpha for breakpoints a <= b.
SBRDF_HIGHP float sbrdf_kuijk_blake_moment(SBRDF_HIGHP float a, SBRDF_HIGHP float b) {
  const SBRDF_HIGHP float half_pi = 0.5 * sbrdf_pi_v;
  SBRDF_PRECISE SBRDF_HIGHP float ab = a * b;
  if (a >= half_pi) {
    SBRDF_PRECISE SBRDF_HIGHP float full = (ab - sbrdf_kuijk_blake_full_moment) / ab;
    return full;
  }
  sbrdf_kuijk_blake_sums A = sbrdf_kuijk_blake_series(a);
  SBRDF_PRECISE SBRDF_HIGHP float d = b - a;
  SBRDF_PRECISE SBRDF_HIGHP float bd = b * d;
  SBRDF_PRECISE SBRDF_HIGHP float p1 = (d * a * A.s0 + A.w) / ab;
  SBRDF_PRECISE SBRDF_HIGHP float p2;
  if (b >= half_pi) {
    SBRDF_PRECISE SBRDF_HIGHP float h = half_pi - a;
    SBRDF_PRECISE SBRDF_HIGHP float s0 = b - half_pi;
    sbrdf_kuijk_blake_sums H = sbrdf_kuijk_blake_series(h);
    p2 = (H.s2 + 2.0 * s0 * H.s1 + s0 * s0 * H.s0) / bd;
  } else {
    sbrdf_kuijk_blake_sums D = sbrdf_kuijk_blake_series(d);
    p2 = (A.sin2 * D.uc + A.cos2 * D.us) / bd;
  }
  SBRDF_PRECISE SBRDF_HIGHP float J = p1 + p2;
  return J;
}

// ---- end of detail ----

SBRDF_HIGHP float sbrdf_kuijk_blake_lobe(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  SBRDF_HIGHP float alpha = sbrdf_lobe_acos(uc);
  sbrdf_kuijk_blake_breaks br = sbrdf_kuijk_blake_ab(n);
  SBRDF_PRECISE SBRDF_HIGHP float inner = 1.0 - alpha * alpha / (br.a * br.b);
  SBRDF_PRECISE SBRDF_HIGHP float e = alpha - br.b;
  // b - a floored: 0 at n = n_min, where the middle interval is empty and never selected.
  SBRDF_PRECISE SBRDF_HIGHP float outer = e * e / (br.b * sbrdf_floor_denominator(br.b - br.a));
  SBRDF_HIGHP float value = alpha < br.a ? inner : alpha < br.b ? outer : 0.0;
  return uc > 0.0 ? value : 0.0;
}

// Normal-incidence energy of `kuijk_blake` (coef = 1): pi J(a, b).
SBRDF_HIGHP float sbrdf_kuijk_blake_energy(SBRDF_HIGHP float n) {
  sbrdf_kuijk_blake_breaks br = sbrdf_kuijk_blake_ab(n);
  SBRDF_PRECISE SBRDF_HIGHP float E = sbrdf_pi_v * sbrdf_kuijk_blake_moment(br.a, br.b);
  return E;
}

// Normal-incidence energy of `kuijk_blake_half` (coef = 1): pi J(2a, 2b).
SBRDF_HIGHP float sbrdf_kuijk_blake_half_energy(SBRDF_HIGHP float n) {
  sbrdf_kuijk_blake_breaks br = sbrdf_kuijk_blake_ab(n);
  SBRDF_PRECISE SBRDF_HIGHP float E = sbrdf_pi_v * sbrdf_kuijk_blake_moment(2.0 * br.a, 2.0 * br.b);
  return E;
}

// Exact normalization of `kuijk_blake`: 1 / E(n).
SBRDF_HIGHP float sbrdf_kuijk_blake_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / sbrdf_kuijk_blake_energy(n);
  return coef;
}

// Exact normalization of `kuijk_blake_half`: 1 / E(n).
SBRDF_HIGHP float sbrdf_kuijk_blake_half_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / sbrdf_kuijk_blake_half_energy(n);
  return coef;
}

// ---- detail: the proposal of the lobe angle (C++: detail::kuijk_blake_proposal) ----

// Relative width of the band below b1 where neither the sampler nor the pdf puts density (float:
// 2^-12; C++ detail::kuijk_blake_end_band says why).
SBRDF_CONST SBRDF_HIGHP float sbrdf_kuijk_blake_end_band = 0.000244140625;

struct sbrdf_kuijk_blake_proposal {
  SBRDF_HIGHP float a;
  SBRDF_HIGHP float b;
  SBRDF_HIGHP float a1;    // min(a, pi/2)
  SBRDF_HIGHP float b1;    // min(b, pi/2)
  SBRDF_HIGHP float la;    // lobe(a) = (b - a) / b
  SBRDF_HIGHP float m1;    // integral_0^{a1} alpha (1 - alpha^2 / (a b)) d alpha
  SBRDF_HIGHP float m2;    // scale span (c0 + c1) / 4
  SBRDF_HIGHP float span;  // b1^2 - a1^2
  SBRDF_HIGHP float c0;    // b^2 - a1^2
  SBRDF_HIGHP float c1;    // b^2 - b1^2
  SBRDF_HIGHP float scale; // la / (b^2 - a^2): q(alpha) / alpha = scale (b^2 - alpha^2) on the outer piece
  SBRDF_HIGHP float end;   // where the support ends: b1 less the end band where b < pi/2, else b1
};

// Builds a sbrdf_kuijk_blake_proposal field by field (HLSL has no struct constructors; GLSL and HLSL share this).
sbrdf_kuijk_blake_proposal sbrdf_make_kuijk_blake_proposal(SBRDF_HIGHP float a, SBRDF_HIGHP float b, SBRDF_HIGHP float a1, SBRDF_HIGHP float b1, SBRDF_HIGHP float la, SBRDF_HIGHP float m1, SBRDF_HIGHP float m2, SBRDF_HIGHP float span, SBRDF_HIGHP float c0, SBRDF_HIGHP float c1, SBRDF_HIGHP float scale, SBRDF_HIGHP float end) {
  sbrdf_kuijk_blake_proposal r;
  r.a = a;
  r.b = b;
  r.a1 = a1;
  r.b1 = b1;
  r.la = la;
  r.m1 = m1;
  r.m2 = m2;
  r.span = span;
  r.c0 = c0;
  r.c1 = c1;
  r.scale = scale;
  r.end = end;
  return r;
}

sbrdf_kuijk_blake_proposal sbrdf_kuijk_blake_proposal_of(SBRDF_HIGHP float n) {
  const SBRDF_HIGHP float half_pi = 0.5 * sbrdf_pi_v;
  sbrdf_kuijk_blake_breaks br = sbrdf_kuijk_blake_ab(n);
  SBRDF_HIGHP float a1 = br.a < half_pi ? br.a : half_pi;
  SBRDF_HIGHP float b1 = br.b < half_pi ? br.b : half_pi;
  SBRDF_PRECISE SBRDF_HIGHP float y1 = a1 * a1;
  SBRDF_PRECISE SBRDF_HIGHP float m1 = 0.5 * y1 - 0.25 * y1 * y1 / (br.a * br.b);
  SBRDF_PRECISE SBRDF_HIGHP float la = (br.b - br.a) / br.b;
  SBRDF_PRECISE SBRDF_HIGHP float span = (b1 - a1) * (b1 + a1);  // 0 where the outer piece is beyond the horizon
  SBRDF_PRECISE SBRDF_HIGHP float c0 = (br.b - a1) * (br.b + a1);
  SBRDF_PRECISE SBRDF_HIGHP float c1 = (br.b - b1) * (br.b + b1);
  SBRDF_PRECISE SBRDF_HIGHP float scale = la / sbrdf_floor_denominator((br.b - br.a) * (br.b + br.a));
  SBRDF_PRECISE SBRDF_HIGHP float m2 = 0.25 * scale * span * (c0 + c1);
  // The band only where the outer piece reaches b (C++: kuijk_blake_proposal_of says why).
  SBRDF_PRECISE SBRDF_HIGHP float banded = b1 - b1 * sbrdf_kuijk_blake_end_band;
  SBRDF_HIGHP float end = br.b < half_pi ? banded : b1;
  return sbrdf_make_kuijk_blake_proposal(br.a, br.b, a1, b1, la, m1, m2, span, c0, c1, scale, end);
}

// ---- end of detail ----

// Importance sampling of the lobe cosine (C++: the same functions in the lobe's header, where
// the method is derived): q(alpha) = alpha lobe(alpha) below a (alpha^2 from one sqrt),
// alpha lobe(a) (b^2 - alpha^2) / (b^2 - a^2) from a to b (linear in alpha^2, one sqrt);
// p = (alpha / sin alpha) q / (alpha Z).
sbrdf_lobe_sample sbrdf_kuijk_blake_sample_lobe(SBRDF_HIGHP float xi, SBRDF_HIGHP float n) {
  sbrdf_kuijk_blake_proposal p = sbrdf_kuijk_blake_proposal_of(n);
  SBRDF_HIGHP float x = sbrdf_saturate(xi);
  SBRDF_PRECISE SBRDF_HIGHP float Z = p.m1 + p.m2;
  SBRDF_PRECISE SBRDF_HIGHP float t = x * Z;
  SBRDF_PRECISE SBRDF_HIGHP float ab = p.a * p.b;
  SBRDF_HIGHP float alpha;
  SBRDF_HIGHP float level;
  // One decision for the piece, used by every select below (C++ says why).
  bool inner_piece = t <= p.m1;
  if (inner_piece) {
    SBRDF_PRECISE SBRDF_HIGHP float y = 4.0 * t / (1.0 + sqrt(sbrdf_nonnegative(1.0 - 4.0 * t / ab)));
    SBRDF_PRECISE SBRDF_HIGHP float root = sqrt(y);
    alpha = root < p.a1 ? root : p.a1;
    level = 1.0;
  } else {
    SBRDF_PRECISE SBRDF_HIGHP float vq = (t - p.m1) / p.m2;  // m2 > 0 here: t > m1
    SBRDF_HIGHP float v = vq < 1.0 ? vq : 1.0;
    // s = alpha^2 = a1^2 + v span (c0 + c1) / (c0 + c), c^2 = (1 - v) c0^2 + v c1^2 (no
    // cancellation where alpha is small).
    SBRDF_PRECISE SBRDF_HIGHP float c = sqrt((1.0 - v) * p.c0 * p.c0 + v * p.c1 * p.c1);
    SBRDF_PRECISE SBRDF_HIGHP float root = sqrt(p.a1 * p.a1 + v * p.span * (p.c0 + p.c1) / sbrdf_floor_denominator(p.c0 + c));
    alpha = root;
    SBRDF_PRECISE SBRDF_HIGHP float lv = p.scale * (p.b - alpha) * (p.b + alpha);
    level = lv;
  }
  SBRDF_PRECISE SBRDF_HIGHP float s = sin(alpha);
  SBRDF_PRECISE SBRDF_HIGHP float rq = alpha / s;
  SBRDF_HIGHP float r = s > 0.0 ? rq : 1.0;  // alpha / sin(alpha) -> 1 at alpha = 0
  SBRDF_PRECISE SBRDF_HIGHP float inner = 1.0 - alpha * alpha / ab;
  SBRDF_PRECISE SBRDF_HIGHP float e = alpha - p.b;
  SBRDF_PRECISE SBRDF_HIGHP float outer = e * e / (p.b * sbrdf_floor_denominator(p.b - p.a));
  SBRDF_HIGHP float lobe = inner_piece ? inner : outer;
  SBRDF_HIGHP float q = inner_piece ? inner : alpha < p.end ? level : 0.0;  // q(alpha) / alpha
  SBRDF_PRECISE SBRDF_HIGHP float density = r * q / Z;
  SBRDF_PRECISE SBRDF_HIGHP float ratio = Z * lobe / (sbrdf_floor_denominator(q) * r);
  SBRDF_PRECISE SBRDF_HIGHP float cu = cos(alpha);
  SBRDF_HIGHP float u = sbrdf_saturate(cu);  // cos(float(pi/2)) = -4.4e-8: held at 0
  return sbrdf_make_lobe_sample(u, s, density, ratio);
}

// Density of sbrdf_kuijk_blake_sample_lobe's u: (alpha / sin alpha) q(alpha) / (alpha Z) at
// alpha = acos(u).
SBRDF_HIGHP float sbrdf_kuijk_blake_lobe_pdf(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  sbrdf_kuijk_blake_proposal p = sbrdf_kuijk_blake_proposal_of(n);
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  SBRDF_HIGHP float alpha = sbrdf_lobe_acos(uc);
  SBRDF_PRECISE SBRDF_HIGHP float s = sqrt((1.0 - uc) * (1.0 + uc));
  SBRDF_PRECISE SBRDF_HIGHP float Z = p.m1 + p.m2;
  SBRDF_PRECISE SBRDF_HIGHP float rq = alpha / s;
  SBRDF_HIGHP float r = s > 0.0 ? rq : 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float inner = 1.0 - alpha * alpha / (p.a * p.b);
  SBRDF_PRECISE SBRDF_HIGHP float outer = p.scale * (p.b - alpha) * (p.b + alpha);
  SBRDF_HIGHP float q = alpha < p.a1 ? inner : alpha < p.end ? outer : 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float density = r * q / Z;
  return uc > 0.0 ? density : 0.0;
}

#endif  // SBRDF_KUIJK_BLAKE_GLSL
