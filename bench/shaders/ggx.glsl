// The benchmark's alpha rule for GGX (GLSL twin of bench/ggx.hpp); the GGX BRDF itself is the
// library's sbrdf_ggx_brdf (shaders/schlickbrdf/ggx.glsl, twin of include/schlickbrdf/ggx.hpp).

#ifndef SBRDF_BENCH_GGX_GLSL
#define SBRDF_BENCH_GGX_GLSL

#include "schlickbrdf/common.glsl"
#include "schlickbrdf/ggx.glsl"

// alpha for specularity n (once per material): n = 2 / alpha^2 - 2 (Walter et al. 2007).
float sbrdf_bench_ggx_alpha(float n) {
  SBRDF_PRECISE float a = sqrt(2.0 / (sbrdf_clamp_specularity(n) + 2.0));
  return a;
}

#endif  // SBRDF_BENCH_GGX_GLSL
