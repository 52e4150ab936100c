#!/usr/bin/env bash
# ctest examples.webgl_page_pixels_*: the WebGL2 page (examples/web) rendered by headless
# Chromium (examples/web/screenshot.sh), its screenshot checked by `sbrdf_example_check webgl`
# against the C++ twin of the shader, pixel by pixel (tolerance and why: check_image.cpp).
#   webgl_page.sh CHROMIUM SCENE_TOOL CHECK SITE WORK_DIR [scene options]
# Exit 0 pass, 1 fail; without Chromium 77 (skipped), or 1 where SCHLICKBRDF_REQUIRE_WEBGL=1 (CI).
set -euo pipefail
chromium=$1 scene_tool=$2 check=$3 site=$4 work=$5
shift 5
if [ -z "$chromium" ]; then
  echo "webgl_page: no Chromium (Debian package chromium)" >&2
  [ "${SCHLICKBRDF_REQUIRE_WEBGL:-}" = 1 ] && exit 1
  exit 77
fi
mkdir -p "$work"
rc=0
CHROMIUM=$chromium SCENE_TOOL=$scene_tool "$(dirname "$0")/../../examples/web/screenshot.sh" "$site" "$work/page.png" "$@" || rc=$?
if [ "$rc" -eq 77 ] && [ "${SCHLICKBRDF_REQUIRE_WEBGL:-}" = 1 ]; then exit 1; fi
[ "$rc" -eq 0 ] || exit "$rc"
"$check" webgl "$work/page.png" "$@"
