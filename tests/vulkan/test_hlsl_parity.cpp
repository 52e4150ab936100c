// The parity suite (tests/parity/parity_suite.hpp) on the HLSL twins: the same parity shaders,
// made HLSL (tests/parity/hlsl_shader.cmake) on shaders/schlickbrdf.hlsl, compiled by glslang's
// HLSL front end to SPIR-V and run on the shared compute runner, lavapipe in CI, with the same two
// checks, and compared with the GLSL twins' results on the same driver. Inputs per function:
// suite_size reduced (10^5) unless SCHLICKBRDF_PARITY_SIZE says otherwise. docs/hlsl.md says what
// this proves and what it cannot (DXC is not packaged here).

#include "parity_test_cases.hpp"
#include "vk_parity_shaders.hpp"

namespace {

namespace parity = schlickbrdf::parity;

parity::suite_size hlsl_size() { return parity::size_from_environment("HLSL", parity::reduced_size()); }

}  // namespace

#define SBRDF_HLSL_DEVICE(name) SBRDF_VK_PARITY_DEVICE(name, ::schlickbrdf::gpu::test::hlsl_parity_shader)
// One source, so one result: each group case also runs the GLSL twins, compiled by glslang's other
// front end, on the same driver and inputs, and compares them with the HLSL results it already
// has. Bit-identical required where only + - * / sqrt and selects enter; the rest is counted
// (docs/hlsl.md: glslang optimizes HLSL, not GLSL).
#define SBRDF_HLSL_GLSL_TWIN(name, device)                                                                  \
  ::schlickbrdf::gpu::test::vulkan_parity_backend name##_glsl(*device##_runner,                           \
                                                              ::schlickbrdf::gpu::test::glsl_parity_shader); \
  ::schlickbrdf::parity::backend* name = &name##_glsl

SBRDF_PARITY_TEST_CASES("HLSL", "[parity][vulkan][hlsl]", SBRDF_HLSL_DEVICE, SBRDF_HLSL_GLSL_TWIN, hlsl_size)
