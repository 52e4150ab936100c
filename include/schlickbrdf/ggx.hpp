#pragma once
// GGX specular term: the modern default a user swaps the library's lobes for, and the reference
// of the parameter conversions (conversion.hpp: ggx_alpha_equivalent) and of the benchmark
// (bench/ggx.hpp adds its alpha-from-n rule).
//
//     D(h)  = alpha^2 / (pi ((N.H)^2 (alpha^2 - 1) + 1)^2)                  (Walter et al. 2007)
//     V     = 0.5 / (N.L sqrt((N.V)^2 (1 - alpha^2) + alpha^2)
//                  + N.V sqrt((N.L)^2 (1 - alpha^2) + alpha^2))     (height-correlated Smith)
//     BRDF  = D V                                                   (no Fresnel, like every model here)
//
// Citations: Walter, Marschner, Li, Torrance 2007, "Microfacet Models for Refraction through Rough
// Surfaces"; Heitz 2014, "Understanding the Masking-Shadowing Function in Microfacet-Based BRDFs";
// the code is Filament's D_GGX and V_SmithGGXCorrelated ("Physically Based Rendering in Filament",
// section 4.4), written with selects like the library's lobes.
// GLSL twin: shaders/schlickbrdf/ggx.glsl (sbrdf_ggx_*; the benchmark's shaders use it too).
//
// Parameters: alpha = roughness in [ggx_alpha_min, 1]. D is normalized (integral of D (N.H) over
// the hemisphere = 1); D V is not: at normal incidence its albedo is 1 minus what the masking term
// removes (a few percent at alpha = 0.5). Edges: the BRDF is 0 unless N.L > 0 and N.V > 0 (as in
// the library); N.H is clamped to [0, 1]; alpha is clamped into [ggx_alpha_min, 1]
// (ggx_clamp_alpha; NaN to ggx_alpha_min), so every result is finite for finite cosines (alpha = 0
// at N.H = 1 was 0 / 0, alpha = inf inf / inf).

#include <cmath>

#include "common.hpp"

#include "detail/fp_push.hpp"

namespace schlickbrdf {

// The GGX roughness range: alpha = sqrt(2 / (n + 2)) (Walter et al.'s Phong correspondence) of
// specularity_max, and 1, the roughest microfacet distribution. Also the range of the parameter
// conversions' search (conversion.hpp).
template <class T>
inline constexpr T ggx_alpha_min = T(1.4142135623730951e-5);
template <class T>
inline constexpr T ggx_alpha_max = T(1);

// alpha clamped into [ggx_alpha_min, ggx_alpha_max] as selects (NaN -> ggx_alpha_min): at the
// lower end k = alpha / (1 - h^2 + (h alpha)^2) <= 1 / alpha = 7.1e4, so D <= 1.6e9 stays finite in
// float.
template <class T>
SBRDF_FUNC T ggx_clamp_alpha(T alpha) {
  check_floating<T>();
  return detail::clamp_to(alpha, ggx_alpha_min<T>, ggx_alpha_max<T>);
}

// Filament's D_GGX: a = N.H alpha, k = alpha / (1 - (N.H)^2 + a^2), D = k^2 / pi.
template <class T>
SBRDF_FUNC T ggx_distribution(T NoH, T alpha) {
  check_floating<T>();
  T h = saturate(NoH);
  T r = ggx_clamp_alpha(alpha);
  T a = h * r;
  T k = r / (T(1) - h * h + a * a);
  return k * k * (T(1) / pi_v<T>);
}

// The visibility in pieces, so that the batch API can take the square roots of a
// whole chunk between them (batch.hpp, ggx_brdf_batch); composed below in the same operations.
namespace detail {
// The argument of each square root of the visibility, (N.X)^2 (1 - alpha^2) + alpha^2.
template <class T>
SBRDF_FUNC T ggx_root_argument(T cosine, T a2) {
  return cosine * cosine * (T(1) - a2) + a2;
}

// V from the roots sqrt(ggx_root_argument(N.V)) and sqrt(ggx_root_argument(N.L)).
template <class T>
SBRDF_FUNC T ggx_visibility_given(T NoL, T NoV, T root_v, T root_l) {
  T ggxv = NoL * root_v;
  T ggxl = NoV * root_l;
  return T(0.5) / floor_denominator(ggxv + ggxl);
}
}  // namespace detail

// Filament's V_SmithGGXCorrelated (the visibility V = G / (4 N.L N.V)).
template <class T>
SBRDF_FUNC T ggx_visibility(T NoL, T NoV, T alpha) {
  check_floating<T>();
  T r = ggx_clamp_alpha(alpha);
  T a2 = r * r;
  return detail::ggx_visibility_given(NoL, NoV, std::sqrt(detail::ggx_root_argument(NoV, a2)),
                                      std::sqrt(detail::ggx_root_argument(NoL, a2)));
}

// D V from the three cosines; 0 below the horizon.
template <class T>
SBRDF_FUNC T ggx_brdf(T NoL, T NoV, T LoV, T alpha) {
  check_floating<T>();
  return detail::product_above_horizon(NoL, NoV, ggx_distribution(half_cosine(NoL, NoV, LoV), alpha),
                                       ggx_visibility(NoL, NoV, alpha));
}

}  // namespace schlickbrdf

#include "detail/fp_pop.hpp"
