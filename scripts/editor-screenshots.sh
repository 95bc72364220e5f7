#!/usr/bin/env bash
# Screenshots of the editor in each mode (docs/screenshots/editor-*.png): the default scene with
# a forest, a meadow of grass and flowers and a stag, under Xvfb, driven by recorded input.
#   scripts/editor-screenshots.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
E=$PWD/build/apps/outdoor-editor/outdoor-editor
out=$(realpath -m "${1:-docs/screenshots}")
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp} XDG_CONFIG_HOME=$tmp/config
$E new "$tmp/s.oescene" --preset default >/dev/null
cat >"$tmp/nature.json" <<'JSON'
{"operations": [
  {"scatter": "broadleaf", "centre": [40, 40, -40], "radius": 50, "density": 0.01, "seed": 1},
  {"scatter": "conifer", "centre": [70, 50, 20], "radius": 40, "density": 0.012, "seed": 2},
  {"scatter": "birch", "centre": [-30, 40, -70], "radius": 30, "density": 0.015, "seed": 3},
  {"scatter": "grass", "centre": [-45, 36, 45], "radius": 30, "density": 1.0, "seed": 4},
  {"scatter": "flowers", "centre": [-40, 36, 50], "radius": 20, "density": 0.3, "seed": 5},
  {"scatter": "bush", "centre": [-20, 36, 20], "radius": 25, "density": 0.02, "seed": 6},
  {"scatter": "rock_boulder", "centre": [0, 40, 0], "radius": 60, "density": 0.002, "seed": 7},
  {"place": "stag", "at": [-48, 36, 48], "view": [1, 0, -0.3]}]}
JSON
$E apply "$tmp/s.oescene" "$tmp/nature.json" >/dev/null
cam="-90,62,95:-30,30,30"
for mode in 1 2 3 4; do
  name=$(echo "sculpt paint place erase" | cut -d' ' -f$mode)
  cat >"$tmp/in.json" <<JSON
{"events": [{"wait": 3}, {"key": "$mode"}, {"cursor": [700, 430]}, {"wait": 2},
            {"screenshot": "$out/editor-$name.png"}]}
JSON
  xvfb-run -a -s "-screen 0 1280x800x24" "$E" edit "$tmp/s.oescene" --size 1280x720 --camera "$cam" \
    --script "$tmp/in.json" | grep screenshot
done
