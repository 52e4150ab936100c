#version 450
// GLSL parity suite, group "common": the helpers of common.glsl and the rational moment.
// Selected by the push-constant function id (parity_ids.h); C++ twin: parity_eval_common() in
// tests/parity/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf/common.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  switch (int(fn)) {  // int: the ids are int literals (GLSL ES wants case labels of the switch type)
    case SBRDF_PARITY_SATURATE: return sbrdf_saturate(arg(i, 0u));
    case SBRDF_PARITY_NONNEGATIVE: return sbrdf_nonnegative(arg(i, 0u));
    case SBRDF_PARITY_CLAMP_SPECULARITY: return sbrdf_clamp_specularity(arg(i, 0u));
    case SBRDF_PARITY_FLOOR_DENOMINATOR: return sbrdf_floor_denominator(arg(i, 0u));
    case SBRDF_PARITY_ACOS_POLY: return sbrdf_acos_poly(arg(i, 0u));
    case SBRDF_PARITY_LOBE_ACOS: return sbrdf_lobe_acos(arg(i, 0u));
    case SBRDF_PARITY_REFLECT_COSINE: return sbrdf_reflect_cosine(arg(i, 0u), arg(i, 1u), arg(i, 2u));
    case SBRDF_PARITY_HALF_COSINE: return sbrdf_half_cosine(arg(i, 0u), arg(i, 1u), arg(i, 2u));
    case SBRDF_PARITY_ABOVE_HORIZON: return sbrdf_above_horizon(arg(i, 0u), arg(i, 1u)) ? 1.0 : 0.0;
    case SBRDF_PARITY_INTEGER_POWER: return sbrdf_integer_power(arg(i, 0u), iarg(i, 1u));
    case SBRDF_PARITY_RATIONAL_MOMENT_2: {
      float p[5] = SBRDF_ARRAY_BEGIN(float, 5) arg(i, 0u), arg(i, 1u), arg(i, 2u), 0.0, 0.0 SBRDF_ARRAY_END;
      return sbrdf_rational_moment(p, 2, arg(i, 3u), arg(i, 4u), iarg(i, 5u), arg(i, 6u));
    }
    case SBRDF_PARITY_RATIONAL_MOMENT_4: {
      float p[5] = SBRDF_ARRAY_BEGIN(float, 5) arg(i, 0u), arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u) SBRDF_ARRAY_END;
      return sbrdf_rational_moment(p, 4, arg(i, 5u), arg(i, 6u), iarg(i, 7u), arg(i, 8u));
    }
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
