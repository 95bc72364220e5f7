#!/usr/bin/env bash
# Does the suite notice when the product breaks? Applies small source mutations one at a time, each
# in a scratch copy of the working tree, rebuilds the test program that covers the code, runs the
# tests named for it, and reports the mutation caught (a test failed) or missed (every test passed).
# Not part of `make test`: it builds a second tree (about 6 minutes on 2 cores, then about a minute
# a mutation). Exit status 0 only when every mutation is caught.
#   scripts/mutation-check.sh [SCRATCH_DIR]      (default: build-mutation)
set -euo pipefail
cd "$(dirname "$0")/.."
top=$(pwd)
scratch=${1:-$top/build-mutation}
src=$scratch/src
bld=$scratch/build

# Each mutation: name, file, text to replace (exactly once), replacement, test program, gtest filter.
names=() files=() froms=() tos=() targets=() filters=()
mutation() { names+=("$1") files+=("$2") froms+=("$3") tos+=("$4") targets+=("$5") filters+=("$6"); }
mutation "skip the erase" libs/core/scene/Placement.cpp \
  'for (const Instance& i : d.removed) s.instances.remove(i.id);' '(void)d;' oe_core_tests 'Placement.*'
mutation "skip undo's restore" libs/core/scene/UndoStack.cpp \
  'written = unite(written, restore(world, s.pieces[i].box, s.pieces[i].before));' \
  'written = unite(written, s.pieces[i].box);' oe_core_tests 'Undo.*:Brush.*'
mutation "leak a buffer" libs/render/vk/GpuResources.cpp \
  'if (b.buffer) vkDestroyBuffer(ctx.device(), b.buffer, nullptr);' '(void)0;' oe_render_tests 'RenderLifetime.*'
mutation "drop a sync in save" libs/core/io/SceneFile.cpp \
  'if (!exec(db.get(), "BEGIN IMMEDIATE", &err))' 'if (!exec(db.get(), "PRAGMA synchronous = OFF; BEGIN IMMEDIATE", &err))' \
  oe_core_tests '*SaveFaultInjection*'
mutation "swap a brush falloff" libs/core/edit/falloffs/Falloffs.h \
  '{ return 0.5f * (1.0f + std::cos(3.14159265f * t)); }' '{ return 1.0f - t; }' oe_core_tests 'Brush.*'
mutation "skip a chunk's remesh" libs/core/mesh/TerrainMesh.cpp \
  'tbb::parallel_for(size_t(0), dirty.size(),' \
  'tbb::parallel_for(size_t(0), dirty.size() > 1 ? dirty.size() - 1 : dirty.size(),' \
  oe_core_tests 'Brush.*:Pick*:MarchingCubes*:Placement.*'
mutation "ignore a checksum" libs/core/io/SceneFile.cpp \
  'if (ZSTD_isError(got) || got != kPayload) err' 'if (!ZSTD_isError(got) && got != kPayload) err' \
  oe_core_tests 'SceneFile*'
mutation "skip the re-snap" libs/core/scene/Resnap.cpp \
  'resnapInstances(s.world, s.instances, s.catalog, r.changed, delta);' '(void)delta;' oe_core_tests 'Placement.*'
mutation "skip the overwrite check" apps/outdoor-editor/commands/Command.h \
  'if (!force && std::filesystem::exists(path, ec)' 'if (false && std::filesystem::exists(path, ec)' \
  oe_cli_tests '*RefuseToReplace*'
mutation "name every stroke sculpt" libs/core/edit/BrushStroke.cpp \
  '      return "paint";' '      return "sculpt";' oe_editor_tests 'EditorSession.*'

echo "mutation-check: copying the working tree to $src"
mkdir -p "$src"
git ls-files -co --exclude-standard -z | tar --null -T - -cf - | tar -xf - -C "$src"
# Files the tree no longer has go from the copy too (a stale header there would still be found).
git ls-files -co --exclude-standard | sort >"$scratch/files"
(cd "$src" && find . -type f -printf '%P\n' | sort | comm -23 - "$scratch/files" | xargs -r -d '\n' rm -f)
cmake -S "$src" -B "$bld" -G Ninja -DCMAKE_BUILD_TYPE=Release -DOE_BENCH=OFF >/dev/null
echo "mutation-check: building the unmutated tree"
cmake --build "$bld" -j 2 >"$scratch/build.log" 2>&1 || { tail -30 "$scratch/build.log"; exit 1; }

test_bin() {
  case "$1" in
    oe_core_tests) echo "$bld/tests/core/oe_core_tests" ;;
    oe_render_tests) echo "$bld/tests/render/oe_render_tests" ;;
    oe_cli_tests) echo "$bld/tests/cli/oe_cli_tests" ;;
    oe_editor_tests) echo "$bld/tests/editor/oe_editor_tests" ;;
  esac
}

caught=0
missed=0
for i in "${!names[@]}"; do
  name=${names[$i]} file=${files[$i]} from=${froms[$i]} to=${tos[$i]} target=${targets[$i]}
  filter=${filters[$i]}
  cp "$src/$file" "$scratch/original"
  if ! python3 - "$src/$file" "$from" "$to" <<'PY'; then
import sys
path, old, new = sys.argv[1:4]
text = open(path).read()
if text.count(old) != 1:
    sys.exit(1)
open(path, "w").write(text.replace(old, new))
PY
    echo "mutation-check: '$name': the text to mutate is not (once) in $file; update this script" >&2
    exit 1
  fi
  # The outdoor-editor executable too: the CLI and window tests run it.
  if ! cmake --build "$bld" -j 2 --target "$target" outdoor-editor >"$scratch/mutant.log" 2>&1; then
    cp "$scratch/original" "$src/$file"
    echo "mutation-check: '$name' does not compile; update this script" >&2
    tail -20 "$scratch/mutant.log" >&2
    exit 1
  fi
  set +e
  (cd "$bld" && XDG_RUNTIME_DIR=/tmp timeout 600 "$(test_bin "$target")" --gtest_filter="$filter" \
    >"$scratch/mutant-test.log" 2>&1)
  status=$?
  set -e
  if [[ $status -eq 0 ]]; then
    echo "MISSED  $name ($file; $target $filter)"
    missed=$((missed + 1))
  else
    failed=$(grep -cE '^\[  FAILED  \] .* \([0-9]+ ms\)$' "$scratch/mutant-test.log" || true)
    if [[ $failed -gt 0 ]]; then
      echo "caught  $name ($file): $failed failing test(s) in $target"
    else
      echo "caught  $name ($file): $target stopped with status $status (a crash)"
    fi
    caught=$((caught + 1))
  fi
  cp "$scratch/original" "$src/$file"
  touch "$src/$file"
done
cmake --build "$bld" -j 2 >/dev/null 2>&1 || true  # leave the scratch build unmutated
echo "mutation-check: $caught caught, $missed missed of ${#names[@]} mutations"
[[ $missed -eq 0 ]]
