#version 450
// GLSL parity suite, group "sampling": sampling.glsl (the helpers with their own twin, the lobe
// draws and densities, and the model dispatchers sbrdf_sample / sbrdf_pdf / sbrdf_pdf_vec, which
// run every per-model path). Inputs per id: see parity_ids.h and sampling_cases() in
// test_glsl_parity.cpp. C++ twin: parity_eval_sampling() in tests/vulkan/parity_functions.hpp.
#extension GL_GOOGLE_include_directive : require

#include "schlickbrdf.glsl"
#include "parity_io.glsl"

void store_lobe(uint i, sbrdf_lobe_sample s) {
  parity_store(i, 0u, s.cos_theta);
  parity_store(i, 1u, s.sin_theta);
  parity_store(i, 2u, s.density);
  parity_store(i, 3u, s.ratio);
}

void store_result(uint i, sbrdf_sample_result s) {
  parity_store(i, 0u, s.L.x);
  parity_store(i, 1u, s.L.y);
  parity_store(i, 2u, s.L.z);
  parity_store(i, 3u, s.pdf);
  parity_store(i, 4u, s.weight);
  parity_store(i, 5u, s.valid ? 1.0 : 0.0);
}

void main() {
  uint i;
  if (!parity_begin(i)) return;
  uint fn = parity_job.fn;
  switch (fn) {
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
    case SBRDF_PARITY_MODIFIED_SCHLICK_SAMPLE_LOBE: store_lobe(i, sbrdf_modified_schlick_sample_lobe(arg(i, 0u), arg(i, 1u))); return;
    case SBRDF_PARITY_SCHLICK_SAMPLE_LOBE: store_lobe(i, sbrdf_schlick_sample_lobe(arg(i, 0u), arg(i, 1u))); return;
    case SBRDF_PARITY_COSINE_POWER_SAMPLE_LOBE: store_lobe(i, sbrdf_cosine_power_sample_lobe(arg(i, 0u), arg(i, 1u))); return;
    case SBRDF_PARITY_GAUSSIAN_SAMPLE_LOBE: store_lobe(i, sbrdf_gaussian_sample_lobe(arg(i, 0u), arg(i, 1u))); return;
    case SBRDF_PARITY_MODIFIED_SCHLICK_LOBE_PDF: parity_store(i, 0u, sbrdf_modified_schlick_lobe_pdf(arg(i, 0u), arg(i, 1u))); return;
    case SBRDF_PARITY_SCHLICK_LOBE_PDF: parity_store(i, 0u, sbrdf_schlick_lobe_pdf(arg(i, 0u), arg(i, 1u))); return;
    case SBRDF_PARITY_COSINE_POWER_LOBE_PDF: parity_store(i, 0u, sbrdf_cosine_power_lobe_pdf(arg(i, 0u), arg(i, 1u))); return;
    case SBRDF_PARITY_GAUSSIAN_LOBE_PDF: parity_store(i, 0u, sbrdf_gaussian_lobe_pdf(arg(i, 0u), arg(i, 1u))); return;
    case SBRDF_PARITY_SAMPLE:
      // (model, N, V, n, coef, xi1, xi2)
      store_result(i, sbrdf_sample(iarg(i, 0u), varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_MODIFIED_SCHLICK_SAMPLE:
      store_result(i, sbrdf_modified_schlick_sample(varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_MODIFIED_SCHLICK_HALF_SAMPLE:
      store_result(i, sbrdf_modified_schlick_half_sample(varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_SCHLICK_SAMPLE:
      store_result(i, sbrdf_schlick_sample(varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_SCHLICK_HALF_SAMPLE:
      store_result(i, sbrdf_schlick_half_sample(varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_PHONG_SAMPLE:
      store_result(i, sbrdf_phong_sample(varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_BLINN_PHONG_SAMPLE:
      store_result(i, sbrdf_blinn_phong_sample(varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_GAUSSIAN_SAMPLE:
      store_result(i, sbrdf_gaussian_sample(varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_GAUSSIAN_HALF_SAMPLE:
      store_result(i, sbrdf_gaussian_half_sample(varg(i, 1u), varg(i, 4u), arg(i, 7u), arg(i, 8u), arg(i, 9u), arg(i, 10u)));
      return;
    case SBRDF_PARITY_MODIFIED_SCHLICK_PDF: parity_store(i, 0u, sbrdf_modified_schlick_pdf(arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
    case SBRDF_PARITY_MODIFIED_SCHLICK_HALF_PDF: parity_store(i, 0u, sbrdf_modified_schlick_half_pdf(arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
    case SBRDF_PARITY_SCHLICK_PDF: parity_store(i, 0u, sbrdf_schlick_pdf(arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
    case SBRDF_PARITY_SCHLICK_HALF_PDF: parity_store(i, 0u, sbrdf_schlick_half_pdf(arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
    case SBRDF_PARITY_PHONG_PDF: parity_store(i, 0u, sbrdf_phong_pdf(arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
    case SBRDF_PARITY_BLINN_PHONG_PDF: parity_store(i, 0u, sbrdf_blinn_phong_pdf(arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
    case SBRDF_PARITY_GAUSSIAN_PDF: parity_store(i, 0u, sbrdf_gaussian_pdf(arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
    case SBRDF_PARITY_GAUSSIAN_HALF_PDF: parity_store(i, 0u, sbrdf_gaussian_half_pdf(arg(i, 1u), arg(i, 2u), arg(i, 3u), arg(i, 4u))); return;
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
