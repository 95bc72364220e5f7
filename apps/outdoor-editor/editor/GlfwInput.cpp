#include "editor/GlfwInput.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

namespace oe::editor {
namespace {

struct Span {
  int first, last;
  Key key;  // GLFW's `first`
};
// GLFW's letters, digits and function keys are contiguous, as ours are.
constexpr Span kSpans[] = {
    {GLFW_KEY_A, GLFW_KEY_Z, Key::A},
    {GLFW_KEY_0, GLFW_KEY_9, Key::Num0},
    {GLFW_KEY_F1, GLFW_KEY_F25, Key::F1},
};
constexpr std::pair<int, Key> kSingles[] = {
    {GLFW_KEY_SPACE, Key::Space},
    {GLFW_KEY_TAB, Key::Tab},
    {GLFW_KEY_ENTER, Key::Enter},
    {GLFW_KEY_ESCAPE, Key::Escape},
    {GLFW_KEY_BACKSPACE, Key::Backspace},
    {GLFW_KEY_DELETE, Key::Delete},
    {GLFW_KEY_INSERT, Key::Insert},
    {GLFW_KEY_HOME, Key::Home},
    {GLFW_KEY_END, Key::End},
    {GLFW_KEY_PAGE_UP, Key::PageUp},
    {GLFW_KEY_PAGE_DOWN, Key::PageDown},
    {GLFW_KEY_UP, Key::Up},
    {GLFW_KEY_DOWN, Key::Down},
    {GLFW_KEY_LEFT, Key::Left},
    {GLFW_KEY_RIGHT, Key::Right},
    {GLFW_KEY_LEFT_SHIFT, Key::LeftShift},
    {GLFW_KEY_RIGHT_SHIFT, Key::RightShift},
    {GLFW_KEY_LEFT_CONTROL, Key::LeftCtrl},
    {GLFW_KEY_RIGHT_CONTROL, Key::RightCtrl},
    {GLFW_KEY_LEFT_ALT, Key::LeftAlt},
    {GLFW_KEY_RIGHT_ALT, Key::RightAlt},
    {GLFW_KEY_MINUS, Key::Minus},
    {GLFW_KEY_EQUAL, Key::Equal},
    {GLFW_KEY_COMMA, Key::Comma},
    {GLFW_KEY_PERIOD, Key::Period},
    {GLFW_KEY_SLASH, Key::Slash},
};

bool guiWantsMouse() {
  return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse;
}
bool guiWantsKeys() {
  return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard;
}
EditorInput& inputOf(GLFWwindow* w) {
  return *static_cast<EditorInput*>(glfwGetWindowUserPointer(w));
}

}  // namespace

Key keyFromGlfw(int key) {
  for (const Span& s : kSpans)
    if (key >= s.first && key <= s.last) return offsetKey(s.key, key - s.first);
  for (auto [code, k] : kSingles)
    if (code == key) return k;
  return Key::Unknown;
}

MouseButton buttonFromGlfw(int button) {
  switch (button) {
    case GLFW_MOUSE_BUTTON_LEFT:
      return MouseButton::Left;
    case GLFW_MOUSE_BUTTON_RIGHT:
      return MouseButton::Right;
    case GLFW_MOUSE_BUTTON_MIDDLE:
      return MouseButton::Middle;
    default:
      return MouseButton::Other;
  }
}

KeyAction actionFromGlfw(int action) {
  return action == GLFW_PRESS    ? KeyAction::Press
         : action == GLFW_REPEAT ? KeyAction::Repeat
                                 : KeyAction::Release;
}

int modsFromGlfw(int mods) {
  return (mods & GLFW_MOD_SHIFT ? kModShift : 0) | (mods & GLFW_MOD_CONTROL ? kModCtrl : 0) |
         (mods & GLFW_MOD_ALT ? kModAlt : 0);
}

int modsNow(GLFWwindow* w) {
  auto down = [w](int a, int b) { return glfwGetKey(w, a) == GLFW_PRESS || glfwGetKey(w, b) == GLFW_PRESS; };
  return (down(GLFW_KEY_LEFT_SHIFT, GLFW_KEY_RIGHT_SHIFT) ? kModShift : 0) |
         (down(GLFW_KEY_LEFT_CONTROL, GLFW_KEY_RIGHT_CONTROL) ? kModCtrl : 0);
}

void connectInput(GLFWwindow* window, EditorInput& input) {
  glfwSetWindowUserPointer(window, &input);
  glfwSetKeyCallback(window, [](GLFWwindow* w, int key, int, int action, int mods) {
    if (!guiWantsKeys()) inputOf(w).onKey(keyFromGlfw(key), actionFromGlfw(action), modsFromGlfw(mods));
  });
  // A release always goes through: a drag that ends over a panel still ends.
  glfwSetMouseButtonCallback(window, [](GLFWwindow* w, int button, int action, int mods) {
    if (!guiWantsMouse() || action == GLFW_RELEASE)
      inputOf(w).onButton(buttonFromGlfw(button), actionFromGlfw(action), modsFromGlfw(mods));
  });
  glfwSetCursorPosCallback(window, [](GLFWwindow* w, double x, double y) {
    inputOf(w).onCursor({float(x), float(y)}, modsNow(w));
  });
  glfwSetScrollCallback(window, [](GLFWwindow* w, double, double dy) {
    if (!guiWantsMouse()) inputOf(w).onScroll(dy, modsNow(w));
  });
}

}  // namespace oe::editor
