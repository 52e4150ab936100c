#version 450
// GLSL parity suite, group "lobes": the four lobes and the lobe / lobe-cosine dispatch of
// models.glsl. C++ twin: parity_eval_lobes() in tests/parity/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  switch (int(fn)) {  // int: the ids are int literals (GLSL ES wants case labels of the switch type)
#define PARITY_LOBE(name, id) \
    case SBRDF_PARITY_LOBE_OF(id): return sbrdf_##name##_lobe(arg(i, 0u), arg(i, 1u));
    SBRDF_LOBE_LIST(PARITY_LOBE)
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
