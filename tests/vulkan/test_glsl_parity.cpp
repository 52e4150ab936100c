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
#include "vk_test_support.hpp"

namespace {

namespace parity = schlickbrdf::parity;
using parity::group;

struct spirv {
  const std::uint32_t* words;
  std::size_t count;
};

spirv shader_of(group g) {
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

// The shared compute runner as the suite's device: bindings 0 (inputs), 1 (results), 2 (jobs).
class vulkan_backend final : public parity::backend {
 public:
  explicit vulkan_backend(schlickbrdf::gpu::compute_runner& runner) : runner_(runner) {}

  parity::run_timing run(group g, const std::vector<float>& args, std::vector<float>& results,
                         const std::vector<parity::parity_job>& jobs, std::size_t max_count) override {
    const spirv s = shader_of(g);
    const schlickbrdf::gpu::run_timing t =
        runner_.run(s.words, s.count, {{0, args}, {1, results}, {2, jobs}}, nullptr, 0,
                    schlickbrdf::gpu::test::groups_for(max_count), std::uint32_t(jobs.size()));
    return {t.pipeline_ms, t.upload_ms, t.dispatch_ms, t.download_ms, t.total_ms};
  }
  std::string describe() const override { return runner_.driver_info(); }
  std::vector<std::string> messages() const override { return runner_.validation_messages(); }

 private:
  schlickbrdf::gpu::compute_runner& runner_;
};

parity::suite_size vulkan_size() { return parity::size_from_environment(parity::full_size()); }

}  // namespace

// Declares `vulkan_backend name` on the shared runner, or skips / fails the test case.
#define SBRDF_VK_PARITY_DEVICE(name)    \
  SBRDF_VK_RUNNER_OR_SKIP(name##_runner); \
  vulkan_backend name(*name##_runner)

TEST_CASE("GLSL parity: common.glsl helpers and the rational moment", "[parity][vulkan]") {
  SBRDF_VK_PARITY_DEVICE(device);
  parity::run_cases(device, parity::common_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: lobes", "[parity][vulkan]") {
  SBRDF_VK_PARITY_DEVICE(device);
  parity::run_cases(device, parity::lobe_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: normalizations, moments and energies", "[parity][vulkan]") {
  SBRDF_VK_PARITY_DEVICE(device);
  parity::run_cases(device, parity::norm_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: BRDFs from the three cosines", "[parity][vulkan]") {
  SBRDF_VK_PARITY_DEVICE(device);
  parity::run_cases(device, parity::brdf_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: vector wrappers", "[parity][vulkan]") {
  SBRDF_VK_PARITY_DEVICE(device);
  parity::run_cases(device, parity::vec_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: fast normalizations", "[parity][vulkan]") {
  SBRDF_VK_PARITY_DEVICE(device);
  parity::run_cases(device, parity::fast_norm_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: importance sampling", "[parity][vulkan]") {
  SBRDF_VK_PARITY_DEVICE(device);
  parity::run_cases(device, parity::sampling_cases(vulkan_size()));
}

TEST_CASE("GLSL parity: constants and the GLSL expansion of the model list agree bit for bit", "[parity][vulkan]") {
  SBRDF_VK_PARITY_DEVICE(device);
  parity::check_constants(device);
}

// The driver model behind check 1 (parity_interval.hpp, lavapipe_model): the built-ins alone,
// on their ranges in the core, against double. Fails when the device is not lavapipe 22.3.6 as
// measured; then the check-1 results of the transcendental functions do not apply either.
TEST_CASE("GLSL parity: the driver's exp, exp2, log, log2, pow, sin, cos fit the lavapipe model, acos is measured", "[parity][vulkan]") {
  SBRDF_VK_PARITY_DEVICE(device);
  parity::check_driver_model(device, vulkan_size());
}
