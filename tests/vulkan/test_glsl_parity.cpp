// The GLSL parity suite (tests/parity/parity_suite.hpp) on Vulkan: the parity shaders as SPIR-V
// (glslang at build time) on the shared compute runner, lavapipe in CI. Inputs per function:
// suite_size standard (2.5 10^5, every edge case and neighbourhood of full) unless
// SCHLICKBRDF_PARITY_SIZE says otherwise: full (10^6) for the record (docs/parity.md records a
// run), reduced in the asan-ubsan preset.

#include "parity_test_cases.hpp"
#include "vk_parity_shaders.hpp"

namespace {

schlickbrdf::parity::suite_size glsl_size() {
  return schlickbrdf::parity::size_from_environment("GLSL", schlickbrdf::parity::standard_size());
}

}  // namespace

#define SBRDF_GLSL_DEVICE(name) SBRDF_VK_PARITY_DEVICE(name, ::schlickbrdf::gpu::test::glsl_parity_shader)

SBRDF_PARITY_TEST_CASES("GLSL", "[parity][vulkan]", SBRDF_GLSL_DEVICE, SBRDF_PARITY_NO_TWIN, glsl_size)
