#!/usr/bin/env bash
# Re-makes the README's pictures with Sketchform's own renderer (`sketchform render`, on whatever
# device it picks: Mesa lavapipe on a machine without a GPU): a still of every example project, and a
# looping GIF of each animated one (ffmpeg). Pictures are committed; run this after a change that
# should show, then look at them before committing.
#   bash assets/render-previews.sh [build/release/editor/sketchform]
set -euo pipefail
cd "$(dirname "$0")/.."
bin=${1:-build/release/editor/sketchform}
[ -x "$bin" ] || { echo "render-previews: build first (bash cmake/setup.sh run), or name the binary" >&2; exit 1; }
mkdir -p assets/previews

# name, frame shown in the still ("" for the saved scene), size
stills=(
  "default||640x360" "vase||320x320" "lean_bottle||320x320" "fish|--camera front|320x200"
  "snail||320x240" "pumpkin||320x240" "gourd||320x240" "pot||320x240" "leg||320x240" "biped||320x240"
  "crab|--frame 1|320x240" "porpoise|--frame 20|320x240" "run_cycle|--frame 7|320x240"
  "drill_and_horn|--frame 12|320x240" "traced_vase|--frame 12|320x320"
)
for entry in "${stills[@]}"; do
  IFS='|' read -r name extra size <<<"$entry"
  # shellcheck disable=SC2086
  "$bin" render "assets/$name.sketchform" -o "assets/previews/$name.png" --size "$size" $extra
done

# Subdivision before and after: the vase made coarse (6 points a ring, long samples), as it is and at
# subdivision level 2, side by side.
coarse=$(mktemp -d)
sed -e 's/"pointsPerRing": 48/"pointsPerRing": 6/' -e 's/"sampleLength": 0.09701158/"sampleLength": 1.1/' \
  assets/vase.sketchform >"$coarse/before.sketchform"
sed -e 's/"kind": "lathe",/"kind": "lathe", "subdivision": 2,/' "$coarse/before.sketchform" >"$coarse/after.sketchform"
for side in before after; do
  "$bin" render "$coarse/$side.sketchform" -o "$coarse/$side.png" --size 320x320
done
ffmpeg -v error -y -i "$coarse/before.png" -i "$coarse/after.png" -filter_complex hstack \
  assets/previews/subdivision.png
rm -rf "$coarse"

# Animated projects: their whole timeline as a GIF at the timeline's frame rate.
for entry in "crab|1-24" "porpoise|1-36" "run_cycle|1-13"; do
  IFS='|' read -r name frames <<<"$entry"
  "$bin" render "assets/$name.sketchform" --frames "$frames" -o "assets/previews/$name.gif" --size 240x180
done

# An export playing in another tool: the crab's whole timeline exported as glTF and rendered by Blender
# (its glTF importer, Cycles on the CPU), made into a GIF like the ones above. Skipped without Blender.
if command -v blender >/dev/null; then
  work=$(mktemp -d)
  trap 'rm -rf "$work"' EXIT
  "$bin" export assets/crab.sketchform -o "$work/crab.glb"
  blender -b --factory-startup --python-exit-code 1 --python assets/blender_gltf_preview.py -- \
    "$work/crab.glb" "$work/frame" 240 180 >"$work/blender.log" 2>&1 ||
    { cat "$work/blender.log" >&2; exit 1; }
  ffmpeg -v error -y -framerate 24 -i "$work/frame%04d.png" \
    -vf "split[a][b];[a]palettegen[p];[b][p]paletteuse" -loop 0 assets/previews/crab-blender.gif
  # The crab fused into one mesh (README, "Fuse"): its glb, with vertex colours, as a still.
  "$bin" export assets/crab.sketchform --fuse -o "$work/fused.glb"
  blender -b --factory-startup --python-exit-code 1 --python assets/blender_gltf_preview.py -- \
    "$work/fused.glb" "$work/fused" 320 240 >"$work/blender.log" 2>&1 ||
    { cat "$work/blender.log" >&2; exit 1; }
  cp "$work/fused0000.png" assets/previews/crab-fused.png
fi
