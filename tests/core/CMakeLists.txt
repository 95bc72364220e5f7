find_package(GTest REQUIRED)
file(GLOB OE_CORE_TEST_SOURCES CONFIGURE_DEPENDS *.cpp)
add_executable(oe_core_tests ${OE_CORE_TEST_SOURCES} ${CMAKE_SOURCE_DIR}/tests/support/FaultyVfs.cpp)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SQLITE_T REQUIRED IMPORTED_TARGET sqlite3)
target_link_libraries(oe_core_tests PRIVATE oe_core oe_warnings GTest::gtest GTest::gtest_main PkgConfig::SQLITE_T)
include(GoogleTest)
gtest_discover_tests(oe_core_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
target_include_directories(oe_core_tests PRIVATE ${CMAKE_SOURCE_DIR}/tests/support)
target_compile_definitions(oe_core_tests PRIVATE OE_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")

# The layering check of oe_core, on the real folders and on a fixture with one upward include
# (tests/layering/upward: voxel/Upward.h includes io): the first passes, the second must fail and
# name the offending line, and only that one.
set(OE_LAYER_CHECK ${CMAKE_SOURCE_DIR}/cmake/CheckCoreLayers.cmake)
add_test(NAME layers.CoreFoldersIncludeOnlyLowerLayers
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_SOURCE_DIR}/libs/core -P ${OE_LAYER_CHECK})
add_test(NAME layers.AnUpwardIncludeFailsTheCheck
         COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_SOURCE_DIR}/tests/layering/upward -P ${OE_LAYER_CHECK})
set_tests_properties(layers.CoreFoldersIncludeOnlyLowerLayers PROPERTIES LABELS core)
set_tests_properties(layers.AnUpwardIncludeFailsTheCheck PROPERTIES LABELS core
  PASS_REGULAR_EXPRESSION "include upwards.*voxel/Upward.h \\(voxel\\): #include \"core/io/Fine.h\""
  FAIL_REGULAR_EXPRESSION "io/Fine.h \\(io\\)")
