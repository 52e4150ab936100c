#version 450
// GLSL parity suite, group "constants": every named constant and integer id of the GLSL twins,
// and sbrdf_supports / sbrdf_method_bit over all (model, method) pairs, written to the results
// in the order of kConstantNames in tests/vulkan/test_glsl_parity.cpp, which compares them
// bit for bit with the C++ constants and enums.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

#define PARITY_TABLE_SIZE 52u
#define PARITY_SUPPORTS_SIZE 48u  // SBRDF_MODEL_COUNT * SBRDF_NORM_METHOD_COUNT
#define PARITY_BITS_SIZE 6u       // SBRDF_NORM_METHOD_COUNT

void main() {
  uint i;
  if (!parity_begin(i)) return;
  float v = parity_unknown();
  if (i < PARITY_TABLE_SIZE) {
    float t[PARITY_TABLE_SIZE] = float[PARITY_TABLE_SIZE](
        sbrdf_pi_v, sbrdf_float_min, sbrdf_float_epsilon, sbrdf_specularity_min, sbrdf_specularity_max,
        sbrdf_inv_sqrt2_v, sbrdf_modified_schlick_c, sbrdf_rational_moment_series_limit,
        float(sbrdf_rational_moment_max_terms), sbrdf_gaussian_series_min_n, sbrdf_gaussian_half_series_min_n,
        float(sbrdf_gaussian_panels), float(sbrdf_gaussian_half_panels), float(sbrdf_gaussian_series_max_terms),
        sbrdf_gk15_xgk[0], sbrdf_gk15_xgk[1], sbrdf_gk15_xgk[2], sbrdf_gk15_xgk[3],
        sbrdf_gk15_xgk[4], sbrdf_gk15_xgk[5], sbrdf_gk15_xgk[6], sbrdf_gk15_xgk[7],
        sbrdf_gk15_wgk[0], sbrdf_gk15_wgk[1], sbrdf_gk15_wgk[2], sbrdf_gk15_wgk[3],
        sbrdf_gk15_wgk[4], sbrdf_gk15_wgk[5], sbrdf_gk15_wgk[6], sbrdf_gk15_wgk[7],
        float(SBRDF_MODEL_MODIFIED_SCHLICK), float(SBRDF_MODEL_MODIFIED_SCHLICK_HALF), float(SBRDF_MODEL_SCHLICK),
        float(SBRDF_MODEL_SCHLICK_HALF), float(SBRDF_MODEL_PHONG), float(SBRDF_MODEL_BLINN_PHONG),
        float(SBRDF_MODEL_GAUSSIAN), float(SBRDF_MODEL_GAUSSIAN_HALF), float(SBRDF_MODEL_COUNT),
        float(SBRDF_LOBE_MODIFIED_SCHLICK), float(SBRDF_LOBE_SCHLICK), float(SBRDF_LOBE_COSINE_POWER),
        float(SBRDF_LOBE_GAUSSIAN), float(SBRDF_PARAMETRIZATION_REFLECT), float(SBRDF_PARAMETRIZATION_HALF),
        float(SBRDF_NORM_METHOD_EXACT), float(SBRDF_NORM_METHOD_SERIES), float(SBRDF_NORM_METHOD_PAPER),
        float(SBRDF_NORM_METHOD_BLINN8), float(SBRDF_NORM_METHOD_NUMERIC), float(SBRDF_NORM_METHOD_FAST),
        float(SBRDF_NORM_METHOD_COUNT));
    v = t[i];
  } else if (i < PARITY_TABLE_SIZE + PARITY_SUPPORTS_SIZE) {
    uint c = i - PARITY_TABLE_SIZE;
    v = sbrdf_supports(int(c / uint(SBRDF_NORM_METHOD_COUNT)), int(c % uint(SBRDF_NORM_METHOD_COUNT))) ? 1.0 : 0.0;
  } else if (i < PARITY_TABLE_SIZE + PARITY_SUPPORTS_SIZE + PARITY_BITS_SIZE) {
    v = float(sbrdf_method_bit(int(i - PARITY_TABLE_SIZE - PARITY_SUPPORTS_SIZE)));
  }
  parity_store(i, 0u, v);
}
