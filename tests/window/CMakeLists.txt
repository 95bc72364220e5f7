find_package(GTest REQUIRED)
find_package(glfw3 REQUIRED)
add_executable(oe_window_tests SwapchainTest.cpp)
target_link_libraries(oe_window_tests PRIVATE oe_render oe_core oe_warnings glfw GTest::gtest GTest::gtest_main)
# A real X server (Xvfb) and a real swapchain on lavapipe, validation layer on.
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME window.SwapchainPresentsAndSurvivesResize
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:oe_window_tests>)
set_tests_properties(window.SwapchainPresentsAndSurvivesResize PROPERTIES LABELS window ENVIRONMENT "XDG_RUNTIME_DIR=/tmp")
