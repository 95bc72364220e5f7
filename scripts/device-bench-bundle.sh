#!/usr/bin/env bash
# Packs build/bench/bench_render with every shared library it links (and Debian's dynamic loader)
# into .devbin/, so it runs unchanged on a machine with another distribution, e.g. the GPU machine
# of the device tool:
#   scripts/device-bench-bundle.sh
#   (there)  cd .devbin && ./ld-linux-x86-64.so.2 --library-path $PWD/lib ./bench_render --size 1920x1080
# If the NVIDIA Vulkan driver is not found there, point VK_DRIVER_FILES at its nvidia_icd.json.
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bench/bench_render
[[ -x $bin ]] || { echo "build $bin first (make bench)" >&2; exit 1; }
rm -rf .devbin && mkdir -p .devbin/lib
cp "$bin" .devbin/ && strip .devbin/bench_render
for l in $(ldd "$bin" | awk '/=>/ {print $3}'); do cp -L "$l" .devbin/lib/; done
cp -L /lib64/ld-linux-x86-64.so.2 .devbin/
for l in libdl.so.2 libpthread.so.0 librt.so.1; do cp -L "/usr/lib/x86_64-linux-gnu/$l" .devbin/lib/; done
grep -qx '/.devbin/' .git/info/exclude 2>/dev/null || { mkdir -p .git/info; echo '/.devbin/' >> .git/info/exclude; }
du -sh .devbin
