#!/usr/bin/env bash
# Renders the WebGL2 page headless and saves what it shows:
#   examples/web/screenshot.sh SITE OUT.png [scene options as render_spheres': --size, --models, ...]
# SITE is the staged page (build/web). A copy of it gets its scene.json (sbrdf_web_scene, from
# SCENE_TOOL or build/bin), is served by Python's static server on a free local port, and is
# loaded by headless Chromium (CHROMIUM or `chromium`) with software WebGL (SwiftShader through
# ANGLE: no display, no GPU). The page reports in its title whether it rendered; exit 1 with the
# reason if not, 77 when there is no Chromium.
set -euo pipefail
site=$(realpath "$1") out=$(realpath -m "$2")
shift 2
chromium=${CHROMIUM:-chromium}
scene_tool=${SCENE_TOOL:-"$(dirname "$0")/../../build/bin/sbrdf_web_scene"}
if ! command -v "$chromium" >/dev/null; then
  echo "screenshot.sh: no Chromium (Debian package chromium)" >&2
  exit 77
fi
work=$(mktemp -d)
server=""
trap '[ -n "$server" ] && kill "$server" 2>/dev/null; rm -rf "$work"' EXIT
cp -r "$site" "$work/site"
"$scene_tool" --out "$work/site/scene.json" "$@"
size=$(python3 -c 'import json,sys; s=json.load(open(sys.argv[1])); print("%d,%d" % (s["width"], s["height"]))' \
  "$work/site/scene.json")

# Port 0: the OS picks a free one, and Python prints it.
python3 -u -m http.server --bind 127.0.0.1 --directory "$work/site" 0 >"$work/server.log" 2>&1 &
server=$!
port=""
for _ in $(seq 50); do
  port=$(sed -n 's/.*port \([0-9]*\).*/\1/p' "$work/server.log" | head -1)
  [ -n "$port" ] && break
  sleep 0.1
done
[ -n "$port" ] || { echo "screenshot.sh: the static server did not start: $(cat "$work/server.log")" >&2; exit 1; }
url="http://127.0.0.1:$port/"

# A viewport of the canvas' size at scale 1, sRGB output, no scrollbars; the virtual-time budget
# lets the page's fetches and draw finish before the DOM dump and the screenshot.
flags=(--headless --no-sandbox --use-angle=swiftshader --enable-unsafe-swiftshader --force-device-scale-factor=1
       --hide-scrollbars --force-color-profile=srgb --window-size="$size" --virtual-time-budget=60000
       --user-data-dir="$work/profile")
title=$("$chromium" "${flags[@]}" --dump-dom "$url" 2>"$work/chromium.log" | sed -n 's:.*<title>\(.*\)</title>.*:\1:p')
if [ "$title" != "rendered" ]; then
  echo "screenshot.sh: the page did not render: '$title'" >&2
  tail -5 "$work/chromium.log" >&2
  exit 1
fi
"$chromium" "${flags[@]}" --screenshot="$out" "$url" 2>>"$work/chromium.log"
