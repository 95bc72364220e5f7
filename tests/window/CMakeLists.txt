find_package(GTest REQUIRED)
find_package(glfw3 REQUIRED)
add_executable(oe_window_tests SwapchainTest.cpp)
target_link_libraries(oe_window_tests PRIVATE oe_render oe_core oe_warnings glfw GTest::gtest GTest::gtest_main)
# A real X server (Xvfb) and a real swapchain on lavapipe, validation layer on.
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME window.SwapchainPresentsAndSurvivesResize
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:oe_window_tests>)
# Never two at once: two `xvfb-run -a` started together can pick the same display number, and the
# loser's X server takes the winner's down (seen once: glfwInit failed half-way through a test).
set_tests_properties(window.SwapchainPresentsAndSurvivesResize PROPERTIES LABELS window ENVIRONMENT "XDG_RUNTIME_DIR=/tmp"
                     RESOURCE_LOCK xvfb)

# The editor end to end: the real executable in a real window, driven by recorded input.
add_executable(oe_editor_e2e_tests EditorE2ETest.cpp)
target_link_libraries(oe_editor_e2e_tests PRIVATE oe_core oe_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(oe_editor_e2e_tests PRIVATE OE_EDITOR_EXE="$<TARGET_FILE:outdoor-editor>")
add_dependencies(oe_editor_e2e_tests outdoor-editor)
target_compile_options(oe_editor_e2e_tests PRIVATE -Wno-restrict)  # GCC 12 false positive in std::string (bug 105329)
add_test(NAME window.EditorEndToEnd
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:oe_editor_e2e_tests>)
set_tests_properties(window.EditorEndToEnd PROPERTIES LABELS window ENVIRONMENT "XDG_RUNTIME_DIR=/tmp" TIMEOUT 600
                     RESOURCE_LOCK xvfb)

# The editor driven by real X input (xdotool through the X server and GLFW), one test a flow.
add_executable(oe_real_input_tests RealInputTest.cpp)
target_link_libraries(oe_real_input_tests PRIVATE oe_core oe_warnings GTest::gtest GTest::gtest_main)
target_compile_definitions(oe_real_input_tests PRIVATE OE_EDITOR_EXE="$<TARGET_FILE:outdoor-editor>")
add_dependencies(oe_real_input_tests outdoor-editor)
target_compile_options(oe_real_input_tests PRIVATE -Wno-restrict)  # GCC 12 false positive in std::string (bug 105329)
add_test(NAME window.RealInput
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24" $<TARGET_FILE:oe_real_input_tests>)
set_tests_properties(window.RealInput PROPERTIES LABELS window ENVIRONMENT "XDG_RUNTIME_DIR=/tmp" TIMEOUT 600
                     RESOURCE_LOCK xvfb)
