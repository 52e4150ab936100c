#version 450
// GLSL parity suite, group "sampling": sampling.glsl (the helpers with their own twin, the lobe
// draws and densities, and the model dispatchers sbrdf_sample / sbrdf_pdf / sbrdf_pdf_vec, which
// run every per-model path). Inputs per id: see parity_ids.h and sampling_cases() in
// test_glsl_parity.cpp. C++ twin: parity_eval_sampling() in tests/parity/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

void store_lobe(uint i, sbrdf_lobe_sample s) {
  parity_store(i, 0u, s.cos_theta);
  parity_store(i, 1u, s.sin_theta);
  parity_store(i, 2u, s.density);
  parity_store(i, 3u, s.ratio);
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  uint fn = parity_job.fn;
  switch (int(fn)) {  // int: the ids are int literals (GLSL ES wants case labels of the switch type)
    case SBRDF_PARITY_EXPREL: parity_store(i, 0u, sbrdf_exprel(arg(i, 0u))); return;
    case SBRDF_PARITY_LOG_RATIO: parity_store(i, 0u, sbrdf_log_ratio(arg(i, 0u), arg(i, 1u))); return;
    case SBRDF_PARITY_ORTHONORMAL_BASIS: {
      vec3 b1, b2;
      sbrdf_orthonormal_basis(varg(i, 0u), b1, b2);
      for (uint c = 0u; c < 3u; ++c) {
        parity_store(i, c, b1[c]);
        parity_store(i, c + 3u, b2[c]);
      }
      return;
    }
    case SBRDF_PARITY_LINEAR_WARP: {
      sbrdf_unit_draw d = sbrdf_linear_warp(arg(i, 0u), arg(i, 1u));
      parity_store(i, 0u, d.v);
      parity_store(i, 1u, d.omv);
      return;
    }
#define PARITY_LOBE_SAMPLING(name, id) \
    case SBRDF_PARITY_SAMPLE_LOBE_OF(id): store_lobe(i, sbrdf_##name##_sample_lobe(arg(i, 0u), arg(i, 1u))); return; \
    case SBRDF_PARITY_LOBE_PDF_OF(id): parity_store(i, 0u, sbrdf_##name##_lobe_pdf(arg(i, 0u), arg(i, 1u))); return;
    SBRDF_LOBE_LIST(PARITY_LOBE_SAMPLING)
#define PARITY_MODEL_SAMPLING(name, id, lobe, param, has_exact, has_series, has_paper, has_blinn8, has_numeric, has_fast, default_method, citation) \
    case SBRDF_PARITY_SAMPLE_OF(id): \
      store_result(i, sbrdf_##name##_sample(varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u))); \
      return; \
    case SBRDF_PARITY_PDF_OF(id): parity_store(i, 0u, sbrdf_##name##_pdf(arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
    SBRDF_MODEL_LIST(PARITY_MODEL_SAMPLING)
    case SBRDF_PARITY_SAMPLE:
      // (model, N, V, n, coef, xi1, xi2)
      store_result(i, sbrdf_sample(iarg(i, 0u), varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_SAMPLE_LOBE: store_lobe(i, sbrdf_sample_lobe(iarg(i, 0u), arg(i, 1u), arg(i, 2u))); return;
    case SBRDF_PARITY_LOBE_PDF: parity_store(i, 0u, sbrdf_lobe_pdf(iarg(i, 0u), arg(i, 1u), arg(i, 2u))); return;

    case SBRDF_PARITY_PDF: parity_store(i, 0u, sbrdf_pdf(iarg(i, 0u), arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
    case SBRDF_PARITY_PDF_VEC:
      // (model, N, V, L, n)
      parity_store(i, 0u, sbrdf_pdf_vec(iarg(i, 0u), varg(i, 1u), varg(i, 4u), varg(i, 7u), arg(i, 10u)));
      return;
    default: break;
  }
  for (uint c = 0u; c < parity_job.out_arity; ++c) parity_store(i, c, parity_unknown());
}
