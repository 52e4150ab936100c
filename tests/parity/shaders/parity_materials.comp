#version 450
// GLSL parity suite, group "materials": the albedo column of a material (sbrdf_column_albedo) and
// the energy-correct material's BRDF (sbrdf_compensation_brdf, sbrdf_brdf(material, ...),
// sbrdf_brdf_vec(material, ...)), its sampler and its density (sbrdf_sample(material, ...),
// sbrdf_pdf_vec(material, ...)). A row: mu and an albedo column, or NoL, NoV, LoV (N, L, V for the
// vector form; N, V, xi1, xi2 for the sampler) and a material (parity_io.glsl's parity_column, parity_material). Its own shader:
// the material locals (680 bytes) made lavapipe 4x slower on every case of the brdf group's.
// C++ twin: parity_eval_materials() in tests/parity/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

float parity_eval(uint fn, uint i) {
  switch (int(fn)) {  // int: the ids are int literals (GLSL ES wants case labels of the switch type)
    case SBRDF_PARITY_COLUMN_ALBEDO: return sbrdf_column_albedo(parity_column(i, 1u), arg(i, 0u));
    case SBRDF_PARITY_COMPENSATION_BRDF: return sbrdf_compensation_brdf(parity_material(i, 3u), arg(i, 0u), arg(i, 1u));
    case SBRDF_PARITY_MATERIAL_BRDF: return sbrdf_brdf(parity_material(i, 3u), arg(i, 0u), arg(i, 1u), arg(i, 2u));
    case SBRDF_PARITY_MATERIAL_BRDF_VEC: return sbrdf_brdf_vec(parity_material(i, 9u), varg(i, 0u), varg(i, 3u), varg(i, 6u));
    case SBRDF_PARITY_MATERIAL_PDF: return sbrdf_pdf_vec(parity_material(i, 9u), varg(i, 0u), varg(i, 3u), varg(i, 6u));
    default: break;
  }
  return parity_unknown();
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  if (int(parity_job.fn) == SBRDF_PARITY_MATERIAL_SAMPLE) {
    store_result(i, sbrdf_sample(parity_material(i, 8u), varg(i, 0u), varg(i, 3u), arg(i, 6u), arg(i, 7u)));
    return;
  }
  parity_store(i, 0u, parity_eval(parity_job.fn, i));
}
