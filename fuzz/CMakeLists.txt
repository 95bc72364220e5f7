# libFuzzer targets, one per loader (the scene formats also check their round trip) (clang only: configure with -DOE_FUZZ=ON, see the Makefile's
# `fuzz` target). Seeds live in fuzz/corpus/<target>/.
foreach(target fuzz_voxelfile fuzz_scenefile fuzz_scene_json fuzz_heightmap)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE oe_core)
  target_include_directories(${target} PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
  target_link_options(${target} PRIVATE -fsanitize=fuzzer)
endforeach()
