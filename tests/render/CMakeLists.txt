find_package(GTest REQUIRED)
add_executable(oe_render_tests RenderTest.cpp ModelRenderTest.cpp ComputeRasterTest.cpp DefaultScene.cpp ImageChecks.cpp
               RasterPathTest.cpp LodRenderTest.cpp LodFadesTest.cpp DaylightSkyTest.cpp OcclusionTest.cpp RenderTestMain.cpp)
target_link_libraries(oe_render_tests PRIVATE oe_render oe_core oe_warnings GTest::gtest)
target_compile_definitions(oe_render_tests PRIVATE OE_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")
include(GoogleTest)
# Real Vulkan (lavapipe where there is no GPU) with the Khronos validation layer on.
gtest_discover_tests(oe_render_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS render ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
# The compute rasteriser's other path: depth and fragment id in two passes (devices without
# 64-bit buffer atomics).
add_test(NAME ComputeRaster.WithoutAtomic64
         COMMAND oe_render_tests --gtest_filter=ComputeRaster*:*ModelRender*Compute --no-int64-atomics)
set_tests_properties(ComputeRaster.WithoutAtomic64 PROPERTIES LABELS render ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
