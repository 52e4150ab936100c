// Cosine-power lobe: Phong (around the mirror direction) and Blinn-Phong (around the normal, in
// the half vector).
//
//     lobe(u, n) = u^n
//     phong:       u = R.V, coef = (n + 2) / (2 pi)                         (exact)
//     blinn_phong: u = N.H, coef = (n + 2)(n + 4) / (8 pi (2^(-n/2) + n))   (exact)
//                  common alternative (n + 8) / (8 pi) ("blinn8"), above the exact factor for
//                  every n > 0 (+7.5% near n = 8.8), so it does not conserve energy.
//
// Citations: Phong 1975, "Illumination for Computer Generated Pictures"; Blinn 1977, "Models of
// Light Reflection for Computer Synthesized Pictures"; normalizations: Lewis 1994, "Making
// Shaders More Physically Plausible" (Phong), Giesen 2009, "The Blinn-Phong Normalization
// Zoo" (exact Blinn-Phong), Akenine-Moller, Haines, Hoffman 2008, "Real-Time Rendering" (blinn8).
// GLSL twin of include/schlickbrdf/cosine_power.hpp
//
// Parameters: u in [0, 1]; n >= 0 (n = 0 is Lambert's lobe), stated accuracy on [1e-3, 1e8].
// Edges: u <= 0 (or NaN) gives 0 (also for n = 0, where pow(0, 0) would be 1; GLSL leaves
// pow(0, y <= 0) undefined, and the select discards it); u > 1 is treated as 1; n < 0 or NaN
// behaves like n = 0. n -> infinity: a delta at u = 1.
// GPU note: GLSL pow is exp2(n log2(u)) with driver-defined error (lavapipe: about
// 0.69 n * 1.85e-7 relative near u = 1, 1.3e-4 at n = 1000, docs/gpu-precision.md), so this lobe
// matches the C++ only to that tolerance.

#ifndef SBRDF_COSINE_POWER_GLSL
#define SBRDF_COSINE_POWER_GLSL

#include "common.glsl"
#include "sampling_math.glsl"

SBRDF_HIGHP float sbrdf_cosine_power_lobe(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float uc = sbrdf_saturate(u);
  SBRDF_HIGHP float value = pow(uc, sbrdf_lobe_specularity(n));
  return uc > 0.0 ? value : 0.0;
}

// Exact normalization of `phong`: E = 2 pi / (n + 2).
SBRDF_HIGHP float sbrdf_phong_norm(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = (sbrdf_clamp_specularity(n) + 2.0) / (2.0 * sbrdf_pi_v);
  return coef;
}

// Exact normalization of `blinn_phong`: E = 8 pi (n + 2^(-n/2)) / ((n + 2)(n + 4)).
SBRDF_HIGHP float sbrdf_blinn_phong_norm(SBRDF_HIGHP float n) {
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  SBRDF_PRECISE SBRDF_HIGHP float coef = (nc + 2.0) * (nc + 4.0) / (8.0 * sbrdf_pi_v * (exp2(-0.5 * nc) + nc));
  return coef;
}

// The common Blinn-Phong normalization (n + 8) / (8 pi); kept for comparison only.
SBRDF_HIGHP float sbrdf_blinn_phong_norm_blinn8(SBRDF_HIGHP float n) {
  SBRDF_PRECISE SBRDF_HIGHP float coef = (sbrdf_clamp_specularity(n) + 8.0) / (8.0 * sbrdf_pi_v);
  return coef;
}

// Importance sampling of the lobe cosine (C++: the same functions in the lobe's header).
// u = x^(1/(n+1)) (Lafortune and Willems 1994); x floored at FLT_MIN so ln(x) is finite.
sbrdf_lobe_sample sbrdf_cosine_power_sample_lobe(SBRDF_HIGHP float xi, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float x = sbrdf_saturate(xi);
  const SBRDF_HIGHP float lo = sbrdf_float_min;
  x = x > lo ? x : lo;
  SBRDF_PRECISE SBRDF_HIGHP float np1 = sbrdf_clamp_specularity(n) + 1.0;
  SBRDF_PRECISE SBRDF_HIGHP float t = sbrdf_log_ratio(x, 1.0) / np1;
  SBRDF_PRECISE SBRDF_HIGHP float omu = -t * sbrdf_exprel(t);
  SBRDF_PRECISE SBRDF_HIGHP float u_series = 1.0 - omu;
  SBRDF_PRECISE SBRDF_HIGHP float u_exp = exp(t);
  SBRDF_HIGHP float u = t < -sbrdf_sampling_series_limit ? u_exp : u_series;
  SBRDF_PRECISE SBRDF_HIGHP float density = np1 * x / u;
  SBRDF_PRECISE SBRDF_HIGHP float ratio = 1.0 / np1;
  return sbrdf_finish_lobe_sample(u, omu, density, ratio);
}

SBRDF_HIGHP float sbrdf_cosine_power_lobe_pdf(SBRDF_HIGHP float u, SBRDF_HIGHP float n) {
  SBRDF_HIGHP float nc = sbrdf_clamp_specularity(n);
  SBRDF_PRECISE SBRDF_HIGHP float d = (nc + 1.0) * sbrdf_cosine_power_lobe(u, nc);
  return d;
}

#endif  // SBRDF_COSINE_POWER_GLSL
