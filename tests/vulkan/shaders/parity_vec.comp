#version 450
// GLSL parity suite, group "vec": the vector wrappers of models.glsl (vector.hpp in C++).
// Inputs N (3), L (3), V (3), n, coef, model id (SBRDF_PARITY_BRDF_VEC only); SBRDF_PARITY_MIRROR
// reads N, L and writes 3 floats. C++ twin: parity_eval_vec() in tests/vulkan/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  vec3 N = varg(i, 0u), L = varg(i, 3u), V = varg(i, 6u);
  float n = arg(i, 9u), coef = arg(i, 10u);
  switch (fn) {
    case SBRDF_PARITY_BRDF_VEC: return sbrdf_brdf_vec(iarg(i, 11u), N, L, V, n, coef);
    case SBRDF_PARITY_MODIFIED_SCHLICK_BRDF_VEC: return sbrdf_modified_schlick_brdf_vec(N, L, V, n, coef);
    case SBRDF_PARITY_MODIFIED_SCHLICK_HALF_BRDF_VEC: return sbrdf_modified_schlick_half_brdf_vec(N, L, V, n, coef);
    case SBRDF_PARITY_SCHLICK_BRDF_VEC: return sbrdf_schlick_brdf_vec(N, L, V, n, coef);
    case SBRDF_PARITY_SCHLICK_HALF_BRDF_VEC: return sbrdf_schlick_half_brdf_vec(N, L, V, n, coef);
    case SBRDF_PARITY_PHONG_BRDF_VEC: return sbrdf_phong_brdf_vec(N, L, V, n, coef);
    case SBRDF_PARITY_BLINN_PHONG_BRDF_VEC: return sbrdf_blinn_phong_brdf_vec(N, L, V, n, coef);
    case SBRDF_PARITY_GAUSSIAN_BRDF_VEC: return sbrdf_gaussian_brdf_vec(N, L, V, n, coef);
    case SBRDF_PARITY_GAUSSIAN_HALF_BRDF_VEC: return sbrdf_gaussian_half_brdf_vec(N, L, V, n, coef);
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  if (parity_job.fn == SBRDF_PARITY_MIRROR) {
    vec3 R = sbrdf_mirror(varg(i, 0u), varg(i, 3u));
    parity_store(i, 0u, R.x);
    parity_store(i, 1u, R.y);
    parity_store(i, 2u, R.z);
    return;
  }
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
