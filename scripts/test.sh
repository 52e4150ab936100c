#!/usr/bin/env bash
# Installs what is missing, builds, and runs every test (ctest). In CI (CI=true) or with
# SCHLICKBRDF_REQUIRE_VULKAN=1 a missing Vulkan device fails the suite instead of skipping.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
schlickbrdf_install_packages
schlickbrdf_build
if [ "${CI:-}" = "true" ]; then export SCHLICKBRDF_REQUIRE_VULKAN=1; fi
ctest --test-dir build --output-on-failure -j"$(nproc)"
