#!/usr/bin/env bash
# Renders a close-up of every built-in nature model (docs/screenshots/kit-*.png): each stands alone
# on a flat meadow, seen from the side at a distance that fits it.
#   scripts/render-kit-closeups.sh [OUT_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
E=build/apps/outdoor-editor/outdoor-editor
out=${1:-docs/screenshots}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
mkdir -p "$out"
export XDG_RUNTIME_DIR=${XDG_RUNTIME_DIR:-/tmp}
# name, camera distance, camera height, look-at height
while read -r name dist eye look; do
  $E new "$tmp/$name.oescene" --preset flat --size 64,64,64 >/dev/null
  echo "{\"operations\": [{\"place\": \"$name\", \"at\": [0, 17, 0], \"view\": [0, 0, 1], \"seed\": 2}]}" >"$tmp/p.json"
  $E apply "$tmp/$name.oescene" "$tmp/p.json" >/dev/null
  $E render "$tmp/$name.oescene" --out "$out/kit-$name.png" --size 480x360 --fov 40 \
    --camera "$dist,$eye,$((dist / 3)):0,$look,0" --sun 200,35 >/dev/null
  echo "$out/kit-$name.png"
done <<'LIST'
broadleaf 24 22 21
conifer 26 24 22
birch 24 22 21
bush 4 18 17
grass 2 17 16
flowers 2 17 16
rock_boulder 4 18 16
rock_slab 4 18 16
rock_spire 5 18 17
fallen_log 7 18 16
stag 6 18 17
LIST
