#pragma once
// The window layer's input: GLFW's key, button, action and modifier codes become the editor's own
// (Input.h) here and nowhere else, and the window's callbacks feed EditorInput, skipping what the
// GUI consumes.
#include "editor/EditorInput.h"
#include "editor/Input.h"

struct GLFWwindow;

namespace oe::editor {

Key keyFromGlfw(int key);
MouseButton buttonFromGlfw(int button);
KeyAction actionFromGlfw(int action);
int modsFromGlfw(int mods);
// The modifiers held now (cursor and scroll events carry none).
int modsNow(GLFWwindow* window);

// Sets the window's callbacks (before the GUI backend installs its own, which chain to these).
void connectInput(GLFWwindow* window, EditorInput& input);

}  // namespace oe::editor
