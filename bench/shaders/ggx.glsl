// GGX specular term for the benchmark only (GLSL twin of bench/ggx.hpp): Filament's D_GGX and
// V_SmithGGXCorrelated, BRDF = D V (no Fresnel, like every model of the library).
// Citations: Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough
// Surfaces"; Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs".
// Written with the library twins' conventions (selects, SBRDF_PRECISE intermediates), so GGX gets
// the same treatment by the driver as the models it is compared with.

#ifndef SBRDF_BENCH_GGX_GLSL
#define SBRDF_BENCH_GGX_GLSL

#include "schlickbrdf/common.glsl"

// alpha for specularity n (once per material): n = 2 / alpha^2 - 2 (Walter et al. 2007).
float sbrdf_bench_ggx_alpha(float n) {
  SBRDF_PRECISE float a = sqrt(2.0 / (sbrdf_clamp_specularity(n) + 2.0));
  return a;
}

// Filament's D_GGX: a = N.H alpha, k = alpha / (1 - (N.H)^2 + a^2), D = k^2 / pi.
float sbrdf_bench_ggx_distribution(float NoH, float alpha) {
  float h = sbrdf_saturate(NoH);
  SBRDF_PRECISE float a = h * alpha;
  SBRDF_PRECISE float k = alpha / (1.0 - h * h + a * a);
  SBRDF_PRECISE float d = k * k * (1.0 / sbrdf_pi_v);
  return d;
}

// Filament's V_SmithGGXCorrelated.
float sbrdf_bench_ggx_visibility(float NoL, float NoV, float alpha) {
  SBRDF_PRECISE float a2 = alpha * alpha;
  SBRDF_PRECISE float ggxv = NoL * sqrt(NoV * NoV * (1.0 - a2) + a2);
  SBRDF_PRECISE float ggxl = NoV * sqrt(NoL * NoL * (1.0 - a2) + a2);
  SBRDF_PRECISE float v = 0.5 / sbrdf_floor_denominator(ggxv + ggxl);
  return v;
}

// D V from the three cosines; 0 below the horizon.
float sbrdf_bench_ggx_brdf(float NoL, float NoV, float LoV, float alpha) {
  SBRDF_PRECISE float f = sbrdf_bench_ggx_distribution(sbrdf_half_cosine(NoL, NoV, LoV), alpha) *
                          sbrdf_bench_ggx_visibility(NoL, NoV, alpha);
  return sbrdf_above_horizon(NoL, NoV) ? f : 0.0;
}

#endif  // SBRDF_BENCH_GGX_GLSL
