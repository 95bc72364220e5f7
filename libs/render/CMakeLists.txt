# oe_render: Vulkan rendering of what oe_core holds. It reads meshes; it never edits the scene.
find_package(Vulkan REQUIRED COMPONENTS glslc)
find_package(meshoptimizer REQUIRED)

set(OE_SHADER_DIR ${CMAKE_CURRENT_SOURCE_DIR}/shaders)
set(OE_SHADER_OUT ${CMAKE_CURRENT_BINARY_DIR}/shaders)
file(GLOB OE_SHADER_SOURCES CONFIGURE_DEPENDS ${OE_SHADER_DIR}/*.vert ${OE_SHADER_DIR}/*.frag ${OE_SHADER_DIR}/*.comp)
file(GLOB OE_SHADER_INCLUDES CONFIGURE_DEPENDS ${OE_SHADER_DIR}/*.glsl)
set(OE_SHADER_OUTPUTS)
foreach(src IN LISTS OE_SHADER_SOURCES)
  get_filename_component(name ${src} NAME)
  set(out ${OE_SHADER_OUT}/${name}.inc)
  # -mfmt=num writes the SPIR-V words as a C initializer list, embedded into the library.
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${OE_SHADER_OUT}
    COMMAND Vulkan::glslc --target-env=vulkan1.3 -O -mfmt=num -I ${OE_SHADER_DIR} ${src} -o ${out}
    DEPENDS ${src} ${OE_SHADER_INCLUDES}
    COMMENT "glslc ${name}")
  list(APPEND OE_SHADER_OUTPUTS ${out})
  if(name MATCHES "\\.comp$")
    # Compute shaders also with 64-bit atomics (depth and fragment id in one word).
    set(out64 ${OE_SHADER_OUT}/${name}.atomic64.inc)
    add_custom_command(OUTPUT ${out64}
      COMMAND ${CMAKE_COMMAND} -E make_directory ${OE_SHADER_OUT}
      COMMAND Vulkan::glslc --target-env=vulkan1.3 -O -mfmt=num -DOE_ATOMIC64 -I ${OE_SHADER_DIR} ${src} -o ${out64}
      DEPENDS ${src} ${OE_SHADER_INCLUDES}
      COMMENT "glslc ${name} (64-bit atomics)")
    list(APPEND OE_SHADER_OUTPUTS ${out64})
  endif()
endforeach()
add_custom_target(oe_shaders DEPENDS ${OE_SHADER_OUTPUTS})

file(GLOB OE_RENDER_SOURCES CONFIGURE_DEPENDS *.cpp vk/*.cpp scene/*.cpp passes/*.cpp)
add_library(oe_render STATIC ${OE_RENDER_SOURCES})
add_dependencies(oe_render oe_shaders)
target_include_directories(oe_render PUBLIC ${CMAKE_SOURCE_DIR}/libs PRIVATE ${OE_SHADER_OUT})
target_link_libraries(oe_render PUBLIC oe_core Vulkan::Vulkan PRIVATE oe_warnings TBB::tbb meshoptimizer::meshoptimizer)
# Vulkan structs are initialised as {VK_STRUCTURE_TYPE_...}: the remaining members are zero on purpose.
target_compile_options(oe_render PRIVATE -Wno-missing-field-initializers)
