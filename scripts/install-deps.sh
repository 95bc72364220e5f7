#!/usr/bin/env bash
# Installs the Debian 12 packages Outdoor Editor needs. Idempotent: quiet when everything is present.
# Works as root without sudo, and through sudo otherwise.
#   scripts/install-deps.sh          build, run and test dependencies
#   scripts/install-deps.sh --bench  also the benchmark peers (VTK 9)
set -euo pipefail

packages=(
  cmake ninja-build g++ pkg-config make
  libglm-dev nlohmann-json3-dev libsqlite3-dev libzstd-dev libtbb-dev libmeshoptimizer-dev
  libstb-dev libassimp-dev libcli11-dev
  libvulkan-dev glslc mesa-vulkan-drivers vulkan-validationlayers vulkan-tools
  libglfw3-dev libimgui-dev xvfb xauth xdotool
  libgtest-dev libgmock-dev libbenchmark-dev
  nodejs clang libclang-rt-14-dev
)
# Some nodejs builds bundle npm (and conflict with Debian's npm package); ask for it only if missing.
command -v npm >/dev/null || packages+=(npm)
if [[ "${1:-}" == "--bench" ]]; then
  packages+=(libvtk9-dev)
fi

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
[[ ${#missing[@]} -eq 0 ]] && exit 0

echo "install-deps: installing ${missing[*]}"
if [[ $(id -u) -eq 0 ]]; then
  sudo_cmd=()
elif command -v sudo >/dev/null; then
  sudo_cmd=(sudo)
else
  echo "install-deps: need root or sudo to install: ${missing[*]}" >&2
  exit 1
fi
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -qq
"${sudo_cmd[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
