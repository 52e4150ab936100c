#version 450
// GLSL parity suite, group "norms": every normalization, moment and energy, the Gaussian
// helpers, and the norm / norm_analytic dispatch of models.glsl. C++ twin: parity_eval_norms()
// in tests/parity/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  float n = arg(i, 0u);
  switch (int(fn)) {  // int: the ids are int literals (GLSL ES wants case labels of the switch type)
    case SBRDF_PARITY_MODIFIED_SCHLICK_MOMENT: return sbrdf_modified_schlick_moment(n);
    case SBRDF_PARITY_MODIFIED_SCHLICK_HALF_MOMENT: return sbrdf_modified_schlick_half_moment(n);
    case SBRDF_PARITY_SCHLICK_MOMENT: return sbrdf_schlick_moment(n);
    case SBRDF_PARITY_SCHLICK_HALF_MOMENT: return sbrdf_schlick_half_moment(n);
    case SBRDF_PARITY_GAUSSIAN_ENERGY: return sbrdf_gaussian_energy(n);
    case SBRDF_PARITY_GAUSSIAN_HALF_ENERGY: return sbrdf_gaussian_half_energy(n);
    case SBRDF_PARITY_GAUSSIAN_DAWSON_SERIES: return sbrdf_gaussian_dawson_series(n, arg(i, 1u));
    case SBRDF_PARITY_GAUSSIAN_PANEL_INTEGRAL:
      return sbrdf_gaussian_panel_integral(n, arg(i, 1u), arg(i, 2u), iarg(i, 3u));
#define PARITY_NORMS(name, id, lobe, param, has_exact, has_series, has_paper, has_blinn8, has_numeric, has_fast, default_method, citation) \
    case SBRDF_PARITY_NORM_OF(id): return sbrdf_##name##_norm(n); \
    SBRDF_PARITY_IF(has_paper, case SBRDF_PARITY_NORM_PAPER_OF(id): return sbrdf_##name##_norm_paper(n);) \
    SBRDF_PARITY_IF(has_blinn8, case SBRDF_PARITY_NORM_BLINN8_OF(id): return sbrdf_##name##_norm_blinn8(n);)
    SBRDF_MODEL_LIST(PARITY_NORMS)
    case SBRDF_PARITY_NORM: return sbrdf_norm(iarg(i, 1u), n);
    case SBRDF_PARITY_NORM_ANALYTIC: return sbrdf_norm_analytic(iarg(i, 1u), iarg(i, 2u), n);
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
