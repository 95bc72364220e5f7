#include "editor/KeyBindings.h"

#include <cctype>
#include <nlohmann/json.hpp>

namespace oe::editor {
namespace {

constexpr const char* kMoveNames[kMoveCount] = {"forward", "back", "left", "right", "down", "up", "faster"};

std::optional<int> parseModifier(std::string_view mod) {
  if (equalsIgnoringCase(mod, "ctrl") || equalsIgnoringCase(mod, "control")) return kModCtrl;
  if (equalsIgnoringCase(mod, "shift")) return kModShift;
  if (equalsIgnoringCase(mod, "alt")) return kModAlt;
  return std::nullopt;
}

// The chords of one settings entry: a string or an array of strings, all readable.
std::optional<std::vector<KeyChord>> readChords(const nlohmann::json& j) {
  std::vector<const nlohmann::json*> items;
  if (j.is_string())
    items.push_back(&j);
  else if (j.is_array())
    for (const auto& e : j) items.push_back(&e);
  if (items.empty()) return std::nullopt;
  std::vector<KeyChord> out;
  for (const nlohmann::json* e : items) {
    auto c = e->is_string() ? parseChord(e->get<std::string>()) : std::nullopt;
    if (!c) return std::nullopt;
    out.push_back(*c);
  }
  return out;
}

nlohmann::json chordsJson(const std::vector<KeyChord>& cs) {
  if (cs.size() == 1) return chordName(cs[0]);
  nlohmann::json arr = nlohmann::json::array();
  for (const KeyChord& c : cs) arr.push_back(chordName(c));
  return arr;
}

}  // namespace

std::optional<KeyChord> parseChord(std::string_view text) {
  KeyChord c;
  while (true) {
    size_t plus = text.find('+');
    if (plus == std::string_view::npos || plus + 1 == text.size()) break;  // "Ctrl++" is not a key we bind
    auto mod = parseModifier(text.substr(0, plus));
    if (!mod) return std::nullopt;
    c.mods |= *mod;
    text.remove_prefix(plus + 1);
  }
  auto key = keyFromName(text);
  if (!key) return std::nullopt;
  c.key = *key;
  return c;
}

std::string chordName(KeyChord c) {
  std::string s;
  if (c.mods & kModCtrl) s += "Ctrl+";
  if (c.mods & kModShift) s += "Shift+";
  if (c.mods & kModAlt) s += "Alt+";
  return s + keyName(c.key);
}

const char* moveName(Move m) {
  return int(m) >= 0 && int(m) < kMoveCount ? kMoveNames[int(m)] : "?";
}

KeyBindings::KeyBindings() : commands_(commands().size()) {
  const char* moveKeys[kMoveCount] = {"W", "S", "A", "D", "Q", "E", "LeftShift"};
  for (int m = 0; m < kMoveCount; ++m) moves_[size_t(m)].push_back(*parseChord(moveKeys[m]));
  moves_[size_t(Move::Faster)].push_back(*parseChord("RightShift"));
  for (size_t i = 0; i < commands().size(); ++i)
    for (const char* k : commands()[i].keys)
      if (k) commands_[i].push_back(*parseChord(k));
}

std::vector<KeyChord>* KeyBindings::chordsNamed(std::string_view name) {
  for (int m = 0; m < kMoveCount; ++m)
    if (name == kMoveNames[m]) return &moves_[size_t(m)];
  const Command* c = findCommand(name);
  return c ? &commands_[size_t(c - commands().data())] : nullptr;
}

void KeyBindings::apply(const nlohmann::json& keys, std::vector<std::string>* problems) {
  auto problem = [&](std::string s) {
    if (problems) problems->push_back(std::move(s));
  };
  if (!keys.is_object()) {
    problem("\"keys\" must be an object of action: key");
    return;
  }
  for (auto it = keys.begin(); it != keys.end(); ++it) {
    std::vector<KeyChord>* target = chordsNamed(it.key());
    if (!target) {
      problem("unknown action \"" + it.key() + "\"");
      continue;
    }
    auto chords = readChords(*it);
    if (!chords) {
      problem("cannot read the key for \"" + it.key() + "\" (" + it->dump() + ")");
      continue;
    }
    *target = std::move(*chords);
  }
}

nlohmann::json KeyBindings::toJson() const {
  nlohmann::json j = nlohmann::json::object();
  for (int m = 0; m < kMoveCount; ++m) j[kMoveNames[m]] = chordsJson(moves_[size_t(m)]);
  // Unbound commands are left out: an empty entry would not read back.
  for (size_t i = 0; i < commands_.size(); ++i)
    if (!commands_[i].empty()) j[commands()[i].id] = chordsJson(commands_[i]);
  return j;
}

const Command* KeyBindings::command(Key key, int mods) const {
  mods &= kModCtrl | kModShift | kModAlt;
  for (size_t i = 0; i < commands_.size(); ++i)
    for (const KeyChord& c : commands_[i])
      if (c.key == key && c.mods == mods) return &commands()[i];
  return nullptr;
}

bool KeyBindings::holds(Move m, Key key) const {
  for (const KeyChord& c : moves_[size_t(m)])
    if (c.key == key) return true;
  return false;
}

std::string KeyBindings::label(const Command& c) const {
  const auto& cs = commands_[size_t(&c - commands().data())];
  return cs.empty() ? "" : chordName(cs[0]);
}

std::string KeyBindings::label(std::string_view commandId) const {
  const Command* c = findCommand(commandId);
  return c ? label(*c) : "";
}

std::string KeyBindings::label(Move m) const {
  const auto& cs = moves_[size_t(m)];
  return cs.empty() ? "" : chordName(cs[0]);
}

}  // namespace oe::editor
