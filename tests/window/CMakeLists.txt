find_package(GTest REQUIRED)
find_package(glfw3 REQUIRED)
add_executable(oe_window_tests SwapchainTest.cpp)
target_link_libraries(oe_window_tests PRIVATE oe_render oe_core oe_warnings glfw GTest::gtest GTest::gtest_main)
# A real X server (Xvfb) and a real swapchain on lavapipe, validation layer on.
find_program(XVFB_RUN xvfb-run REQUIRED)
add_test(NAME window.SwapchainPresentsAndSurvivesResize
         COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:oe_window_tests>)
# Never two at once: two `xvfb-run -a` started together can pick the same display number, and the
# loser's X server takes the winner's down. And -noreset: by default the X server resets when its
# last client disconnects, and a client connecting during the reset fails (glfwInit failed in a
# test's second window, right after the first test closed its own).
set_tests_properties(window.SwapchainPresentsAndSurvivesResize PROPERTIES LABELS window ENVIRONMENT "XDG_RUNTIME_DIR=/tmp"
                     RESOURCE_LOCK xvfb)

# Tests that run the real editor executable in a window under Xvfb (validation layer on).
function(add_editor_window_test name source)
  set(exe oe_${name}_tests)
  add_executable(${exe} ${source})
  target_link_libraries(${exe} PRIVATE oe_core oe_warnings GTest::gtest GTest::gtest_main nlohmann_json::nlohmann_json)
  target_compile_definitions(${exe} PRIVATE OE_EDITOR_EXE="$<TARGET_FILE:outdoor-editor>")
  add_dependencies(${exe} outdoor-editor)
  target_compile_options(${exe} PRIVATE -Wno-restrict)  # GCC 12 false positive in std::string (bug 105329)
  add_test(NAME window.${name} COMMAND ${XVFB_RUN} -a -s "-screen 0 1280x1024x24 -noreset" $<TARGET_FILE:${exe}>)
  set_tests_properties(window.${name} PROPERTIES LABELS window ENVIRONMENT "XDG_RUNTIME_DIR=/tmp" TIMEOUT 600
                       RESOURCE_LOCK xvfb)
endfunction()
# The editor end to end, driven by recorded input fed to its handlers (scripts, menus as actions).
add_editor_window_test(EditorEndToEnd EditorE2ETest.cpp)
# The editor driven by real X input (xdotool through the X server and GLFW), one test a flow.
add_editor_window_test(RealInput RealInputTest.cpp)
