#pragma once
// The editor's key bindings: which key (with Ctrl, Shift or Alt) runs which command, and which
// keys fly the camera while held. The defaults are the command table's (Commands.h) and the ones
// below; the settings file may rebind any command or movement by its id, e.g. "keys": {"undo":
// "Ctrl+Z", "redo": ["Ctrl+Y", "Ctrl+Shift+Z"], "forward": "Up"}. Key names: letters, digits,
// F1..F25, Up, Down, Left, Right, Space, Tab, Enter, Escape, Delete, Home, End, PageUp, PageDown.
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "editor/Commands.h"
#include "editor/Input.h"

namespace oe::editor {

// Held: active while the key is down (their modifiers are not looked at).
enum class Move : int { Forward, Back, Left, Right, Down, Up, Faster, Count };
inline constexpr int kMoveCount = int(Move::Count);

struct KeyChord {
  Key key = Key::Unknown;
  int mods = 0;  // kMod* bits
  friend bool operator==(const KeyChord&, const KeyChord&) = default;
};

// "Ctrl+Shift+Z" -> chord; nullopt for an unknown key name.
std::optional<KeyChord> parseChord(std::string_view text);
std::string chordName(KeyChord c);
const char* moveName(Move m);  // the settings file's name: "forward", "faster", ...

class KeyBindings {
 public:
  KeyBindings();  // the defaults

  // Rebinds the commands and movements named in a JSON object; entries that are not understood are
  // skipped and described in `problems` (the command keeps its binding).
  void apply(const nlohmann::json& keys, std::vector<std::string>* problems);
  nlohmann::json toJson() const;

  // The command a key press with these modifiers runs (only Ctrl, Shift and Alt count).
  const Command* command(Key key, int mods) const;
  // Whether `key` drives held movement `m`.
  bool holds(Move m, Key key) const;
  // For labels: "Ctrl+Z" (the first binding), or "" if unbound.
  std::string label(const Command& c) const;
  std::string label(std::string_view commandId) const;
  std::string label(Move m) const;

 private:
  std::vector<KeyChord>* chordsNamed(std::string_view name);
  std::array<std::vector<KeyChord>, kMoveCount> moves_;
  std::vector<std::vector<KeyChord>> commands_;  // by index in commands()
};

}  // namespace oe::editor
