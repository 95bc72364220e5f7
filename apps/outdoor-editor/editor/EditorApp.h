#pragma once
// The editor: a GLFW window with the scene rendered by oe_render, a fly camera, the editing
// modes and the Dear ImGui panels. Input arrives through GLFW callbacks or, for tests and demos,
// a recorded input script fed through the same handlers.
#include <optional>
#include <string>

#include <glm/vec3.hpp>

namespace oe::editor {

struct EditorOptions {
  std::string scene;   // empty: a new default scene
  std::string script;  // recorded input (JSON), run from the first frame
  std::string camera;  // EX,EY,EZ:TX,TY,TZ start camera
  bool validation = false;
  int width = 0, height = 0;    // 0: from the settings
  std::string raster = "auto";  // "pipeline", "compute" or "auto" (the faster, timed once per device)
};

// Runs until the window closes (or the script quits). Returns the process exit code; prints a
// clear message and returns 2 when there is no display.
int runEditor(const EditorOptions& options);

}  // namespace oe::editor
