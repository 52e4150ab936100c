#pragma once
// Catch2 helpers for the Vulkan parity tests (schlickbrdf_vulkan_tests).
//
//   TEST_CASE("my lobe matches its GLSL twin", "[parity][vulkan]") {
//     SBRDF_VK_RUNNER_OR_SKIP(runner);     // compute_runner* runner, or skip/fail and return
//     runner->run(my_lobe_comp_spv, {{0, in}, {1, out}}, &pc, sizeof pc, groups_for(n));
//     ...compare with ulp_distance()...
//     SBRDF_CHECK_NO_VALIDATION_MESSAGES(runner);
//   }
//
// One runner is shared by all test cases of the process. main() (vk_test_main.cpp) also fails
// the run when any validation message appeared, and returns 77 (ctest: skipped) when a test was
// skipped for lack of a device.

#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <string>

#include "parity_suite.hpp"
#include "vk_compute.hpp"

// Workgroup size of every test shader; CMake defines it once for both the GLSL (glslang -D) and
// the C++ side.
#ifndef SBRDF_LOCAL_SIZE
#error "SBRDF_LOCAL_SIZE must come from tests/vulkan/CMakeLists.txt"
#endif

namespace schlickbrdf::gpu::test {

// The process-wide runner, created on first use; nullptr when no device is usable.
compute_runner* shared_runner();
// Why shared_runner() is nullptr (one line).
const std::string& shared_runner_unavailable_reason();
// Records that a test was skipped, so that main() returns the skip code.
void note_skipped();

inline uint32_t groups_for(std::size_t items) { return dispatch_groups(items, SBRDF_LOCAL_SIZE); }

// ulp_distance(a, b): the parity suite's (tests/parity/parity_suite.hpp).
using schlickbrdf::parity::ulp_distance;

}  // namespace schlickbrdf::gpu::test

// Declares `compute_runner* name`. Without a device: FAIL when vulkan_required(), otherwise
// WARN with the reason and return from the test case (reported by ctest as skipped).
#define SBRDF_VK_RUNNER_OR_SKIP(name)                                                                     \
  ::schlickbrdf::gpu::compute_runner* name = ::schlickbrdf::gpu::test::shared_runner();                 \
  if (name == nullptr) {                                                                                \
    if (::schlickbrdf::gpu::vulkan_required())                                                          \
      FAIL("Vulkan is required (CI=true or SCHLICKBRDF_REQUIRE_VULKAN=1) but unavailable: "            \
           << ::schlickbrdf::gpu::test::shared_runner_unavailable_reason());                            \
    WARN("skipped, no Vulkan device: " << ::schlickbrdf::gpu::test::shared_runner_unavailable_reason()); \
    ::schlickbrdf::gpu::test::note_skipped();                                                           \
    return;                                                                                             \
  }                                                                                                     \
  static_cast<void>(0)

// Fails the test with every message the validation layer has reported in this process so far.
#define SBRDF_CHECK_NO_VALIDATION_MESSAGES(runner)                        \
  do {                                                                    \
    for (const std::string& sbrdf_message_ : (runner)->validation_messages()) \
      UNSCOPED_INFO(sbrdf_message_);                                      \
    CHECK((runner)->validation_message_count() == 0);                     \
  } while (false)
