#!/usr/bin/env bash
# Serves the WebGL2 sphere grid on http://127.0.0.1:${PORT:-8000}/ (Python's static file server,
# this machine only). Run after a build (./scripts/demo.sh, or cmake --build build): it writes the
# scene with build/bin/sbrdf_web_scene (options as render_spheres': --models, --n, --light, ...)
# into the staged page, build/web/. Ctrl-C stops it.
set -euo pipefail
cd "$(dirname "$0")/../.."
site=build/web
./build/bin/sbrdf_web_scene --out "$site/scene.json" "$@"
echo "open http://127.0.0.1:${PORT:-8000}/ (Ctrl-C stops the server)"
exec python3 -m http.server --bind 127.0.0.1 --directory "$site" "${PORT:-8000}"
