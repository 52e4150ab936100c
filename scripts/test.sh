#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest):
#   1. the Release build (GCC, -Wall -Wextra -Wpedantic -Werror on our targets): the whole suite,
#      with a 5-second contract-fuzzer run;
#   2. the asan-ubsan preset (Clang, AddressSanitizer + UndefinedBehaviorSanitizer, -Werror): the
#      whole suite again but the shader compile tests (label glslang: glslangValidator on the same
#      files as in stage 1), plus the 30-second libFuzzer run on the CLI.
# Both stages also build the consumer projects (tests/consumer), the -ffast-math edge tests
# (tests/fast_math) and the CUDA compile tests (tests/cuda, nvcc from PyPI: scripts/cuda.sh), each
# with that stage's compiler.
# In CI (CI=true) or with SCHLICKBRDF_REQUIRE_VULKAN=1 a missing Vulkan device fails the suite
# instead of skipping; likewise a missing OpenGL ES device (EGL surfaceless) with
# SCHLICKBRDF_REQUIRE_GLES=1, and a missing headless Chromium (the WebGL2 page) with
# SCHLICKBRDF_REQUIRE_WEBGL=1. SCHLICKBRDF_SKIP_SANITIZERS=1 runs stage 1 only (quick local iteration).
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
source scripts/cuda.sh
schlickbrdf_install_packages
schlickbrdf_install_nvcc  # sets SCHLICKBRDF_NVCC (empty if it cannot be installed: tests/cuda skip)
if [ "${CI:-}" = "true" ]; then export SCHLICKBRDF_REQUIRE_VULKAN=1 SCHLICKBRDF_REQUIRE_GLES=1 SCHLICKBRDF_REQUIRE_WEBGL=1; fi
jobs="$(nproc)"

echo "== stage 1: Release build and tests"
schlickbrdf_build "-DSCHLICKBRDF_NVCC=$SCHLICKBRDF_NVCC"
ctest --test-dir build --output-on-failure -j"$jobs"

if [ "${SCHLICKBRDF_SKIP_SANITIZERS:-0}" = "1" ]; then
  echo "== stage 2 skipped (SCHLICKBRDF_SKIP_SANITIZERS=1)"
  exit 0
fi
echo "== stage 2: asan-ubsan build (Clang) and tests"
# The preset's test environment (leak checking, lavapipe kept mapped): tests/sanitizers/README.md.
stage2_start=$SECONDS
cmake --preset asan-ubsan "-DSCHLICKBRDF_NVCC=$SCHLICKBRDF_NVCC" >/dev/null
cmake --build --preset asan-ubsan -j"$jobs"
stage2_built=$SECONDS
ctest --preset asan-ubsan -j"$jobs"
echo "== stage 2: build $((stage2_built - stage2_start)) s, tests $((SECONDS - stage2_built)) s; whole script ${SECONDS} s"
