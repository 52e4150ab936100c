#!/usr/bin/env bash
# Installs what is missing, builds, and runs the main job: `schlickbrdf report` into out/.
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/deps.sh
schlickbrdf_install_packages
schlickbrdf_build
./build/bin/schlickbrdf report --out out
echo "open out/report.md (plots: out/*.png)"
