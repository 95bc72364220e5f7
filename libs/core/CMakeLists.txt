# oe_core: voxels, meshing, editing, picking, scene model and files. No GPU, no window.
file(GLOB_RECURSE OE_CORE_SOURCES CONFIGURE_DEPENDS *.cpp)
file(GLOB_RECURSE OE_CORE_HEADERS CONFIGURE_DEPENDS *.h)

# The core must stay headless: refuse to configure if any of its files includes Vulkan, GLFW or ImGui.
foreach(f IN LISTS OE_CORE_SOURCES OE_CORE_HEADERS)
  file(STRINGS "${f}" bad REGEX "#include *[<\"](vulkan/|GLFW/|imgui)")
  if(bad)
    message(FATAL_ERROR "oe_core must not include GPU or window headers: ${f}: ${bad}")
  endif()
endforeach()

add_library(oe_core STATIC ${OE_CORE_SOURCES})
# Its folders are layers (util <- image <- voxel <- mesh <- pick <- edit <- scene <- io <- session):
# every build fails while a folder includes one above it (cmake/CheckCoreLayers.cmake).
add_custom_target(oe_core_layers ALL
  COMMAND ${CMAKE_COMMAND} -DCORE_DIR=${CMAKE_CURRENT_SOURCE_DIR} -P ${CMAKE_SOURCE_DIR}/cmake/CheckCoreLayers.cmake
  COMMENT "Checking the layers of oe_core" VERBATIM)
add_dependencies(oe_core oe_core_layers)
target_include_directories(oe_core PUBLIC ${CMAKE_SOURCE_DIR}/libs)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(SQLITE REQUIRED IMPORTED_TARGET sqlite3)
find_package(meshoptimizer REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(assimp REQUIRED)
target_link_libraries(oe_core PUBLIC glm::glm TBB::tbb PRIVATE PkgConfig::ZSTD PkgConfig::STB PkgConfig::SQLITE meshoptimizer::meshoptimizer nlohmann_json::nlohmann_json assimp::assimp oe_warnings)
# The procedural kit must give the same models on every compiler and CPU: no fused multiply-adds.
set_source_files_properties(${OE_CORE_SOURCES} PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")
