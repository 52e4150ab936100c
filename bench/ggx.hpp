#pragma once
// GGX in the benchmark, so every table also answers "how does this compare with GGX": the
// library's GGX BRDF (include/schlickbrdf/ggx.hpp, D_GGX times the height-correlated Smith
// visibility, Walter et al. 2007 and Heitz 2014) with the benchmark's rule for alpha.
// GLSL twin: bench/shaders/ggx.glsl
//
// alpha = roughness, computed once per material from the specularity n by the Phong-exponent
// correspondence n = 2 / alpha^2 - 2 of Walter et al. 2007, so GGX and the lobes are timed at
// comparable highlight widths. That rule is for the exponent of a Phong distribution of microfacet
// normals (a Blinn-Phong, N.H exponent): for the R.V lobes' n the least-squares alpha
// (conversion.hpp's ggx_alpha_equivalent) is about half of it (0.45x for phong). Only timing
// depends on alpha, so the rule is kept and recorded runs stay comparable.

#include <cmath>

#include <schlickbrdf/common.hpp>
#include <schlickbrdf/ggx.hpp>

namespace schlickbrdf::bench {

using schlickbrdf::ggx_brdf;
using schlickbrdf::ggx_distribution;
using schlickbrdf::ggx_visibility;

// alpha for specularity n (once per material, the analogue of a normalization).
template <class T>
SBRDF_FUNC T ggx_alpha(T n) {
  return std::sqrt(T(2) / (clamp_specularity(n) + T(2)));
}

}  // namespace schlickbrdf::bench
