# libFuzzer targets, one per loader (clang only: configure with -DOE_FUZZ=ON, see the Makefile's
# `fuzz` target). Seeds live in fuzz/corpus/<target>/.
foreach(target fuzz_voxelfile fuzz_scenefile fuzz_scene_json fuzz_heightmap)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE oe_core)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
