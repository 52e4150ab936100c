#pragma once
// The SPIR-V of the parity shaders per group, for the Vulkan runners: glsl_parity_shader (the
// GLSL twins, shaders compiled from tests/parity/shaders) and hlsl_parity_shader (the same
// shaders on the HLSL twins, through glslang's HLSL front end). Header-only: each test file that
// includes it uses the tables it needs.

#include "parity_brdf_comp_hlsl_spv.h"
#include "parity_brdf_comp_spv.h"
#include "parity_common_comp_hlsl_spv.h"
#include "parity_common_comp_spv.h"
#include "parity_constants_comp_hlsl_spv.h"
#include "parity_constants_comp_spv.h"
#include "parity_fast_norm_comp_hlsl_spv.h"
#include "parity_fast_norm_comp_spv.h"
#include "parity_lobes_comp_hlsl_spv.h"
#include "parity_materials_comp_hlsl_spv.h"
#include "parity_materials_comp_spv.h"
#include "parity_lobes_comp_spv.h"
#include "parity_norms_comp_hlsl_spv.h"
#include "parity_norms_comp_spv.h"
#include "parity_probe_comp_hlsl_spv.h"
#include "parity_probe_comp_spv.h"
#include "parity_sampling_comp_hlsl_spv.h"
#include "parity_sampling_comp_spv.h"
#include "parity_vec_comp_hlsl_spv.h"
#include "parity_vec_comp_spv.h"
#include "vk_parity_backend.hpp"

namespace schlickbrdf::gpu::test {

// One row per group: the GLSL build's words, then the HLSL build's.
#define SBRDF_PARITY_SPIRV_ROW(g, stem) \
  case parity::group::g: return hlsl ? spirv_code{stem##_comp_hlsl_spv, stem##_comp_hlsl_spv_words} \
                                     : spirv_code{stem##_comp_spv, stem##_comp_spv_words};

inline spirv_code parity_shader(parity::group g, bool hlsl) {
  switch (g) {
    SBRDF_PARITY_SPIRV_ROW(common, parity_common)
    SBRDF_PARITY_SPIRV_ROW(lobes, parity_lobes)
    SBRDF_PARITY_SPIRV_ROW(norms, parity_norms)
    SBRDF_PARITY_SPIRV_ROW(brdf, parity_brdf)
    SBRDF_PARITY_SPIRV_ROW(vec, parity_vec)
    SBRDF_PARITY_SPIRV_ROW(fast_norm, parity_fast_norm)
    SBRDF_PARITY_SPIRV_ROW(sampling, parity_sampling)
    SBRDF_PARITY_SPIRV_ROW(materials, parity_materials)
    SBRDF_PARITY_SPIRV_ROW(constants, parity_constants)
    SBRDF_PARITY_SPIRV_ROW(probe, parity_probe)
  }
  return {nullptr, 0};
}
#undef SBRDF_PARITY_SPIRV_ROW

inline spirv_code glsl_parity_shader(parity::group g) { return parity_shader(g, false); }
inline spirv_code hlsl_parity_shader(parity::group g) { return parity_shader(g, true); }

}  // namespace schlickbrdf::gpu::test
