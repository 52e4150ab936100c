#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: `schlickbrdf report` into out/, then
# the sphere grid rendered from the GLSL include on Vulkan (lavapipe here), the same grid and a
# small white furnace from the C++ header on the CPU, the WebGL2 page in headless Chromium, and a
# quick benchmark.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
schlickbrdf_install_packages
schlickbrdf_build
./build/bin/schlickbrdf report --out out
./build/bin/render_spheres --out out/spheres.png
./build/bin/cpu_render --out out/cpu_spheres.png
./build/bin/cpu_render --scene furnace --size 362x416 --spp 64 --out out/white_furnace.png
./examples/web/screenshot.sh build/web out/webgl_spheres.png
./build/bin/schlickbrdf_bench --quick | tee out/bench_quick.txt
echo "open out/report.md (plots: out/*.png; spheres: out/spheres.png (GPU), out/cpu_spheres.png (CPU), out/webgl_spheres.png (WebGL2); furnace: out/white_furnace.png; bench: out/bench_quick.txt)"
echo "the WebGL2 page in your browser: ./examples/web/serve.sh, then http://127.0.0.1:8000/"
