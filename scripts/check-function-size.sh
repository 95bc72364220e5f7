#!/usr/bin/env bash
# Lists the functions over 80 lines in apps/ and libs/render (the limit the code keeps outside
# data tables), using clang-tidy's readability-function-size on the build's compile commands.
# Exits non-zero if there are any.  Usage: scripts/check-function-size.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build}
[[ -f $build/compile_commands.json ]] || cmake -S . -B "$build" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON >/dev/null
config='{Checks: "-*,readability-function-size", CheckOptions: [{key: readability-function-size.LineThreshold, value: 80}]}'
files=$(find apps libs/render -name '*.cpp' | sort)
out=$(clang-tidy -p "$build" --quiet --config="$config" $files 2>/dev/null | grep -E 'warning: function .* exceeds' || true)
if [[ -n $out ]]; then
  echo "$out" | sed -E 's#^.*/(apps|libs)/#\1/#; s/ \[readability-function-size\]//'
  echo "check-function-size: $(echo "$out" | wc -l) function(s) over 80 lines" >&2
  exit 1
fi
echo "check-function-size: no function over 80 lines in apps/ and libs/render"
