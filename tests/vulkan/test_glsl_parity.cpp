// The GLSL parity suite (tests/parity/parity_suite.hpp) on Vulkan: the parity shaders as SPIR-V
// (glslang at build time) on the shared compute runner, lavapipe in CI. Inputs per function:
// suite_size full (10^6) unless SCHLICKBRDF_PARITY_SIZE says otherwise (the asan-ubsan preset:
// reduced). docs/parity.md records a run.

#include "parity_suite.hpp"

#include <vector>

#include "parity_brdf_comp_spv.h"
#include "parity_common_comp_spv.h"
#include "parity_constants_comp_spv.h"
#include "parity_fast_norm_comp_spv.h"
#include "parity_lobes_comp_spv.h"
#include "parity_norms_comp_spv.h"
#include "parity_probe_comp_spv.h"
#include "parity_sampling_comp_spv.h"
#include "parity_vec_comp_spv.h"
#include "vk_parity_backend.hpp"

namespace {

namespace parity = schlickbrdf::parity;
using parity::group;
using schlickbrdf::gpu::test::spirv_code;

spirv_code glsl_shader(group g) {
  switch (g) {
    case group::common: return {parity_common_comp_spv, parity_common_comp_spv_words};
    case group::lobes: return {parity_lobes_comp_spv, parity_lobes_comp_spv_words};
    case group::norms: return {parity_norms_comp_spv, parity_norms_comp_spv_words};
    case group::brdf: return {parity_brdf_comp_spv, parity_brdf_comp_spv_words};
    case group::vec: return {parity_vec_comp_spv, parity_vec_comp_spv_words};
    case group::fast_norm: return {parity_fast_norm_comp_spv, parity_fast_norm_comp_spv_words};
    case group::sampling: return {parity_sampling_comp_spv, parity_sampling_comp_spv_words};
    case group::constants: return {parity_constants_comp_spv, parity_constants_comp_spv_words};
    case group::probe: return {parity_probe_comp_spv, parity_probe_comp_spv_words};
  }
  return {nullptr, 0};
}

parity::suite_size vulkan_size() { return parity::size_from_environment(parity::full_size()); }

}  // namespace

#define SBRDF_GLSL_DEVICE(name) SBRDF_VK_PARITY_DEVICE(name, glsl_shader)

TEST_CASE("GLSL parity: common.glsl helpers and the rational moment", "[parity][vulkan]") {
  SBRDF_GLSL_DEVICE(device);
  parity::run_cases(device, parity::common_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: lobes", "[parity][vulkan]") {
  SBRDF_GLSL_DEVICE(device);
  parity::run_cases(device, parity::lobe_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: normalizations, moments and energies", "[parity][vulkan]") {
  SBRDF_GLSL_DEVICE(device);
  parity::run_cases(device, parity::norm_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: BRDFs from the three cosines", "[parity][vulkan]") {
  SBRDF_GLSL_DEVICE(device);
  parity::run_cases(device, parity::brdf_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: vector wrappers", "[parity][vulkan]") {
  SBRDF_GLSL_DEVICE(device);
  parity::run_cases(device, parity::vec_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: fast normalizations", "[parity][vulkan]") {
  SBRDF_GLSL_DEVICE(device);
  parity::run_cases(device, parity::fast_norm_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: importance sampling", "[parity][vulkan]") {
  SBRDF_GLSL_DEVICE(device);
  parity::run_cases(device, parity::sampling_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: constants and the GLSL expansion of the model list agree bit for bit", "[parity][vulkan]") {
  SBRDF_GLSL_DEVICE(device);
  parity::check_constants(device);
}

// The driver model behind check 1 (parity_interval.hpp, lavapipe_model): the built-ins alone,
// on their ranges in the core, against double. Fails when the device is not lavapipe 22.3.6 as
// measured; then the check-1 results of the transcendental functions do not apply either.
TEST_CASE("GLSL parity: the driver's exp, exp2, log, log2, pow, sin, cos fit the lavapipe model, acos is measured", "[parity][vulkan]") {
  SBRDF_GLSL_DEVICE(device);
  parity::check_driver_model(device, vulkan_size());
}
