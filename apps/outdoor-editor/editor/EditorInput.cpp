#include "editor/EditorInput.h"

#include <algorithm>

#include "editor/Editor.h"

namespace oe::editor {

void EditorInput::onKey(Key key, KeyAction action, int mods) {
  const KeyBindings& kb = ctx_.editor.settings().keys;
  bool down = action != KeyAction::Release;
  // Held keys move the camera; with Ctrl they are shortcuts instead (Ctrl+S saves).
  bool move = down && !(mods & kModCtrl);
  bool* held[] = {&fly_.forward, &fly_.back, &fly_.left, &fly_.right, &fly_.down, &fly_.up};
  for (int m = 0; m < 6; ++m)
    if (kb.holds(Move(m), key)) *held[m] = move;
  if (kb.holds(Move::Faster, key)) fly_.fast = down;
  if (action != KeyAction::Press) return;
  if (const Command* c = kb.command(key, mods)) runCommand(*c, ctx_);
}

void EditorInput::onButton(MouseButton button, KeyAction action, int mods) {
  bool press = action == KeyAction::Press;
  if (button == MouseButton::Right) looking_ = press;
  bool left = button == MouseButton::Left, middle = button == MouseButton::Middle;
  if (press && (middle || (left && (mods & kModAlt)))) return startOrbit();
  if (!press && orbiting_ && (middle || left)) orbiting_ = false;
  if (!left) return;
  BrushDrag& drag = ctx_.editor.drag();
  if (!press) return drag.release();
  pick();
  drag.press(mods & kModShift);
}

void EditorInput::onCursor(glm::vec2 now, int mods) {
  FlyCamera& camera = ctx_.editor.camera();
  if (looking_) camera.look(now.x - cursor_.x, now.y - cursor_.y);
  if (orbiting_) camera.orbit(orbitPivot_, now.x - cursor_.x, now.y - cursor_.y);
  cursor_ = now;
  pick();
  ctx_.editor.drag().move(mods & kModShift);
}

void EditorInput::onScroll(double dy, int mods) {
  ToolSettings& t = ctx_.editor.tool;
  float k = dy > 0 ? 1.1f : 1.0f / 1.1f;
  if (mods & kModCtrl)
    t.strength = std::clamp(t.strength * k, 0.02f, 1.0f);
  else
    t.radius = std::clamp(t.radius * k, kMinBrushRadius, kMaxBrushRadius);
}

void EditorInput::pick() {
  Editor& e = ctx_.editor;
  e.hover = pickUnderCursor(e.doc(), e.camera().camera(), viewport_, cursor_);
}

// Orbit around the point under the cursor, or a point ahead where there is none.
void EditorInput::startOrbit() {
  pick();
  const Camera& c = ctx_.editor.camera().camera();
  orbitPivot_ = ctx_.editor.hover ? ctx_.editor.hover->position : c.position + c.forward() * 30.0f;
  orbiting_ = true;
}

}  // namespace oe::editor
