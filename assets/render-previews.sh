#!/usr/bin/env bash
# Re-makes the README's pictures: exports every example project with `sketchform export` and renders
# the OBJ (and its materials) with Blender's Cycles on the CPU (assets/render_preview.py). Until
# Sketchform's own renderer exists (issue 4) this is how the README shows what the engine makes.
#   bash assets/render-previews.sh [build/release/editor/sketchform]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/release/editor/sketchform}
command -v blender >/dev/null || { echo "render-previews: needs Blender (apt-get install blender)" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p assets/previews
for name in default vase lean_bottle fish; do
  "$bin" export "assets/$name.sketchform" -o "$tmp/$name.obj" >/dev/null
  size="320 320"
  [ "$name" = default ] && size="720 400"
  # shellcheck disable=SC2086
  blender -b --factory-startup --python assets/render_preview.py -- "$tmp/$name.obj" "assets/previews/$name.png" $size \
    >"$tmp/$name.log" 2>&1 || { tail -n 20 "$tmp/$name.log" >&2; exit 1; }
  echo "render-previews: assets/previews/$name.png"
done
