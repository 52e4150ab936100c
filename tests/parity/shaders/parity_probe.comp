#version 450
// GLSL parity suite, group "probe": the driver's exp, exp2, log, log2, pow, sin, cos, acos on
// their own, so the suite can check the driver model behind its check-1 bounds (docs/parity.md).
#extension GL_GOOGLE_include_directive : require

#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  float x = arg(i, 0u), y = arg(i, 1u);
  switch (int(fn)) {  // int: the ids are int literals (GLSL ES wants case labels of the switch type)
    case SBRDF_PARITY_PROBE_EXP: return exp(x);
    case SBRDF_PARITY_PROBE_EXP2: return exp2(x);
    case SBRDF_PARITY_PROBE_LOG: return log(x);
    case SBRDF_PARITY_PROBE_LOG2: return log2(x);
    case SBRDF_PARITY_PROBE_POW: return pow(x, y);
    case SBRDF_PARITY_PROBE_SIN: return sin(x);
    case SBRDF_PARITY_PROBE_COS: return cos(x);
    case SBRDF_PARITY_PROBE_ACOS: return acos(x);
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
