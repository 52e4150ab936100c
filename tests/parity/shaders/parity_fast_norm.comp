#version 450
// GLSL parity suite, group "fast_norm": the fitted normalizations (<model>_norm_fast, beside each
// lobe) and the fitted parameter conversions (sbrdf_conversion_fast, conversion.glsl).
// C++ twin: parity_eval_fast_norm() in tests/parity/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf/lobes.glsl"
#include "schlickbrdf/conversion.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  float n = arg(i, 0u);
  switch (int(fn)) {  // int: the ids are int literals (GLSL ES wants case labels of the switch type)
#define PARITY_NORM_FAST(name, id, lobe, param, has_exact, has_series, has_paper, has_blinn8, has_numeric, has_fast, default_method, citation) \
    SBRDF_PARITY_IF(has_fast, case SBRDF_PARITY_NORM_FAST_OF(id): return sbrdf_##name##_norm_fast(n);)
    SBRDF_MODEL_LIST(PARITY_NORM_FAST)
    case SBRDF_PARITY_CONVERSION_FAST: return sbrdf_conversion_fast(iarg(i, 1u), iarg(i, 2u), n);
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
