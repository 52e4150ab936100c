#version 450
// GLSL parity suite, group "brdf": every <model>_brdf(NoL, NoV, LoV, n, coef), the runtime
// dispatch sbrdf_brdf, the energy forms (sbrdf_form_scale, <model>_brdf(form, ...),
// sbrdf_brdf(model, form, ...)) and the GGX reference. Inputs NoL, NoV, LoV, n, coef (then the
// model id for SBRDF_PARITY_BRDF; the form, then the model id, for the energy forms); for GGX the
// fourth input is alpha (N.H is the first for the distribution).
// C++ twin: parity_eval_brdf() in tests/parity/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  float NoL = arg(i, 0u), NoV = arg(i, 1u), LoV = arg(i, 2u), n = arg(i, 3u), coef = arg(i, 4u);
  switch (int(fn)) {  // int: the ids are int literals (GLSL ES wants case labels of the switch type)
#define PARITY_BRDF(name, id, lobe, param, has_exact, has_series, has_paper, has_blinn8, has_numeric, has_fast, default_method, citation) \
    case SBRDF_PARITY_BRDF_OF(id): return sbrdf_##name##_brdf(NoL, NoV, LoV, n, coef);
    SBRDF_MODEL_LIST(PARITY_BRDF)
    case SBRDF_PARITY_BRDF: return sbrdf_brdf(iarg(i, 5u), NoL, NoV, LoV, n, coef);
#define PARITY_BRDF_FORM(name, id, lobe, param, has_exact, has_series, has_paper, has_blinn8, has_numeric, has_fast, default_method, citation) \
    case SBRDF_PARITY_BRDF_FORM_OF(id): return sbrdf_##name##_brdf(iarg(i, 5u), NoL, NoV, LoV, n, coef);
    SBRDF_MODEL_LIST(PARITY_BRDF_FORM)
    case SBRDF_PARITY_FORM_SCALE: return sbrdf_form_scale(iarg(i, 5u), NoL, NoV);
    case SBRDF_PARITY_BRDF_FORM: return sbrdf_brdf(iarg(i, 6u), iarg(i, 5u), NoL, NoV, LoV, n, coef);
    case SBRDF_PARITY_GGX_DISTRIBUTION: return sbrdf_ggx_distribution(NoL, n);
    case SBRDF_PARITY_GGX_VISIBILITY: return sbrdf_ggx_visibility(NoL, NoV, n);
    case SBRDF_PARITY_GGX_BRDF: return sbrdf_ggx_brdf(NoL, NoV, LoV, n);
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
