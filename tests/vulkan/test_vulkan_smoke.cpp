// Smoke tests of the Vulkan parity harness itself: device selection, argument checks, a
// bit-exact GPU-vs-CPU comparison of a*b + c, and a clean validation layer. The lobe parity
// tests (test_glsl_parity*.cpp) build on the same runner.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include "smoke_comp_spv.h"
#include "vk_test_support.hpp"
#include "vulkan_context.hpp"

namespace {

using schlickbrdf::gpu::buffer_binding;
using schlickbrdf::gpu::choose_vk_device;
using schlickbrdf::gpu::compute_runner;
using schlickbrdf::gpu::run_timing;
using schlickbrdf::gpu::vulkan_error;
using schlickbrdf::gpu::test::groups_for;
using schlickbrdf::gpu::test::ulp_distance;

// 2^16 inputs: enough to hit every rounding case of a*b + c many times, fast on lavapipe.
constexpr std::size_t kSmokeCount = std::size_t(1) << 16;
// 2^20 inputs: the size of a parity sweep; this dispatch is also the timing printed.
constexpr std::size_t kLargeCount = std::size_t(1) << 20;
// Input exponents stay in [-20, 20], so products and sums are normal floats (no overflow, no
// subnormal results): the test checks rounding, not the driver's denormal policy, which
// SPIR-V leaves open without DenormPreserve.
constexpr int kMinExponent = -20;
constexpr int kMaxExponent = 20;
constexpr uint32_t kSeed = 0x5b7df00du;
// Bit-identical results are expected: +, * are correctly rounded in Vulkan, `precise` forbids
// contraction in the shader and -ffp-contract=off in the C++.
constexpr uint32_t kMaxUlp = 0;

// C++ twin of smoke_mad() in shaders/smoke_common.glsl.
float smoke_mad(float a, float b, float c) { return a * b + c; }

// Uniformly random sign, exponent in [kMinExponent, kMaxExponent] and mantissa, built from
// mt19937's raw output (fully specified by the standard, unlike the distributions), so every
// standard library generates the same inputs.
float random_float(std::mt19937& gen) {
  const uint32_t bits = gen();
  const uint32_t span = uint32_t(kMaxExponent - kMinExponent + 1);
  const int exponent = kMinExponent + int(gen() % span);
  const uint32_t u = (bits & 0x807fffffu) | (uint32_t(exponent + 127) << 23);
  float f;
  std::memcpy(&f, &u, sizeof f);
  return f;
}

struct smoke_data {
  std::vector<float> a, b, c, gpu, cpu;
};

smoke_data make_smoke_data(std::size_t n) {
  smoke_data d;
  std::mt19937 gen(kSeed);
  d.a.resize(n);
  d.b.resize(n);
  d.c.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    d.a[i] = random_float(gen);
    d.b[i] = random_float(gen);
    d.c[i] = random_float(gen);
  }
  d.gpu.assign(n, 0.0f);
  d.cpu.resize(n);
  for (std::size_t i = 0; i < n; ++i) d.cpu[i] = smoke_mad(d.a[i], d.b[i], d.c[i]);
  return d;
}

run_timing run_smoke(compute_runner& runner, smoke_data& d) {
  const uint32_t count = static_cast<uint32_t>(d.a.size());
  const std::vector<float>& a = d.a;  // const: input only, not read back
  const std::vector<float>& b = d.b;
  const std::vector<float>& c = d.c;
  return runner.run(smoke_comp_spv, {{0, a}, {1, b}, {2, c}, {3, d.gpu}}, &count, sizeof count, groups_for(count));
}

void check_bit_exact(const smoke_data& d) {
  uint32_t worst = 0;
  std::size_t worst_i = 0, mismatches = 0;
  for (std::size_t i = 0; i < d.cpu.size(); ++i) {
    const uint32_t u = ulp_distance(d.gpu[i], d.cpu[i]);
    if (u > 0) ++mismatches;
    if (u > worst) {
      worst = u;
      worst_i = i;
    }
  }
  INFO("a=" << d.a[worst_i] << " b=" << d.b[worst_i] << " c=" << d.c[worst_i] << " gpu=" << d.gpu[worst_i]
            << " cpu=" << d.cpu[worst_i] << " (index " << worst_i << ")");
  CAPTURE(mismatches, d.cpu.size());
  CHECK(worst <= kMaxUlp);
}

bool validation_requested() {
  const char* v = std::getenv("SCHLICKBRDF_VK_VALIDATION");
  return !(v && std::string(v) == "0");
}

}  // namespace

TEST_CASE("device choice: empty name picks the first, otherwise a case-insensitive substring", "[vulkan]") {
  const std::vector<std::string> names = {"NVIDIA GeForce RTX 4090", "llvmpipe (LLVM 15.0.6, 256 bits)"};
  CHECK(choose_vk_device(names, "").index == 0);
  CHECK(choose_vk_device(names, "LLVMpipe").index == 1);
  CHECK(choose_vk_device(names, "geforce").index == 0);
  const auto none = choose_vk_device(names, "radeon");
  CHECK(none.index == -1);
  CHECK(none.reason.find("llvmpipe") != std::string::npos);  // the reason lists what exists
  CHECK(choose_vk_device({}, "").index == -1);
}

TEST_CASE("the C++ twin is built without FMA contraction", "[vulkan]") {
  // a*b = 1 + 2^-11 + 2^-24 rounds (tie to even) to 1 + 2^-11, so unfused a*b + c is 0 while a
  // fused multiply-add gives 2^-24. volatile keeps the compiler from folding the constants.
  volatile float a = 1.0f + 1.0f / 4096.0f;
  volatile float c = -(1.0f + 1.0f / 2048.0f);
  CHECK(smoke_mad(a, a, c) == 0.0f);
}

TEST_CASE("the Vulkan device and validation state are reported", "[vulkan]") {
  SBRDF_VK_RUNNER_OR_SKIP(runner);
  std::printf("vulkan: %s\nvulkan: device '%s', validation %s, instance+device creation %.1f ms\n",
              runner->driver_info().c_str(), runner->device_name().c_str(),
              runner->validation_enabled() ? "on" : "off", runner->creation_ms());
  CHECK(!runner->device_name().empty());
}

TEST_CASE("a*b + c on the GPU is bit-identical to the C++ for 2^16 seeded inputs", "[vulkan]") {
  SBRDF_VK_RUNNER_OR_SKIP(runner);
  smoke_data d = make_smoke_data(kSmokeCount);
  run_smoke(*runner, d);
  check_bit_exact(d);
  SBRDF_CHECK_NO_VALIDATION_MESSAGES(runner);
}

TEST_CASE("a 2^20-element dispatch is bit-identical and its timing is printed", "[vulkan]") {
  SBRDF_VK_RUNNER_OR_SKIP(runner);
  smoke_data d = make_smoke_data(kLargeCount);
  const run_timing t = run_smoke(*runner, d);
  std::printf("vulkan: 2^20 elements: pipeline %.2f ms, upload %.2f ms, dispatch %.2f ms, download %.2f ms, "
              "total %.2f ms\n",
              t.pipeline_ms, t.upload_ms, t.dispatch_ms, t.download_ms, t.total_ms);
  check_bit_exact(d);
  SBRDF_CHECK_NO_VALIDATION_MESSAGES(runner);
}

TEST_CASE("bad run() arguments are rejected with a message before any Vulkan call", "[vulkan]") {
  SBRDF_VK_RUNNER_OR_SKIP(runner);
  std::vector<float> x(64), y(64);
  const uint32_t count = 64;
  CHECK_THROWS_WITH(runner->run(smoke_comp_spv, {{0, x}, {0, y}}, &count, sizeof count, 1),
                    Catch::Contains("binding 0 appears twice"));
  CHECK_THROWS_WITH(runner->run(smoke_comp_spv, {{0, x}}, &count, 2, 1), Catch::Contains("multiple of 4"));
  CHECK_THROWS_WITH(runner->run(smoke_comp_spv, {{0, x}}, &count, sizeof count, 0), Catch::Contains("workgroup"));
  std::vector<float> empty;
  CHECK_THROWS_WITH(runner->run(smoke_comp_spv, {{0, empty}}, &count, sizeof count, 1), Catch::Contains("no data"));
  const uint32_t not_spirv[] = {1, 2, 3};
  CHECK_THROWS_WITH(runner->run(not_spirv, {{0, x}}, &count, sizeof count, 1), Catch::Contains("not SPIR-V"));
  CHECK_THROWS_AS(schlickbrdf::gpu::dispatch_groups(std::size_t(65536) * 64 + 1, 64), vulkan_error);
  SBRDF_CHECK_NO_VALIDATION_MESSAGES(runner);
}

TEST_CASE("the validation layer is active and silent for the smoke dispatch", "[vulkan][validation]") {
  SBRDF_VK_RUNNER_OR_SKIP(runner);
  if (!runner->validation_enabled()) {
    if (schlickbrdf::gpu::vulkan_required() && validation_requested())
      FAIL("VK_LAYER_KHRONOS_validation (with VK_EXT_debug_utils) is not available: install "
           "vulkan-validationlayers, or set SCHLICKBRDF_VK_VALIDATION=0 to run without it");
    WARN("skipped: validation layer disabled or not installed");
    schlickbrdf::gpu::test::note_skipped();
    return;
  }
  smoke_data d = make_smoke_data(1000);  // not a multiple of the workgroup size: tail guard used
  run_smoke(*runner, d);
  check_bit_exact(d);
  SBRDF_CHECK_NO_VALIDATION_MESSAGES(runner);
}

TEST_CASE("a descriptor layout that does not match the shader throws instead of dispatching",
          "[vulkan][validation]") {
  SBRDF_VK_RUNNER_OR_SKIP(shared);
  if (!shared->validation_enabled()) {
    // Without the layer this run would be undefined behaviour (a missing descriptor).
    WARN("skipped: needs the validation layer");
    schlickbrdf::gpu::test::note_skipped();
    return;
  }
  // A runner of its own, so that the expected messages do not mix with the shared runner's,
  // which main() fails on.
  std::string why_not;
  const auto runner = compute_runner::create(why_not);
  REQUIRE(runner != nullptr);
  std::vector<float> x(64);
  const uint32_t count = 64;
  // smoke.comp uses bindings 0..3; only 0 is given.
  CHECK_THROWS_WITH(runner->run(smoke_comp_spv, {{0, x}}, &count, sizeof count, 1),
                    Catch::Contains("validation error during pipeline creation"));
  CHECK(runner->validation_message_count() > 0);
}
