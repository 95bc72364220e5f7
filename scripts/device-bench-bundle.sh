#!/usr/bin/env bash
# Packs build/bench/bench_render with every shared library it links (and Debian's dynamic loader)
# into .devbin/, a folder to copy to a machine with a GPU that may run another distribution:
#   scripts/device-bench-bundle.sh
#   (there, on a CPU device)  cd .devbin && ./ld-linux-x86-64.so.2 --library-path $PWD/lib ./bench_render
# The NVIDIA driver there needs that machine's own (newer) glibc and Debian's Vulkan loader packages
# (copied along in .gl/ and unpacked first), so leave the bundle's glibc and loader out:
#   for f in .gl/*.deb; do dpkg -x $f /; done; ldconfig; cd .devbin; mkdir -p lib2
#   for f in lib/*; do case $(basename $f) in libc.so.6|libm.so.6|libdl.so.2|libpthread.so.0|librt.so.1|libvulkan.so.1) ;; *) cp $f lib2/;; esac; done
#   LD_LIBRARY_PATH=$PWD/lib2 VK_DRIVER_FILES=/usr/local/nvidia/share/vulkan/icd.d/nvidia_icd.json ./bench_render --size 1920x1080
set -euo pipefail
cd "$(dirname "$0")/.."
bin=build/bench/bench_render
[[ -x $bin ]] || { echo "build $bin first (make bench)" >&2; exit 1; }
rm -rf .devbin && mkdir -p .devbin/lib
cp "$bin" .devbin/ && strip .devbin/bench_render
for l in $(ldd "$bin" | awk '/=>/ {print $3}'); do cp -L "$l" .devbin/lib/; done
cp -L /lib64/ld-linux-x86-64.so.2 .devbin/
for l in libdl.so.2 libpthread.so.0 librt.so.1; do cp -L "/usr/lib/x86_64-linux-gnu/$l" .devbin/lib/; done
# The editor too (to render pictures on that GPU with the validation layer), its libraries that the
# bench does not link, the validation layer and a forest scene, xz-packed to keep the folder to
# copy under 64 MiB.
editor=build/apps/outdoor-editor/outdoor-editor
if [[ -x $editor ]]; then
  x=$(mktemp -d)
  mkdir -p "$x/lib" "$x/layers"
  cp "$editor" "$x/" && strip "$x/outdoor-editor"
  for l in $(ldd "$editor" | awk '/=>/ {print $3}'); do
    [[ -e .devbin/lib/$(basename "$l") ]] || cp -L "$l" "$x/lib/"
  done
  cp -L /usr/lib/x86_64-linux-gnu/libVkLayer_khronos_validation.so "$x/lib/"
  cp /usr/share/vulkan/explicit_layer.d/VkLayer_khronos_validation.json "$x/layers/"
  "$editor" new "$x/forest.oescene" >/dev/null
  "$editor" apply "$x/forest.oescene" scripts/device-forest.json >/dev/null
  tar -C "$x" -cf - . | xz -T2 -6 >.devbin/extra.tar.xz
  rm -rf "$x"
fi
grep -qx '/.devbin/' .git/info/exclude 2>/dev/null || { mkdir -p .git/info; echo '/.devbin/' >> .git/info/exclude; }
du -sh .devbin
