// Lyon's lobe: Phong's cos^n rewritten for hardware without pow, as a power of the squared chord.
//
//     lobe(u, n) = max(0, 1 - n (1 - u) / g)^g,   g = 8 here (C++: any power of two, lyon_lobe<G>)
//     lyon:      u = R.V,  coef = 1 / (2 pi I(n)),  I(n) = integral_0^1 lobe(u) u du            (exact)
//     lyon_half: u = N.H,  coef = 1 / (8 pi J(n)),  J(n) = integral_{1/sqrt2}^1 lobe(s) s (2 s^2 - 1) ds
//
// Citation: Lyon 1993, "Phong Shading Reformulation for Hardware Renderer Simplification", Apple
// Technical Report #43.
// GLSL twin of include/schlickbrdf/lyon.hpp (its documentation holds for both; derivations:
// docs/normalization.md section 8).
//
// Parameters: u in [0, 1]; n >= 0, stated accuracy on [1e-3, 1e8]. Support 1 - u < 8 / n.
// Edges: u <= 0 (or NaN) gives 0; u > 1 is treated as 1; n < 0 or NaN behaves like n = 0 (lobe 1);
// n = +infinity like the largest finite n (1 at u = 1, 0 below); every value is in [0, 1].
// GPU note: the lobe, the normalizations and the lobe's density use only + - * / and selects, so
// they equal the C++ float twin bit for bit (docs/parity.md); the draw of u calls log and exp.

#ifndef SBRDF_LYON_GLSL
#define SBRDF_LYON_GLSL

#include "common.glsl"
#include "sampling_math.glsl"

SBRDF_HIGHP float sbrdf_lyon_lobe(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  // lobe_specularity: n <= 0 and NaN -> 0, +infinity -> FLT_MAX, so w * (1 - uc) stays finite.
  // 0.125 = 1 / g exactly: n / g without a divide.
  SBRDF_PRECISE SBRDF_HIGHP float w = sbrdf_lobe_specularity(n) * 0.125;
  SBRDF_PRECISE SBRDF_HIGHP float x = 1.0 - w * (1.0 - uc);
  // The support's edge: beyond 1 - u = 8 / n the lobe is 0 (x^8 of a negative x would not be).
  x = x > 0.0 ? x : 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float x2 = x * x;
  SBRDF_PRECISE SBRDF_HIGHP float x4 = x2 * x2;
  SBRDF_PRECISE SBRDF_HIGHP float x8 = x4 * x4;
  // uc <= 0 (u <= 0 or NaN, which saturate maps to 0) gives 0: x8 may still be > 0 there.
  return uc > 0.0 ? x8 : 0.0;
}

// 1 - 1/sqrt(2): the range of t = 1 - s of the half-vector moment.
SBRDF_CONST SBRDF_HIGHP float sbrdf_lyon_half_t_max = 0.292893218813452475599;
// c_j of J(n) = sum_j c_j M^j, M = 1 - w (1 - 1/sqrt2) (C++: the local array c of lyon_half_moment),
// c_0 first.
SBRDF_CONST SBRDF_HIGHP float sbrdf_lyon_half_series[9] = SBRDF_ARRAY_BEGIN(float, 9)
    0.0280749049265497869915, 0.0238958123732246264598, 0.0199989796699225562457,
    0.0163769731672691169010, 0.0130223592158898489778, 0.00992770416641029302788,
    0.00708557436945598960322, 0.00448853617565247925574, 0.00212915593562530253736 SBRDF_ARRAY_END;

// I(n) = integral_0^1 lobe(u, n) u du: sum_j (9 - j) m^j / 90 (m = 1 - w) for w < 1, x (10 - x) / 90
// (x = 1 / w) above.
SBRDF_HIGHP float sbrdf_lyon_moment(SBRDF_HIGHP float n) {
  // clamp_specularity: n in [1e-6, 1e10], so 1 / w is finite.
  SBRDF_PRECISE SBRDF_HIGHP float w = sbrdf_clamp_specularity(n) * 0.125;
  if (w < 1.0) {
    SBRDF_PRECISE SBRDF_HIGHP float m = 1.0 - w;
    SBRDF_PRECISE SBRDF_HIGHP float s = 1.0;  // Horner: coefficients 1, 2, ..., 9 of m^8, ..., m^0
    for (SBRDF_HIGHP int c = 2; c <= 9; ++c) s = s * m + float(c);
    SBRDF_PRECISE SBRDF_HIGHP float r = s / 90.0;
    return r;
  }
  SBRDF_PRECISE SBRDF_HIGHP float x = 1.0 / w;
  SBRDF_PRECISE SBRDF_HIGHP float r = x * (10.0 - x) / 90.0;
  return r;
}

// Exact normalization of `lyon`: coef(n) = 1 / (2 pi I(n)).
SBRDF_HIGHP float sbrdf_lyon_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / (2.0 * sbrdf_pi_v * sbrdf_lyon_moment(n));
  return coef;
}

// J(n) = integral_{1/sqrt2}^1 lobe(s, n) s (2 s^2 - 1) ds: the series in M for w T0 < 1,
// x (220 - 110 x + 24 x^2 - 2 x^3) / 1980 (x = 1 / w) above.
SBRDF_HIGHP float sbrdf_lyon_half_moment(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float w = sbrdf_clamp_specularity(n) * 0.125;
  SBRDF_PRECISE SBRDF_HIGHP float wt = w * sbrdf_lyon_half_t_max;
  if (wt < 1.0) {
    SBRDF_PRECISE SBRDF_HIGHP float M = 1.0 - wt;
    SBRDF_PRECISE SBRDF_HIGHP float s = sbrdf_lyon_half_series[8];
    for (SBRDF_HIGHP int j = 7; j >= 0; --j) s = s * M + sbrdf_lyon_half_series[j];
    return s;
  }
  SBRDF_PRECISE SBRDF_HIGHP float x = 1.0 / w;
  SBRDF_PRECISE SBRDF_HIGHP float p = ((-2.0 * x + 24.0) * x - 110.0) * x + 220.0;
  SBRDF_PRECISE SBRDF_HIGHP float r = x * p / 1980.0;
  return r;
}

// Exact normalization of `lyon_half`: coef(n) = 1 / (8 pi J(n)).
SBRDF_HIGHP float sbrdf_lyon_half_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = 1.0 / (8.0 * sbrdf_pi_v * sbrdf_lyon_half_moment(n));
  return coef;
}

// ---- detail (C++ namespace schlickbrdf::detail) ----

// y below which a draw has density 0 (an invalid sample): 2^-12 = sqrt(FLT_EPSILON) (C++ lyon_min_base).
SBRDF_CONST SBRDF_HIGHP float sbrdf_lyon_min_base = 0.000244140625;

// D / w of the lobe's u-distribution: sum_{j=0}^{8} m^j (m = 1 - w) for w < 1, 1 / w above.
SBRDF_HIGHP float sbrdf_lyon_mass_over_w(SBRDF_HIGHP float w) {
  if (w < 1.0) {
    SBRDF_PRECISE SBRDF_HIGHP float m = 1.0 - w;
    SBRDF_PRECISE SBRDF_HIGHP float s = 1.0;
    for (SBRDF_HIGHP int j = 1; j <= 8; ++j) s = s * m + 1.0;
    return s;
  }
  SBRDF_PRECISE SBRDF_HIGHP float r = 1.0 / w;
  return r;
}

// Importance sampling of the lobe cosine (C++: the same functions in the lobe's header): exact
// inversion of the CDF y^9, y = 1 - w (1 - u); p = y^9 = x + (1 - x) m^9, e = 1 - p = (1 - x) D.
sbrdf_lobe_sample sbrdf_lyon_sample_lobe(SBRDF_HIGHP float xi, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float x = sbrdf_saturate(xi);
  SBRDF_PRECISE SBRDF_HIGHP float w = sbrdf_clamp_specularity(n) * 0.125;
  SBRDF_HIGHP float mass = sbrdf_lyon_mass_over_w(w);  // D / w
  SBRDF_PRECISE SBRDF_HIGHP float m_in = 1.0 - w;
  SBRDF_HIGHP float m = w < 1.0 ? m_in : 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float m2 = m * m;
  SBRDF_PRECISE SBRDF_HIGHP float m4 = m2 * m2;
  SBRDF_PRECISE SBRDF_HIGHP float m9 = m4 * m4 * m;
  SBRDF_PRECISE SBRDF_HIGHP float D_in = w * mass;
  SBRDF_HIGHP float D = w < 1.0 ? D_in : 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float e = (1.0 - x) * D;
  SBRDF_PRECISE SBRDF_HIGHP float p_sum = x + (1.0 - x) * m9;
  // p floored at FLT_MIN so that log(p) is finite (x = 0 with m = 0: p = 0, the support's edge).
  const SBRDF_HIGHP float lo = sbrdf_float_min;
  SBRDF_HIGHP float p = p_sum > lo ? p_sum : lo;
  // ln p = 2 atanh(z), z = -e / (2 - e) from e (p - 1 would keep only p's rounding near 1).
  SBRDF_PRECISE SBRDF_HIGHP float z = -e / (2.0 - e);
  SBRDF_PRECISE SBRDF_HIGHP float log_series = 2.0 * z * sbrdf_atanh_series(z);
  SBRDF_PRECISE SBRDF_HIGHP float log_direct = log(p);
  SBRDF_HIGHP float log_p = -z < sbrdf_sampling_series_limit ? log_series : log_direct;
  SBRDF_PRECISE SBRDF_HIGHP float s = log_p / 9.0;
  SBRDF_PRECISE SBRDF_HIGHP float omy = -s * sbrdf_exprel(s);
  SBRDF_PRECISE SBRDF_HIGHP float y_series = 1.0 - omy;
  SBRDF_PRECISE SBRDF_HIGHP float y_exp = exp(s);
  SBRDF_HIGHP float y = s < -sbrdf_sampling_series_limit ? y_exp : y_series;
  SBRDF_PRECISE SBRDF_HIGHP float t_q = omy / w;
  SBRDF_HIGHP float t = t_q < 1.0 ? t_q : 1.0;  // t <= min(1, 1 / w); held where the quotient's rounding passed 1
  SBRDF_PRECISE SBRDF_HIGHP float u = 1.0 - t;
  SBRDF_PRECISE SBRDF_HIGHP float y2 = y * y;
  SBRDF_PRECISE SBRDF_HIGHP float y4 = y2 * y2;
  SBRDF_PRECISE SBRDF_HIGHP float ratio = mass / 9.0;
  SBRDF_PRECISE SBRDF_HIGHP float density_y = y4 * y4 / ratio;
  // invalid (density 0) next to the support's edge, where u cannot give y back (C++ lyon_min_base)
  SBRDF_HIGHP float density = y < sbrdf_lyon_min_base ? 0.0 : density_y;
  return sbrdf_finish_lobe_sample(u, t, density, ratio);
}

SBRDF_HIGHP float sbrdf_lyon_lobe_pdf(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  SBRDF_PRECISE SBRDF_HIGHP float ratio = sbrdf_lyon_mass_over_w(nc * 0.125) / 9.0;
  SBRDF_PRECISE SBRDF_HIGHP float d = sbrdf_lyon_lobe(u, nc) / ratio;
  return d;
}

#endif  // SBRDF_LYON_GLSL
