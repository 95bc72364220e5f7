#pragma once
// Every command of the editor in one table: its id, where it sits in the menus, its default keys,
// when it is enabled and what it does. The menus are drawn from it, the key bindings default to
// and rebind it by id, and input scripts run it by id ({"menu": "saveAs", "path": ...}).
// The ids are the names the settings file ("keys": {"undo": ...}) and input scripts already use.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "core/voxel/Coords.h"

namespace oe::editor {

class Editor;
class EditorUi;

struct CommandContext {
  Editor& editor;
  EditorUi& ui;
};

// What a command was given. From a menu or a key nothing is (`given` false): commands that need a
// file or new-scene settings ask for them. A script or a dialog's answer gives them.
struct CommandArgs {
  bool given = false;
  std::string path, preset = "default";
  IVec3 size{256, 128, 256};
  uint32_t seed = 1;
};

enum class Menu : uint8_t { None, File, Edit };
// What a script must give: a path for a file command, new-scene settings (optional) for "new".
enum class CommandInput : uint8_t { None, Path, NewScene };
// A menu entry that is a submenu the GUI fills itself (recent files, autosaves to recover).
enum class Submenu : uint8_t { None, RecentFiles, Recover };

struct Command {
  const char* id;
  Menu menu;
  const char* label;                // in the menu (and in the GUI's hints)
  std::array<const char*, 2> keys;  // default chords ("Ctrl+S"), null where there are fewer
  CommandInput input;
  bool (*enabled)(const CommandContext&);  // null: always
  void (*run)(CommandContext&, const CommandArgs&);
  bool separatorBefore = false;
  Submenu submenu = Submenu::None;
};

std::span<const Command> commands();
const Command* findCommand(std::string_view id);
const char* menuName(Menu menu);
bool commandEnabled(const Command& c, const CommandContext& ctx);
// Runs the command if it is enabled; returns whether it ran.
bool runCommand(const Command& c, CommandContext& ctx, const CommandArgs& args = {});

}  // namespace oe::editor
