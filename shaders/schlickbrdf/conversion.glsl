// Parameter conversions for shaders: the fitted closed forms of the least-squares equivalents of
// include/schlickbrdf/conversion.hpp (the exact ones are C++ only: they solve integrals).
// GLSL twin of include/schlickbrdf/conversion.hpp (its *_fast functions and conversion_fit_eval).
//
//     ln y = slope ln x + sum_k c_k T_k(t),   t = 2 (ln x - lo) / (hi - lo) - 1 clamped to [-1, 1],
//
// a Chebyshev series of degree 15 by Clenshaw's recurrence (one log, one exp, 16 multiply-adds).
// Coefficients per model and direction: conversion_fits.glsl (generated with
// include/schlickbrdf/conversion_fits.inc by tools/fit_conversions.py). Accuracy: each fit's
// measured maximum relative error is written beside it (at most 1.6e-3 over the fitted range, which
// is what the model's n in [2, 1e4] maps to; C++ conversion_fit_bound says which fits are worst); the float evaluation and the driver's log and exp
// add a few ULP. A model without fits returns -1.0 (not a parameter).
// Same operation order and decimal constants as the C++ float instantiation, SBRDF_PRECISE
// intermediates.

#ifndef SBRDF_CONVERSION_GLSL
#define SBRDF_CONVERSION_GLSL

#include "common.glsl"
#include "ggx.glsl"
#include "models.glsl"

// The directions, = int(conversion_kind::...) in C++.
#define SBRDF_CONVERSION_KIND_PHONG_EXPONENT 0
#define SBRDF_CONVERSION_KIND_SPECULARITY_FROM_PHONG_EXPONENT 1
#define SBRDF_CONVERSION_KIND_GGX_ALPHA 2
#define SBRDF_CONVERSION_KIND_SPECULARITY_FROM_GGX_ALPHA 3

// The GGX roughness range: sbrdf_ggx_alpha_min, sbrdf_ggx_alpha_max (ggx.glsl).

// One fit at x > 0 (C++ conversion_fit_eval).
SBRDF_HIGHP float sbrdf_conversion_fit(SBRDF_HIGHP float x, SBRDF_HIGHP float slope, SBRDF_HIGHP float lo, SBRDF_HIGHP float hi, SBRDF_HIGHP float c[16]) {
  SBRDF_PRECISE SBRDF_HIGHP float lx = log(x);
  SBRDF_PRECISE SBRDF_HIGHP float t = 2.0 * (lx - lo) / (hi - lo) - 1.0;
  t = t > -1.0 ? t : -1.0;
  t = t < 1.0 ? t : 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float b1 = 0.0;
  SBRDF_PRECISE SBRDF_HIGHP float b2 = 0.0;
  for (SBRDF_HIGHP int k = 15; k >= 1; --k) {
    SBRDF_PRECISE SBRDF_HIGHP float b0 = c[k] + 2.0 * t * b1 - b2;
    b2 = b1;
    b1 = b0;
  }
  SBRDF_PRECISE SBRDF_HIGHP float y = exp(slope * lx + (c[0] + t * b1 - b2));
  return y;
}

#include "conversion_fits.glsl"

// C++ conversion_fast: x clamped like there, then the model's fit of that kind.
SBRDF_HIGHP float sbrdf_conversion_fast(SBRDF_HIGHP int m, SBRDF_HIGHP int kind, SBRDF_HIGHP float x) {
  bool alpha_in = kind == SBRDF_CONVERSION_KIND_SPECULARITY_FROM_GGX_ALPHA;
  SBRDF_HIGHP float xc = alpha_in ? sbrdf_ggx_clamp_alpha(x) : sbrdf_clamp_specularity(x);
  return sbrdf_conversion_fast_fit(m, kind, xc);
}

SBRDF_HIGHP float sbrdf_phong_exponent_fast(SBRDF_HIGHP int m, SBRDF_HIGHP float n) {
  return sbrdf_conversion_fast(m, SBRDF_CONVERSION_KIND_PHONG_EXPONENT, n);
}
SBRDF_HIGHP float sbrdf_specularity_from_phong_exponent_fast(SBRDF_HIGHP int m, SBRDF_HIGHP float r) {
  return sbrdf_conversion_fast(m, SBRDF_CONVERSION_KIND_SPECULARITY_FROM_PHONG_EXPONENT, r);
}
SBRDF_HIGHP float sbrdf_ggx_alpha_fast(SBRDF_HIGHP int m, SBRDF_HIGHP float n) {
  return sbrdf_conversion_fast(m, SBRDF_CONVERSION_KIND_GGX_ALPHA, n);
}
SBRDF_HIGHP float sbrdf_specularity_from_ggx_alpha_fast(SBRDF_HIGHP int m, SBRDF_HIGHP float alpha) {
  return sbrdf_conversion_fast(m, SBRDF_CONVERSION_KIND_SPECULARITY_FROM_GGX_ALPHA, alpha);
}

#endif  // SBRDF_CONVERSION_GLSL
