#pragma once
// GGX specular term, the modern default a user would pick instead of the lobes of this library;
// in the benchmark only, so every table also answers "how does this compare with GGX".
//
//     D(h)  = alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2)                  (Walter et al. 2007)
//     V     = 0.5 / (N.L sqrt((N.V)^2 (1 - alpha^2) + alpha^2)
//                  + N.V sqrt((N.L)^2 (1 - alpha^2) + alpha^2))     (height-correlated Smith)
//     BRDF  = D V                                                   (no Fresnel, like every model here)
//
// Citations: Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough
// Surfaces"; Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs";
// the code is Filament's D_GGX and V_SmithGGXCorrelated (filament/src/materials, "Physically Based
// Rendering in Filament", section 4.4), written with selects like the library's lobes.
// GLSL twin: bench/shaders/ggx.glsl
//
// Parameters: alpha = roughness in (0, 1], computed once per material from the specularity n by
// the Phong-exponent correspondence n = 2 / alpha^2 - 2 of Walter et al. 2007, so
// GGX and the lobes are compared at the same highlight width. Edges: a BRDF is 0 unless
// N.L > 0 and N.V > 0 (as in the library); N.H is clamped to [0, 1].

#include <cmath>

#include <schlickbrdf/common.hpp>

namespace schlickbrdf::bench {

// alpha for specularity n (once per material, the analogue of a normalization).
template <class T>
SBRDF_FUNC T ggx_alpha(T n) {
  return std::sqrt(T(2) / (clamp_specularity(n) + T(2)));
}

// Filament's D_GGX: a = N.H alpha, k = alpha / (1 - (N.H)^2 + a^2), D = k^2 / pi.
template <class T>
SBRDF_FUNC T ggx_distribution(T NoH, T alpha) {
  T h = saturate(NoH);
  T a = h * alpha;
  T k = alpha / (T(1) - h * h + a * a);
  return k * k * (T(1) / pi_v<T>);
}

// Filament's V_SmithGGXCorrelated (the visibility V = G / (4 N.L N.V)).
template <class T>
SBRDF_FUNC T ggx_visibility(T NoL, T NoV, T alpha) {
  T a2 = alpha * alpha;
  T ggxv = NoL * std::sqrt(NoV * NoV * (T(1) - a2) + a2);
  T ggxl = NoV * std::sqrt(NoL * NoL * (T(1) - a2) + a2);
  return T(0.5) / floor_denominator(ggxv + ggxl);
}

// D V from the three cosines; 0 below the horizon.
template <class T>
SBRDF_FUNC T ggx_brdf(T NoL, T NoV, T LoV, T alpha) {
  T f = ggx_distribution(half_cosine(NoL, NoV, LoV), alpha) * ggx_visibility(NoL, NoV, alpha);
  return above_horizon(NoL, NoV) ? f : T(0);
}

}  // namespace schlickbrdf::bench
