#pragma once
// The editor's own names for keys, mouse buttons and modifiers. The logic, the key bindings, the
// settings file and input scripts speak these; only the window layer (GlfwInput.cpp) knows GLFW's
// codes, so nothing below the window depends on the windowing library.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>

namespace oe::editor {

// Letters, digits and function keys are contiguous, so that Key::A + n is the n-th letter.
enum class Key : uint16_t {
  Unknown,
  A,
  B,
  C,
  D,
  E,
  F,
  G,
  H,
  I,
  J,
  K,
  L,
  M,
  N,
  O,
  P,
  Q,
  R,
  S,
  T,
  U,
  V,
  W,
  X,
  Y,
  Z,
  Num0,
  Num1,
  Num2,
  Num3,
  Num4,
  Num5,
  Num6,
  Num7,
  Num8,
  Num9,
  F1,
  F2,
  F3,
  F4,
  F5,
  F6,
  F7,
  F8,
  F9,
  F10,
  F11,
  F12,
  F13,
  F14,
  F15,
  F16,
  F17,
  F18,
  F19,
  F20,
  F21,
  F22,
  F23,
  F24,
  F25,
  Space,
  Tab,
  Enter,
  Escape,
  Backspace,
  Delete,
  Insert,
  Home,
  End,
  PageUp,
  PageDown,
  Up,
  Down,
  Left,
  Right,
  LeftShift,
  RightShift,
  LeftCtrl,
  RightCtrl,
  LeftAlt,
  RightAlt,
  Minus,
  Equal,
  Comma,
  Period,
  Slash,
};

enum class MouseButton : uint8_t { Left, Right, Middle, Other };
enum class KeyAction : uint8_t { Release, Press, Repeat };  // Repeat: a key held down

// Modifier flags, or-ed together.
inline constexpr int kModShift = 1, kModCtrl = 2, kModAlt = 4;

inline constexpr Key offsetKey(Key first, int n) {
  return Key(int(first) + n);
}
inline constexpr Key letterKey(char upper) {
  return offsetKey(Key::A, upper - 'A');
}
inline constexpr Key digitKey(int d) {
  return offsetKey(Key::Num0, d);
}
inline constexpr Key functionKey(int n) {  // F1 .. F25
  return offsetKey(Key::F1, n - 1);
}

// The names the settings file and scripts use: "Z", "3", "F7", "PageUp", "LeftShift" (any case);
// nullopt for a name that is not a key.
std::optional<Key> keyFromName(std::string_view name);
std::string keyName(Key key);  // "?" for Key::Unknown

// ASCII letters compared without case (key and modifier names).
bool equalsIgnoringCase(std::string_view a, std::string_view b);

}  // namespace oe::editor
