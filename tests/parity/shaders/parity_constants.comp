#version 450
// GLSL parity suite, group "constants": every named constant of the GLSL twins (the energy-form
// id neumann among them), the sizes of the lists they were expanded from (model_list.inc), and
// per model id (one past the end included) the lobe and parametrization the GLSL dispatch picks,
// sbrdf_supports over all (model, method) pairs and sbrdf_method_bit, written to the results in the order check_constants()
// (tests/parity/parity_suite.cpp) expects, which compares them bit for bit with the C++ expansion
// of the same list.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

#define PARITY_CONSTANTS 33u
#define PARITY_COUNTS 5u
#define PARITY_PER_MODEL (uint(SBRDF_MODEL_COUNT) + 1u)  // every id and one past the end
#define PARITY_SUPPORTS (uint(SBRDF_MODEL_COUNT) * uint(SBRDF_NORM_METHOD_COUNT))

float constant_value(uint i) {
  float t[PARITY_CONSTANTS] = SBRDF_ARRAY_BEGIN(float, PARITY_CONSTANTS)
      sbrdf_pi_v, sbrdf_float_min, sbrdf_float_epsilon, sbrdf_specularity_min, sbrdf_specularity_max,
      sbrdf_inv_sqrt2_v, sbrdf_modified_schlick_c, sbrdf_rational_moment_series_limit,
      float(sbrdf_rational_moment_max_terms), sbrdf_gaussian_series_min_n, sbrdf_gaussian_half_series_min_n,
      float(sbrdf_gaussian_panels), float(sbrdf_gaussian_half_panels), float(sbrdf_gaussian_series_max_terms),
      sbrdf_gk15_xgk[0], sbrdf_gk15_xgk[1], sbrdf_gk15_xgk[2], sbrdf_gk15_xgk[3],
      sbrdf_gk15_xgk[4], sbrdf_gk15_xgk[5], sbrdf_gk15_xgk[6], sbrdf_gk15_xgk[7],
      sbrdf_gk15_wgk[0], sbrdf_gk15_wgk[1], sbrdf_gk15_wgk[2], sbrdf_gk15_wgk[3],
      sbrdf_gk15_wgk[4], sbrdf_gk15_wgk[5], sbrdf_gk15_wgk[6], sbrdf_gk15_wgk[7],
      sbrdf_neumann_min_cosine, float(SBRDF_ENERGY_FORM_NEUMANN), float(SBRDF_ALBEDO_COLUMN_CAPACITY) SBRDF_ARRAY_END;
  return t[i];
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  float v = parity_unknown();
  uint k = i;
  if (k < PARITY_CONSTANTS) {
    v = constant_value(k);
  } else if ((k -= PARITY_CONSTANTS) < PARITY_COUNTS) {
    int counts[5] = SBRDF_ARRAY_BEGIN(int, 5) SBRDF_MODEL_COUNT, SBRDF_LOBE_COUNT, SBRDF_PARAMETRIZATION_COUNT, SBRDF_NORM_METHOD_COUNT, SBRDF_ENERGY_FORM_COUNT SBRDF_ARRAY_END;
    v = float(counts[k]);
  } else if ((k -= PARITY_COUNTS) < PARITY_PER_MODEL) {
    v = float(sbrdf_model_lobe(int(k)));
  } else if ((k -= PARITY_PER_MODEL) < PARITY_PER_MODEL) {
    v = float(sbrdf_model_parametrization(int(k)));
  } else if ((k -= PARITY_PER_MODEL) < PARITY_SUPPORTS) {
    v = sbrdf_supports(int(k / uint(SBRDF_NORM_METHOD_COUNT)), int(k % uint(SBRDF_NORM_METHOD_COUNT))) ? 1.0 : 0.0;
  } else if ((k -= PARITY_SUPPORTS) < uint(SBRDF_NORM_METHOD_COUNT)) {
    v = float(sbrdf_method_bit(int(k)));
  }
  parity_store(i, 0u, v);
}
