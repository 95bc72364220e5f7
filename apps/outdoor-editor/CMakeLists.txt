find_package(nlohmann_json REQUIRED)
find_package(glfw3 REQUIRED)
find_package(Vulkan REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

# The editor's logic without a window or a GPU (document, tools, brush drags, history, file tasks,
# autosave, bookmarks, the command table, input in the project's own key names, key bindings,
# settings, input scripts): tested headless by tests/editor. It includes no GLFW, Vulkan or ImGui.
set(OE_EDITOR_LOGIC_SOURCES
    editor/ApplyTool.cpp
    editor/AutosaveTimer.cpp
    editor/BackgroundTask.cpp
    editor/BrushDrag.cpp
    editor/CameraBookmarks.cpp
    editor/Commands.cpp
    editor/CursorPick.cpp
    editor/Editor.cpp
    editor/EditorInput.cpp
    editor/EditorTools.cpp
    editor/FileTasks.cpp
    editor/FlyCamera.cpp
    editor/History.cpp
    editor/Input.cpp
    editor/InputScript.cpp
    editor/KeyBindings.cpp
    editor/LogLine.cpp
    editor/Settings.cpp
    editor/TaskRunner.cpp
    editor/ToolStroke.cpp)
add_library(oe_editor_logic STATIC ${OE_EDITOR_LOGIC_SOURCES})
target_include_directories(oe_editor_logic PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# Kept window-free and GPU-free by a check at configure time, as libs/core is: the logic's sources,
# their headers and its header-only parts.
set(OE_EDITOR_LOGIC_HEADERS editor/Document.h editor/EditorTools.h editor/EditorUi.h editor/SceneView.h)
foreach(src ${OE_EDITOR_LOGIC_SOURCES})
  string(REGEX REPLACE "\\.cpp$" ".h" header ${src})
  list(APPEND OE_EDITOR_LOGIC_HEADERS ${header})
endforeach()
foreach(f ${OE_EDITOR_LOGIC_SOURCES} ${OE_EDITOR_LOGIC_HEADERS})
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${f} bad REGEX "#include *[<\"](vulkan/|GLFW/|imgui|render/)")
    if(bad)
      message(FATAL_ERROR "oe_editor_logic must not include window, GPU or GUI headers: ${f}: ${bad}")
    endif()
  endif()
endforeach()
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
