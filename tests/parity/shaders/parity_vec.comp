#version 450
// GLSL parity suite, group "vec": the vector wrappers of models.glsl and energy_form.glsl
// (vector.hpp and energy_form.hpp in C++). Inputs N (3), L (3), V (3), n, coef, model id
// (SBRDF_PARITY_BRDF_VEC and _BRDF_FORM_VEC), form (_BRDF_FORM_VEC); SBRDF_PARITY_MIRROR
// reads N, L and writes 3 floats. C++ twin: parity_eval_vec() in tests/parity/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  vec3 N = varg(i, 0u), L = varg(i, 3u), V = varg(i, 6u);
  float n = arg(i, 9u), coef = arg(i, 10u);
  switch (int(fn)) {  // int: the ids are int literals (GLSL ES wants case labels of the switch type)
    case SBRDF_PARITY_BRDF_VEC: return sbrdf_brdf_vec(iarg(i, 11u), N, L, V, n, coef);
    case SBRDF_PARITY_BRDF_FORM_VEC: return sbrdf_brdf_vec(iarg(i, 11u), iarg(i, 12u), N, L, V, n, coef);
#define PARITY_BRDF_VEC(name, id, lobe, param, has_exact, has_series, has_paper, has_blinn8, has_numeric, has_fast, default_method, citation) \
    case SBRDF_PARITY_BRDF_VEC_OF(id): return sbrdf_##name##_brdf_vec(N, L, V, n, coef);
    SBRDF_MODEL_LIST(PARITY_BRDF_VEC)
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  if (parity_job.fn == uint(SBRDF_PARITY_MIRROR)) {
    vec3 R = sbrdf_mirror(varg(i, 0u), varg(i, 3u));
    parity_store(i, 0u, R.x);
    parity_store(i, 1u, R.y);
    parity_store(i, 2u, R.z);
    return;
  }
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
