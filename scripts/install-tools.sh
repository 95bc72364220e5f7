#!/usr/bin/env bash
# Installs the npm tools the tests use into build/tools (idempotent, quiet when present):
# the Khronos glTF-Validator. Needs node and npm (Debian package nodejs, npm).
set -euo pipefail
cd "$(dirname "$0")/.."
version=2.0.0-dev.3.10
if [[ -f build/tools/node_modules/gltf-validator/package.json ]] &&
   grep -q "\"version\": \"$version\"" build/tools/node_modules/gltf-validator/package.json; then
  exit 0
fi
echo "install-tools: installing gltf-validator $version"
mkdir -p build/tools
npm install --silent --no-audit --no-fund --prefix build/tools "gltf-validator@$version" >/dev/null
