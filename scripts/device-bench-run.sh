#!/usr/bin/env bash
# Runs on a machine with an NVIDIA GPU, in a copy of the repository that holds .devbin (from
# scripts/device-bench-bundle.sh) and .gl (Debian's Vulkan loader packages): times the nature
# frames at 1920x1080 with the graphics pipeline and each compute-rasteriser variant, in one run so
# that every figure comes from the same card, and renders pictures with the validation layer on.
# Results go to $OUT/bench.txt (/tmp/bench.txt without OUT): Google Benchmark's tables, gpu_* and
# work_* counters included; the pictures go beside it.
#   scripts/device-bench-run.sh [quick|best|sweep]
set -uo pipefail
cd "$(dirname "$0")/.."
dir=${OUT:-/tmp}
out=$dir/bench.txt
for f in .gl/*.deb; do dpkg -x "$f" /; done
ldconfig
nvidia-smi --query-gpu=name,clocks.max.sm --format=csv,noheader | tee -a "$out"
cd .devbin
mkdir -p lib2
for f in lib/*; do
  case $(basename "$f") in
  libc.so.6 | libm.so.6 | libdl.so.2 | libpthread.so.0 | librt.so.1 | libvulkan.so.1) ;;
  *) cp "$f" lib2/ ;;
  esac
done
export VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json
export LD_LIBRARY_PATH=$PWD/lib2
filter='BM_FrameNature|BM_Frame/'
bin=./bench_render
bench() {
  # Start no run after BENCH_BUDGET_S seconds (470 by default), so that a job limited to 600 s
  # still has time to copy the results back.
  if ((SECONDS > ${BENCH_BUDGET_S:-470})); then echo "== skipped (time): $*" | tee -a "$out"; return; fi
  echo "== $bin $*" | tee -a "$out"
  timeout 75 $bin --size 1920x1080 "$@" --benchmark_filter="$filter" \
    --benchmark_min_time=1 --benchmark_format=csv 2>&1 | grep -v '^$' | tee -a "$out"
}
bench --raster pipeline
bench --raster compute --scale 1
# An earlier build, where one was bundled beside it (to time a change on the same card).
if [[ -x ./bench_render_prev ]]; then bin=./bench_render_prev bench --raster compute --scale 1; fi
# Pictures from that GPU, with the validation layer on (any message fails a render, exit 3).
if [[ -f extra.tar.xz ]] && ((SECONDS < ${BENCH_BUDGET_S:-470} - 60)); then
  mkdir -p extra && xz -dc extra.tar.xz | tar -C extra -xf -
  cp extra/lib/* lib2/
  export VK_LAYER_PATH=$PWD/extra/layers
  shot() {
    echo "== render $*" | tee -a "$out"
    timeout 60 ./extra/outdoor-editor render --size 1920x1080 --validation "$@" 2>&1 | tail -5 | tee -a "$out"
    echo "exit ${PIPESTATUS[0]}" | tee -a "$out"
  }
  ground="-60,36,40:-20,30,-20"
  shot --out "$dir/default-compute.png" --raster compute --samples 1
  shot extra/forest.oescene --out "$dir/forest-compute.png" --camera "$ground" --raster compute --samples 1
  shot extra/forest.oescene --out "$dir/forest-pipeline.png" --camera "$ground" --raster pipeline
  shot extra/forest.oescene --out "$dir/overview-compute.png" --raster compute --samples 1
  # What --raster auto chooses on this card, with the editor's interactive settings.
  shot extra/forest.oescene --out "$dir/forest-auto.png" --camera "$ground" --raster auto --fast --samples 1
  unset VK_LAYER_PATH
fi
if [[ ${1:-quick} == best ]]; then
  # The fastest settings measured so far, alone and together.
  bench --raster compute --scale 1 --small 32 --phases 4,8,16
  bench --raster compute --scale 1 --small 32
  bench --raster compute --scale 1 --phases 4,8,16
  bench --raster compute --scale 1 --small 32 --phases 4,8,16 --rows own
  bench --raster compute --scale 1 --small 24 --phases 4,8,16
  exit 0
fi
bench --raster compute --scale 2
bench --raster compute --scale 2 --shade resolve
if [[ ${1:-quick} == sweep ]]; then
  # Most telling first: the run stops when its time is short.
  bench --raster compute --scale 1 --rows own
  bench --raster compute --scale 1 --small 32
  bench --raster compute --scale 1 --phases 6,12
  bench --raster compute --scale 1 --lod 12,40,60
  bench --raster compute --scale 1 --smooth 0
  bench --raster compute --scale 1 --shade resolve
  bench --raster compute --scale 1 --small 128
  for g in 512 8192; do bench --raster compute --scale 1 --big-groups "$g"; done
  bench --raster compute --scale 1 --phases 4,8,16
fi
exit 0
