find_package(nlohmann_json REQUIRED)
find_package(glfw3 REQUIRED)
find_package(Vulkan REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
file(GLOB OE_APP_SOURCES CONFIGURE_DEPENDS *.cpp commands/*.cpp editor/*.cpp)
add_executable(outdoor-editor ${OE_APP_SOURCES})
target_include_directories(outdoor-editor PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(outdoor-editor PRIVATE oe_core oe_render oe_warnings CLI11::CLI11 nlohmann_json::nlohmann_json glfw
                                             PkgConfig::IMGUI Vulkan::Vulkan)
# Vulkan structs are initialised as {VK_STRUCTURE_TYPE_...}: the remaining members are zero on purpose.
# GCC 12 reports a false -Wrestrict inside std::string concatenation at -O2 (GCC bug 105329).
target_compile_options(outdoor-editor PRIVATE -Wno-missing-field-initializers -Wno-restrict)
