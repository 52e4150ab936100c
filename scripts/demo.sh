#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: `schlickbrdf report` into out/, then
# the sphere grid rendered from the GLSL include on Vulkan (lavapipe here) and a quick benchmark.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
schlickbrdf_install_packages
schlickbrdf_build
./build/bin/schlickbrdf report --out out
./build/bin/render_spheres --out out/spheres.png
./build/bin/schlickbrdf_bench --quick | tee out/bench_quick.txt
echo "open out/report.md (plots: out/*.png, spheres: out/spheres.png, bench: out/bench_quick.txt)"
