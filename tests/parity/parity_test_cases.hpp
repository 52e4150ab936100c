#pragma once
// The parity suite's Catch2 test cases, defined once for every runner (Vulkan GLSL, Vulkan HLSL,
// OpenGL ES): one test case per group of parity_suite.hpp, then the constants and the driver
// probe. A runner writes
//   SBRDF_PARITY_TEST_CASES("GLSL", "[parity][vulkan]", MY_DEVICE, SBRDF_PARITY_NO_TWIN, my_size)
// where MY_DEVICE(name) declares its parity::backend `name` (or skips / fails the test case),
// my_size() returns the parity::suite_size, and TWIN(name, device) declares `parity::backend* name`:
// nullptr (SBRDF_PARITY_NO_TWIN), or a second backend on the device's driver whose results each
// group case compares with the device's (run_cases; the HLSL runner's GLSL twins).

#include <catch2/catch.hpp>

#include "parity_suite.hpp"

#define SBRDF_PARITY_NO_TWIN(name, device) ::schlickbrdf::parity::backend* name = nullptr

#define SBRDF_PARITY_GROUP_CASE(LABEL, TAGS, DEVICE, TWIN, SIZE, TITLE, CASES)        \
  TEST_CASE(LABEL " parity: " TITLE, TAGS) {                                         \
    DEVICE(device);                                                                  \
    TWIN(twin, device);                                                              \
    ::schlickbrdf::parity::run_cases(device, ::schlickbrdf::parity::CASES(SIZE()), twin); \
  }

#define SBRDF_PARITY_TEST_CASES(LABEL, TAGS, DEVICE, TWIN, SIZE)                                                     \
  SBRDF_PARITY_GROUP_CASE(LABEL, TAGS, DEVICE, TWIN, SIZE, "common helpers and the rational moment", common_cases)   \
  SBRDF_PARITY_GROUP_CASE(LABEL, TAGS, DEVICE, TWIN, SIZE, "lobes", lobe_cases)                                       \
  SBRDF_PARITY_GROUP_CASE(LABEL, TAGS, DEVICE, TWIN, SIZE, "normalizations, moments and energies", norm_cases)        \
  SBRDF_PARITY_GROUP_CASE(LABEL, TAGS, DEVICE, TWIN, SIZE, "BRDFs from the three cosines", brdf_cases)                \
  SBRDF_PARITY_GROUP_CASE(LABEL, TAGS, DEVICE, TWIN, SIZE, "vector wrappers", vec_cases)                              \
  SBRDF_PARITY_GROUP_CASE(LABEL, TAGS, DEVICE, TWIN, SIZE, "fast normalizations", fast_norm_cases)                    \
  SBRDF_PARITY_GROUP_CASE(LABEL, TAGS, DEVICE, TWIN, SIZE, "importance sampling", sampling_cases)                     \
  SBRDF_PARITY_GROUP_CASE(LABEL, TAGS, DEVICE, TWIN, SIZE, "energy-correct materials", material_cases)                \
  TEST_CASE(LABEL " parity: constants and the expansion of the model list agree bit for bit", TAGS) {           \
    DEVICE(device);                                                                                            \
    ::schlickbrdf::parity::check_constants(device);                                                            \
  }                                                                                                            \
  /* The driver model behind check 1 (parity_interval.hpp, lavapipe_model): the built-ins alone,  */           \
  /* on their ranges in the core, against double. Fails when the device does not behave as       */            \
  /* measured; then the check-1 results of the transcendental functions do not apply either.     */            \
  TEST_CASE(LABEL " parity: the driver's exp, exp2, log, log2, pow, sin, cos fit the lavapipe model, acos is measured", \
            TAGS) {                                                                                            \
    DEVICE(device);                                                                                            \
    ::schlickbrdf::parity::check_driver_model(device, SIZE());                                                 \
  }
