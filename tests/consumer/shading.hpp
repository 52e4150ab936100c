#pragma once
// The public header of the consumer's own library "shading" (export mode): it includes
// schlickbrdf, so users of shading need schlickbrdf too (shadingConfig.cmake finds it).
#include <schlickbrdf/models.hpp>

namespace shading {
// The modified Schlick BRDF of specularity n at its peak (L the mirror of V).
double peak_brdf(double n);
}  // namespace shading
