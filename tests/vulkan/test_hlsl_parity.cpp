// The parity suite (tests/parity/parity_suite.hpp) on the HLSL twins: the same parity shaders,
// made HLSL (tests/parity/hlsl_shader.cmake) on shaders/schlickbrdf.hlsl, compiled by glslang's
// HLSL front end to SPIR-V and run on the shared compute runner, lavapipe in CI, with the same two
// checks. Inputs per function: suite_size reduced (10^5) unless SCHLICKBRDF_PARITY_SIZE says
// otherwise. docs/hlsl.md says what this proves and what it cannot (DXC is not packaged here).

#include "parity_test_cases.hpp"
#include "vk_parity_shaders.hpp"

namespace {

namespace parity = schlickbrdf::parity;

parity::suite_size hlsl_size() { return parity::size_from_environment(parity::reduced_size()); }

}  // namespace

#define SBRDF_HLSL_DEVICE(name) SBRDF_VK_PARITY_DEVICE(name, ::schlickbrdf::gpu::test::hlsl_parity_shader)

SBRDF_PARITY_TEST_CASES("HLSL", "[parity][vulkan][hlsl]", SBRDF_HLSL_DEVICE, hlsl_size)

// One source, so one result: the HLSL and the GLSL twin of every function, compiled by glslang's
// two front ends, on the same driver and inputs. Bit-identical required where only + - * / sqrt
// and selects enter; the rest is counted (docs/hlsl.md: glslang optimizes HLSL, not GLSL).
TEST_CASE("HLSL parity: the HLSL and the GLSL twins give the same results on one driver", "[parity][vulkan][hlsl]") {
  SBRDF_HLSL_DEVICE(hlsl);
  ::schlickbrdf::gpu::test::vulkan_parity_backend glsl(*hlsl_runner, ::schlickbrdf::gpu::test::glsl_parity_shader);
  const parity::suite_size z = hlsl_size();
  for (const auto& cases : {parity::common_cases(z), parity::lobe_cases(z), parity::norm_cases(z), parity::brdf_cases(z),
                            parity::vec_cases(z), parity::fast_norm_cases(z), parity::sampling_cases(z)})
    parity::check_same_results(glsl, hlsl, cases);
}
