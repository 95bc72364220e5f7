#pragma once
// The editor's input, in the project's own key and button names: held keys fly the camera, key
// presses run their bound command, the right button looks around, the middle button (or Alt +
// left) orbits the point under the cursor, the left button drags the tool, the wheel sizes the
// brush (with Ctrl its strength). The window's callbacks and input scripts both call these.
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include "editor/Commands.h"
#include "editor/CursorPick.h"
#include "editor/FlyCamera.h"
#include "editor/Input.h"

namespace oe::editor {

class EditorInput {
 public:
  explicit EditorInput(CommandContext ctx) : ctx_(ctx) {}

  void onKey(Key key, KeyAction action, int mods);
  void onButton(MouseButton button, KeyAction action, int mods);
  void onCursor(glm::vec2 points, int mods);
  void onScroll(double dy, int mods);
  // The image's size and the screen's scale, for picking (call when they change).
  void setViewport(const Viewport& v) { viewport_ = v; }
  const FlyInput& fly() const { return fly_; }
  CommandContext& commands() { return ctx_; }

 private:
  void pick();
  void startOrbit();
  CommandContext ctx_;
  Viewport viewport_;
  FlyInput fly_;
  bool looking_ = false, orbiting_ = false;
  glm::vec3 orbitPivot_{0.0f};
  glm::vec2 cursor_{0.0f};
};

}  // namespace oe::editor
