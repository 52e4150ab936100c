#pragma once
// Registration entry points of the case files (called by main before the run).

#include <string>

#include <schlickbrdf/models.hpp>

namespace schlickbrdf::bench {

// The SLEEF competitors (cpu_competitors.cpp): one per cosine-power model, registered in section
// "competitors" as <model>_simd_pow; the report finds them by the same two functions.
inline bool has_simd_pow(const model_info& mi) { return mi.lobe == lobe_kind::cosine_power; }
inline std::string simd_pow_name(const model_info& mi) { return std::string(mi.name) + "_simd_pow"; }

void register_cpu_vector();  // cpu_vector.cpp: batch API, vector API loop (vectorizer on), threads
void register_cpu_scalar();  // cpu_scalar.cpp: one call at a time (vectorizer off), normalizations
void register_energy();      // cpu_energy.cpp: directional albedo to 1e-10
void register_compensation();  // cpu_compensation.cpp: the fitted albedo and the compensated BRDF
void register_competitors();   // cpu_competitors.cpp: Phong and Blinn-Phong with SLEEF's vector pow
bool competitors_available();  // false when the build has no SLEEF or no AVX2 / AVX-512
void register_limits();        // cpu_limits.cpp: the divide and square-root unit alone

}  // namespace schlickbrdf::bench
