// The arithmetic the lobes' importance samplers share: the series that replace the cancelling
// exp(x) - 1 and ln(1 + x), the linear second-stage warp of the rational lobes, their two
// closed-form proposals, and the result type sbrdf_lobe_sample. GLSL twin of
// include/schlickbrdf/detail/sampling_math.hpp (its documentation holds for both).

#ifndef SBRDF_SAMPLING_MATH_GLSL
#define SBRDF_SAMPLING_MATH_GLSL

#include "common.glsl"

// One draw of the lobe cosine.
struct sbrdf_lobe_sample {
  SBRDF_HIGHP float cos_theta;  // u, the lobe cosine (R.L or N.H), in [0, 1]
  SBRDF_HIGHP float sin_theta;  // sqrt(1 - u^2)
  SBRDF_HIGHP float density;    // p(u) per du
  SBRDF_HIGHP float ratio;      // lobe(u, n) / p(u)
};

// Builds a sbrdf_lobe_sample field by field (HLSL has no struct constructors; GLSL and HLSL share this).
sbrdf_lobe_sample sbrdf_make_lobe_sample(SBRDF_HIGHP float cos_theta, SBRDF_HIGHP float sin_theta, SBRDF_HIGHP float density, SBRDF_HIGHP float ratio) {
  sbrdf_lobe_sample r;
  r.cos_theta = cos_theta;
  r.sin_theta = sin_theta;
  r.density = density;
  r.ratio = ratio;
  return r;
}

// ---- detail (C++ namespace schlickbrdf::detail) ----

// |argument| below which the series replace exp(x) - 1 and ln(1 + x) (see sampling.hpp).
SBRDF_CONST SBRDF_HIGHP float sbrdf_sampling_series_limit = 0.5;
// Fixed term counts of the series for float (C++ exprel_terms(24), atanh_series_terms(24)): the
// remainder at |argument| = 1/2 is below eps/8 of the sum.
SBRDF_CONST SBRDF_HIGHP int sbrdf_exprel_terms = 9;
SBRDF_CONST SBRDF_HIGHP int sbrdf_atanh_series_terms = 12;

// (exp(x) - 1) / x, 1 at x = 0.
SBRDF_HIGHP float sbrdf_exprel(SBRDF_HIGHP float x) {
  SBRDF_HIGHP float ax = x < 0.0 ? -x : x;
  if (ax < sbrdf_sampling_series_limit) {
    SBRDF_PRECISE SBRDF_HIGHP float term = 1.0;
    SBRDF_PRECISE SBRDF_HIGHP float sum = 1.0;
    for (SBRDF_HIGHP int k = 1; k < sbrdf_exprel_terms; ++k) {
      term = term * x / float(k + 1);
      sum = sum + term;
    }
    return sum;
  }
  SBRDF_PRECISE SBRDF_HIGHP float r = (exp(x) - 1.0) / x;
  return r;
}

// atanh(z) / z for |z| < 1/2.
SBRDF_HIGHP float sbrdf_atanh_series(SBRDF_HIGHP float z) {
  SBRDF_PRECISE SBRDF_HIGHP float z2 = z * z;
  SBRDF_PRECISE SBRDF_HIGHP float power = 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float sum = 1.0;
  for (SBRDF_HIGHP int k = 1; k < sbrdf_atanh_series_terms; ++k) {
    power = power * z2;
    SBRDF_PRECISE SBRDF_HIGHP float term = power / float(2 * k + 1);
    sum = sum + term;
  }
  return sum;
}

// ln(p / q) for p, q > 0, accurate also when p / q is near 1.
SBRDF_HIGHP float sbrdf_log_ratio(SBRDF_HIGHP float p, SBRDF_HIGHP float q) {
  SBRDF_PRECISE SBRDF_HIGHP float z = (p - q) / (p + q);
  SBRDF_HIGHP float az = z < 0.0 ? -z : z;
  SBRDF_PRECISE SBRDF_HIGHP float series = 2.0 * z * sbrdf_atanh_series(z);
  SBRDF_PRECISE SBRDF_HIGHP float direct = log(p / q);
  return az < sbrdf_sampling_series_limit ? series : direct;
}

struct sbrdf_unit_draw {
  SBRDF_HIGHP float v;
  SBRDF_HIGHP float omv;  // 1 - v
};

// Builds a sbrdf_unit_draw field by field (HLSL has no struct constructors; GLSL and HLSL share this).
sbrdf_unit_draw sbrdf_make_unit_draw(SBRDF_HIGHP float v, SBRDF_HIGHP float omv) {
  sbrdf_unit_draw r;
  r.v = v;
  r.omv = omv;
  return r;
}

// v on [0, 1] with the density lambda + 2 (1 - lambda) v.
sbrdf_unit_draw sbrdf_linear_warp(SBRDF_HIGHP float x, SBRDF_HIGHP float lambda) {
  SBRDF_PRECISE SBRDF_HIGHP float oml = 1.0 - lambda;
  SBRDF_PRECISE SBRDF_HIGHP float den = lambda + sqrt(lambda * lambda + 4.0 * oml * x);
  SBRDF_PRECISE SBRDF_HIGHP float q = 2.0 * x / den;
  SBRDF_HIGHP float v = den > 0.0 ? q : 0.0;
  v = v < 1.0 ? v : 1.0;  // the quotient exceeded 1 by one rounding at x = 1
  SBRDF_PRECISE SBRDF_HIGHP float omv = (1.0 - x) / (oml * (1.0 + v) + lambda);
  return sbrdf_make_unit_draw(v, omv);
}

SBRDF_HIGHP float sbrdf_linear_warp_density(SBRDF_HIGHP float v, SBRDF_HIGHP float lambda) {
  SBRDF_PRECISE SBRDF_HIGHP float d = lambda + 2.0 * (1.0 - lambda) * v;
  return d;
}

struct sbrdf_proposal_draw {
  SBRDF_HIGHP float u;
  SBRDF_HIGHP float omu;  // 1 - u
  SBRDF_HIGHP float w;    // n (1 - u) + C u
  SBRDF_HIGHP float k;    // q(u) = k / w or k / w^2
};

// Builds a sbrdf_proposal_draw field by field (HLSL has no struct constructors; GLSL and HLSL share this).
sbrdf_proposal_draw sbrdf_make_proposal_draw(SBRDF_HIGHP float u, SBRDF_HIGHP float omu, SBRDF_HIGHP float w, SBRDF_HIGHP float k) {
  sbrdf_proposal_draw r;
  r.u = u;
  r.omu = omu;
  r.w = w;
  r.k = k;
  return r;
}

// q(u) = n C / w^2 (docs/sampling.md, the cheap proposal).
sbrdf_proposal_draw sbrdf_inverse_square_draw(SBRDF_HIGHP float v, SBRDF_HIGHP float omv, SBRDF_HIGHP float n, SBRDF_HIGHP float C) {
  SBRDF_PRECISE SBRDF_HIGHP float d = C * omv + v * n;
  SBRDF_PRECISE SBRDF_HIGHP float u = v * n / d;
  SBRDF_PRECISE SBRDF_HIGHP float omu = C * omv / d;
  SBRDF_PRECISE SBRDF_HIGHP float w = n * omu + C * u;
  SBRDF_PRECISE SBRDF_HIGHP float k = n * C;
  return sbrdf_make_proposal_draw(u, omu, w, k);
}

// q(u) = k / w, k = (C - n) / l, l = ln(C / n). exp(v l) from exp() where v l < -1/2, where
// 1 + v l exprel(v l) cancels (sampling.hpp).
sbrdf_proposal_draw sbrdf_inverse_linear_draw(SBRDF_HIGHP float v, SBRDF_HIGHP float omv, SBRDF_HIGHP float n, SBRDF_HIGHP float C, SBRDF_HIGHP float l) {
  SBRDF_HIGHP float e1 = sbrdf_exprel(l);
  SBRDF_PRECISE SBRDF_HIGHP float vl = v * l;
  SBRDF_HIGHP float ev = sbrdf_exprel(vl);
  SBRDF_PRECISE SBRDF_HIGHP float oml = omv * l;
  SBRDF_HIGHP float eo = sbrdf_exprel(oml);
  SBRDF_HIGHP float evl_direct = exp(vl);
  SBRDF_PRECISE SBRDF_HIGHP float evl_sum = 1.0 + vl * ev;
  SBRDF_HIGHP float evl = vl < -sbrdf_sampling_series_limit ? evl_direct : evl_sum;
  SBRDF_PRECISE SBRDF_HIGHP float omu = omv * evl * eo / e1;
  SBRDF_PRECISE SBRDF_HIGHP float u_near_one = 1.0 - omu;  // <= 1 exactly (the quotient left [0, 1] there)
  SBRDF_PRECISE SBRDF_HIGHP float u_quotient = v * ev / e1;
  SBRDF_HIGHP float u = omu < 0.5 ? u_near_one : u_quotient;
  SBRDF_PRECISE SBRDF_HIGHP float w = n * omu + C * u;
  SBRDF_PRECISE SBRDF_HIGHP float k = (C - n) / l;
  return sbrdf_make_proposal_draw(u, omu, w, k);
}

// u in [0, 1] by construction for every draw that ends here (sampling.hpp).
sbrdf_lobe_sample sbrdf_finish_lobe_sample(SBRDF_HIGHP float u, SBRDF_HIGHP float omu, SBRDF_HIGHP float density, SBRDF_HIGHP float ratio) {
  SBRDF_PRECISE SBRDF_HIGHP float s = sqrt(omu * (1.0 + u));
  return sbrdf_make_lobe_sample(u, s, density, ratio);
}

#endif  // SBRDF_SAMPLING_MATH_GLSL
