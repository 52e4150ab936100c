// The arithmetic the lobes' importance samplers share: the series that replace the cancelling
// exp(x) - 1 and ln(1 + x), the linear second-stage warp of the rational lobes, their two
// closed-form proposals, and the result type sbrdf_lobe_sample. GLSL twin of
// include/schlickbrdf/detail/sampling_math.hpp (its documentation holds for both).

#ifndef SBRDF_SAMPLING_MATH_GLSL
#define SBRDF_SAMPLING_MATH_GLSL

#include "common.glsl"

// One draw of the lobe cosine.
struct sbrdf_lobe_sample {
  float cos_theta;  // u, the lobe cosine (R.L or N.H), in [0, 1]
  float sin_theta;  // sqrt(1 - u^2)
  float density;    // p(u) per du
  float ratio;      // lobe(u, n) / p(u)
};

// ---- detail (C++ namespace schlickbrdf::detail) ----

// |argument| below which the series replace exp(x) - 1 and ln(1 + x) (see sampling.hpp).
const float sbrdf_sampling_series_limit = 0.5;
// Fixed term counts of the series for float (C++ exprel_terms(24), atanh_series_terms(24)): the
// remainder at |argument| = 1/2 is below eps/8 of the sum.
const int sbrdf_exprel_terms = 9;
const int sbrdf_atanh_series_terms = 12;

// (exp(x) - 1) / x, 1 at x = 0.
float sbrdf_exprel(float x) {
  float ax = x < 0.0 ? -x : x;
  if (ax < sbrdf_sampling_series_limit) {
    SBRDF_PRECISE float term = 1.0;
    SBRDF_PRECISE float sum = 1.0;
    for (int k = 1; k < sbrdf_exprel_terms; ++k) {
      term = term * x / float(k + 1);
      sum = sum + term;
    }
    return sum;
  }
  SBRDF_PRECISE float r = (exp(x) - 1.0) / x;
  return r;
}

// atanh(z) / z for |z| < 1/2.
float sbrdf_atanh_series(float z) {
  SBRDF_PRECISE float z2 = z * z;
  SBRDF_PRECISE float power = 1.0;
  SBRDF_PRECISE float sum = 1.0;
  for (int k = 1; k < sbrdf_atanh_series_terms; ++k) {
    power = power * z2;
    SBRDF_PRECISE float term = power / float(2 * k + 1);
    sum = sum + term;
  }
  return sum;
}

// ln(p / q) for p, q > 0, accurate also when p / q is near 1.
float sbrdf_log_ratio(float p, float q) {
  SBRDF_PRECISE float z = (p - q) / (p + q);
  float az = z < 0.0 ? -z : z;
  SBRDF_PRECISE float series = 2.0 * z * sbrdf_atanh_series(z);
  SBRDF_PRECISE float direct = log(p / q);
  return az < sbrdf_sampling_series_limit ? series : direct;
}

struct sbrdf_unit_draw {
  float v;
  float omv;  // 1 - v
};

// v on [0, 1] with the density lambda + 2 (1 - lambda) v.
sbrdf_unit_draw sbrdf_linear_warp(float x, float lambda) {
  SBRDF_PRECISE float oml = 1.0 - lambda;
  SBRDF_PRECISE float den = lambda + sqrt(lambda * lambda + 4.0 * oml * x);
  SBRDF_PRECISE float q = 2.0 * x / den;
  float v = den > 0.0 ? q : 0.0;
  v = v < 1.0 ? v : 1.0;  // the quotient exceeded 1 by one rounding at x = 1
  SBRDF_PRECISE float omv = (1.0 - x) / (oml * (1.0 + v) + lambda);
  return sbrdf_unit_draw(v, omv);
}

float sbrdf_linear_warp_density(float v, float lambda) {
  SBRDF_PRECISE float d = lambda + 2.0 * (1.0 - lambda) * v;
  return d;
}

struct sbrdf_proposal_draw {
  float u;
  float omu;  // 1 - u
  float w;    // n (1 - u) + C u
  float k;    // q(u) = k / w or k / w^2
};

// q(u) = n C / w^2 (docs/sampling.md, the cheap proposal).
sbrdf_proposal_draw sbrdf_inverse_square_draw(float v, float omv, float n, float C) {
  SBRDF_PRECISE float d = C * omv + v * n;
  SBRDF_PRECISE float u = v * n / d;
  SBRDF_PRECISE float omu = C * omv / d;
  SBRDF_PRECISE float w = n * omu + C * u;
  SBRDF_PRECISE float k = n * C;
  return sbrdf_proposal_draw(u, omu, w, k);
}

// q(u) = k / w, k = (C - n) / l, l = ln(C / n).
sbrdf_proposal_draw sbrdf_inverse_linear_draw(float v, float omv, float n, float C, float l) {
  float e1 = sbrdf_exprel(l);
  SBRDF_PRECISE float vl = v * l;
  float ev = sbrdf_exprel(vl);
  SBRDF_PRECISE float oml = omv * l;
  float eo = sbrdf_exprel(oml);
  SBRDF_PRECISE float omu = omv * (1.0 + vl * ev) * eo / e1;
  SBRDF_PRECISE float u_near_one = 1.0 - omu;  // <= 1 exactly (the quotient left [0, 1] there)
  SBRDF_PRECISE float u_quotient = v * ev / e1;
  float u = omu < 0.5 ? u_near_one : u_quotient;
  SBRDF_PRECISE float w = n * omu + C * u;
  SBRDF_PRECISE float k = (C - n) / l;
  return sbrdf_proposal_draw(u, omu, w, k);
}

// u in [0, 1] by construction for every draw that ends here (sampling.hpp).
sbrdf_lobe_sample sbrdf_finish_lobe_sample(float u, float omu, float density, float ratio) {
  SBRDF_PRECISE float s = sqrt(omu * (1.0 + u));
  return sbrdf_lobe_sample(u, s, density, ratio);
}

#endif  // SBRDF_SAMPLING_MATH_GLSL
