// The parity suite (tests/parity/parity_suite.hpp) on the HLSL twins: the same parity shaders,
// made HLSL (tests/parity/hlsl_shader.cmake) on shaders/schlickbrdf.hlsl, compiled by glslang's
// HLSL front end to SPIR-V and run on the shared compute runner, lavapipe in CI, with the same two
// checks. Inputs per function: suite_size reduced (10^5) unless SCHLICKBRDF_PARITY_SIZE says
// otherwise. docs/hlsl.md says what this proves and what it cannot (DXC is not packaged here).

#include "parity_suite.hpp"

#include <vector>

#include "parity_brdf_comp_hlsl_spv.h"
#include "parity_common_comp_hlsl_spv.h"
#include "parity_constants_comp_hlsl_spv.h"
#include "parity_fast_norm_comp_hlsl_spv.h"
#include "parity_lobes_comp_hlsl_spv.h"
#include "parity_norms_comp_hlsl_spv.h"
#include "parity_probe_comp_hlsl_spv.h"
#include "parity_sampling_comp_hlsl_spv.h"
#include "parity_vec_comp_hlsl_spv.h"
#include "parity_brdf_comp_spv.h"
#include "parity_common_comp_spv.h"
#include "parity_fast_norm_comp_spv.h"
#include "parity_lobes_comp_spv.h"
#include "parity_norms_comp_spv.h"
#include "parity_sampling_comp_spv.h"
#include "parity_vec_comp_spv.h"
#include "vk_parity_backend.hpp"

namespace {

namespace parity = schlickbrdf::parity;
using parity::group;
using schlickbrdf::gpu::test::spirv_code;

spirv_code hlsl_shader(group g) {
  switch (g) {
    case group::common: return {parity_common_comp_hlsl_spv, parity_common_comp_hlsl_spv_words};
    case group::lobes: return {parity_lobes_comp_hlsl_spv, parity_lobes_comp_hlsl_spv_words};
    case group::norms: return {parity_norms_comp_hlsl_spv, parity_norms_comp_hlsl_spv_words};
    case group::brdf: return {parity_brdf_comp_hlsl_spv, parity_brdf_comp_hlsl_spv_words};
    case group::vec: return {parity_vec_comp_hlsl_spv, parity_vec_comp_hlsl_spv_words};
    case group::fast_norm: return {parity_fast_norm_comp_hlsl_spv, parity_fast_norm_comp_hlsl_spv_words};
    case group::sampling: return {parity_sampling_comp_hlsl_spv, parity_sampling_comp_hlsl_spv_words};
    case group::constants: return {parity_constants_comp_hlsl_spv, parity_constants_comp_hlsl_spv_words};
    case group::probe: return {parity_probe_comp_hlsl_spv, parity_probe_comp_hlsl_spv_words};
  }
  return {nullptr, 0};
}

// The GLSL twins' shaders, for the direct comparison.
spirv_code glsl_shader(group g) {
  switch (g) {
    case group::common: return {parity_common_comp_spv, parity_common_comp_spv_words};
    case group::lobes: return {parity_lobes_comp_spv, parity_lobes_comp_spv_words};
    case group::norms: return {parity_norms_comp_spv, parity_norms_comp_spv_words};
    case group::brdf: return {parity_brdf_comp_spv, parity_brdf_comp_spv_words};
    case group::vec: return {parity_vec_comp_spv, parity_vec_comp_spv_words};
    case group::fast_norm: return {parity_fast_norm_comp_spv, parity_fast_norm_comp_spv_words};
    case group::sampling: return {parity_sampling_comp_spv, parity_sampling_comp_spv_words};
    case group::constants:
    case group::probe: break;  // compared with the C++ (and the driver model) only
  }
  return {nullptr, 0};
}

parity::suite_size hlsl_size() { return parity::size_from_environment(parity::reduced_size()); }

}  // namespace

#define SBRDF_HLSL_DEVICE(name) SBRDF_VK_PARITY_DEVICE(name, hlsl_shader)

TEST_CASE("HLSL parity: common helpers and the rational moment", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(device);
  parity::run_cases(device, parity::common_cases(hlsl_size()));
}

TEST_CASE("HLSL parity: lobes", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(device);
  parity::run_cases(device, parity::lobe_cases(hlsl_size()));
}

TEST_CASE("HLSL parity: normalizations, moments and energies", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(device);
  parity::run_cases(device, parity::norm_cases(hlsl_size()));
}

TEST_CASE("HLSL parity: BRDFs from the three cosines", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(device);
  parity::run_cases(device, parity::brdf_cases(hlsl_size()));
}

TEST_CASE("HLSL parity: vector wrappers", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(device);
  parity::run_cases(device, parity::vec_cases(hlsl_size()));
}

TEST_CASE("HLSL parity: fast normalizations", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(device);
  parity::run_cases(device, parity::fast_norm_cases(hlsl_size()));
}

TEST_CASE("HLSL parity: importance sampling", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(device);
  parity::run_cases(device, parity::sampling_cases(hlsl_size()));
}

TEST_CASE("HLSL parity: constants and the expansion of the model list agree bit for bit", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(device);
  parity::check_constants(device);
}

// The driver model behind check 1, through HLSL's built-ins (glslang maps them to the same
// SPIR-V instructions as GLSL's).
TEST_CASE("HLSL parity: the driver's exp, exp2, log, log2, pow, sin, cos fit the lavapipe model, acos is measured", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(device);
  parity::check_driver_model(device, hlsl_size());
}

// One source, so one result: the HLSL and the GLSL twin of every function, compiled by glslang's
// two front ends, on the same driver and inputs. Bit-identical required where only + - * / sqrt
// and selects enter; the rest is counted (docs/hlsl.md: glslang optimizes HLSL, not GLSL).
TEST_CASE("HLSL parity: the HLSL and the GLSL twins give the same results on one driver", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(hlsl);
  ::schlickbrdf::gpu::test::vulkan_parity_backend glsl(*hlsl_runner, glsl_shader);
  const parity::suite_size z = hlsl_size();
  for (const auto& cases : {parity::common_cases(z), parity::lobe_cases(z), parity::norm_cases(z), parity::brdf_cases(z),
                            parity::vec_cases(z), parity::fast_norm_cases(z), parity::sampling_cases(z)})
    parity::check_same_results(glsl, hlsl, cases);
}
