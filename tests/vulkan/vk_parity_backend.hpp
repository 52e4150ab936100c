#pragma once
// The parity suite's device (parity::backend, tests/parity/parity_suite.hpp) on the shared Vulkan
// compute runner: bindings 0 (inputs), 1 (results), 2 (jobs), the SPIR-V of each group from a
// table. Two tables use it: the GLSL twins' shaders (test_glsl_parity.cpp) and the same shaders
// on the HLSL twins (test_hlsl_parity.cpp).

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "parity_suite.hpp"
#include "vk_test_support.hpp"

namespace schlickbrdf::gpu::test {

struct spirv_code {
  const std::uint32_t* words;
  std::size_t count;
};
using spirv_table = spirv_code (*)(parity::group);

class vulkan_parity_backend final : public parity::backend {
 public:
  vulkan_parity_backend(compute_runner& runner, spirv_table shaders) : runner_(runner), shaders_(shaders) {}

  parity::run_timing run(parity::group g, const std::vector<float>& args, std::vector<float>& results,
                         const std::vector<parity::parity_job>& jobs, std::size_t max_count) override {
    const spirv_code s = shaders_(g);
    REQUIRE(s.words != nullptr);
    const run_timing t = runner_.run(s.words, s.count, {{0, args}, {1, results}, {2, jobs}}, nullptr, 0,
                                     groups_for(max_count), std::uint32_t(jobs.size()));
    return {t.pipeline_ms, t.upload_ms, t.dispatch_ms, t.download_ms, t.total_ms};
  }
  std::string describe() const override { return runner_.driver_info(); }
  std::vector<std::string> messages() const override { return runner_.validation_messages(); }

 private:
  compute_runner& runner_;
  spirv_table shaders_;
};

}  // namespace schlickbrdf::gpu::test

// Declares `vulkan_parity_backend name` on the shared runner with the shader table, or skips /
// fails the test case (SBRDF_VK_RUNNER_OR_SKIP).
#define SBRDF_VK_PARITY_DEVICE(name, table) \
  SBRDF_VK_RUNNER_OR_SKIP(name##_runner);   \
  ::schlickbrdf::gpu::test::vulkan_parity_backend name(*name##_runner, table)
