#include "editor/Input.h"

#include <cctype>

namespace oe::editor {
namespace {

struct Named {
  const char* name;
  Key key;
};
constexpr Named kNamedKeys[] = {
    {"Space", Key::Space},
    {"Tab", Key::Tab},
    {"Enter", Key::Enter},
    {"Escape", Key::Escape},
    {"Backspace", Key::Backspace},
    {"Delete", Key::Delete},
    {"Insert", Key::Insert},
    {"Home", Key::Home},
    {"End", Key::End},
    {"PageUp", Key::PageUp},
    {"PageDown", Key::PageDown},
    {"Up", Key::Up},
    {"Down", Key::Down},
    {"Left", Key::Left},
    {"Right", Key::Right},
    {"LeftShift", Key::LeftShift},
    {"RightShift", Key::RightShift},
    {"LeftCtrl", Key::LeftCtrl},
    {"RightCtrl", Key::RightCtrl},
    {"LeftAlt", Key::LeftAlt},
    {"RightAlt", Key::RightAlt},
    {"Minus", Key::Minus},
    {"Equal", Key::Equal},
    {"Comma", Key::Comma},
    {"Period", Key::Period},
    {"Slash", Key::Slash},
};

std::optional<Key> functionKeyFromName(std::string_view k) {
  int n = 0;
  for (char c : k.substr(1)) {
    if (c < '0' || c > '9') return std::nullopt;
    n = n * 10 + (c - '0');
  }
  if (n >= 1 && n <= 25) return functionKey(n);
  return std::nullopt;
}

bool within(Key k, Key first, Key last) {
  return int(k) >= int(first) && int(k) <= int(last);
}

}  // namespace

bool equalsIgnoringCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (size_t i = 0; i < a.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i])))
      return false;
  return true;
}

std::optional<Key> keyFromName(std::string_view k) {
  if (k.size() == 1) {
    char c = char(std::toupper(static_cast<unsigned char>(k[0])));
    if (c >= 'A' && c <= 'Z') return letterKey(c);
    if (c >= '0' && c <= '9') return digitKey(c - '0');
  }
  if (k.size() >= 2 && k.size() <= 3 && (k[0] == 'F' || k[0] == 'f')) return functionKeyFromName(k);
  for (const Named& n : kNamedKeys)
    if (equalsIgnoringCase(k, n.name)) return n.key;
  return std::nullopt;
}

std::string keyName(Key key) {
  if (within(key, Key::A, Key::Z)) return std::string(1, char('A' + (int(key) - int(Key::A))));
  if (within(key, Key::Num0, Key::Num9)) return std::string(1, char('0' + (int(key) - int(Key::Num0))));
  if (within(key, Key::F1, Key::F25)) return "F" + std::to_string(int(key) - int(Key::F1) + 1);
  for (const Named& n : kNamedKeys)
    if (n.key == key) return n.name;
  return "?";
}

}  // namespace oe::editor
