#version 450
// GLSL parity suite, group "lobes": the four lobes and the lobe / lobe-cosine dispatch of
// models.glsl. C++ twin: parity_eval_lobes() in tests/vulkan/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  switch (fn) {
    case SBRDF_PARITY_MODIFIED_SCHLICK_LOBE: return sbrdf_modified_schlick_lobe(arg(i, 0u), arg(i, 1u));
    case SBRDF_PARITY_SCHLICK_LOBE: return sbrdf_schlick_lobe(arg(i, 0u), arg(i, 1u));
    case SBRDF_PARITY_COSINE_POWER_LOBE: return sbrdf_cosine_power_lobe(arg(i, 0u), arg(i, 1u));
    case SBRDF_PARITY_GAUSSIAN_LOBE: return sbrdf_gaussian_lobe(arg(i, 0u), arg(i, 1u));
    case SBRDF_PARITY_LOBE: return sbrdf_lobe(iarg(i, 0u), arg(i, 1u), arg(i, 2u));
    case SBRDF_PARITY_LOBE_COSINE: return sbrdf_lobe_cosine(iarg(i, 0u), arg(i, 1u), arg(i, 2u), arg(i, 3u));
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
