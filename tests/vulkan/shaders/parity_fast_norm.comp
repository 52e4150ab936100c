#version 450
// GLSL parity suite, group "fast_norm": the fitted normalizations of fast_norm.glsl.
// C++ twin: parity_eval_fast_norm() in tests/vulkan/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf/fast_norm.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  float n = arg(i, 0u);
  switch (fn) {
    case SBRDF_PARITY_MODIFIED_SCHLICK_NORM_FAST: return sbrdf_modified_schlick_norm_fast(n);
    case SBRDF_PARITY_MODIFIED_SCHLICK_HALF_NORM_FAST: return sbrdf_modified_schlick_half_norm_fast(n);
    case SBRDF_PARITY_SCHLICK_NORM_FAST: return sbrdf_schlick_norm_fast(n);
    case SBRDF_PARITY_SCHLICK_HALF_NORM_FAST: return sbrdf_schlick_half_norm_fast(n);
    case SBRDF_PARITY_GAUSSIAN_NORM_FAST: return sbrdf_gaussian_norm_fast(n);
    case SBRDF_PARITY_GAUSSIAN_HALF_NORM_FAST: return sbrdf_gaussian_half_norm_fast(n);
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
