#pragma once
// Registration entry points of the case files (called by main before the run).

namespace schlickbrdf::bench {

void register_cpu_vector();  // cpu_vector.cpp: batch API, vector API loop (vectorizer on)
void register_cpu_scalar();  // cpu_scalar.cpp: one call at a time (vectorizer off), normalizations
void register_energy();      // cpu_energy.cpp: directional albedo to 1e-10
void register_compensation();  // cpu_compensation.cpp: the fitted albedo and the compensated BRDF

}  // namespace schlickbrdf::bench
