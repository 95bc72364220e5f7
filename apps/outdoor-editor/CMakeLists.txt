find_package(nlohmann_json REQUIRED)
find_package(glfw3 REQUIRED)
find_package(Vulkan REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The editor's logic without a window or a GPU (document, camera, key bindings, settings, input
# scripts, background tasks): tested headless by tests/editor.
set(OE_EDITOR_LOGIC_SOURCES editor/BackgroundTask.cpp editor/FlyCamera.cpp
                            editor/InputScript.cpp editor/KeyBindings.cpp editor/Settings.cpp)
add_library(oe_editor_logic STATIC ${OE_EDITOR_LOGIC_SOURCES})
target_include_directories(oe_editor_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# GLFW only for its key codes (header): nothing here opens a window.
target_include_directories(oe_editor_logic PRIVATE $<TARGET_PROPERTY:glfw,INTERFACE_INCLUDE_DIRECTORIES>)
target_link_libraries(oe_editor_logic PUBLIC oe_core nlohmann_json::nlohmann_json Threads::Threads
                                      PRIVATE oe_warnings)

file(GLOB OE_APP_SOURCES CONFIGURE_DEPENDS *.cpp commands/*.cpp editor/*.cpp)
list(TRANSFORM OE_EDITOR_LOGIC_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM OE_APP_SOURCES ${OE_EDITOR_LOGIC_SOURCES})
add_executable(outdoor-editor ${OE_APP_SOURCES})
target_include_directories(outdoor-editor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(outdoor-editor PRIVATE oe_editor_logic oe_core oe_render oe_warnings CLI11::CLI11
                                             nlohmann_json::nlohmann_json glfw PkgConfig::IMGUI Vulkan::Vulkan)
# Vulkan structs are initialised as {VK_STRUCTURE_TYPE_...}: the remaining members are zero on purpose.
# GCC 12 reports a false -Wrestrict inside std::string concatenation at -O2 (GCC bug 105329).
target_compile_options(outdoor-editor PRIVATE -Wno-missing-field-initializers -Wno-restrict)
target_compile_options(oe_editor_logic PRIVATE -Wno-restrict)
