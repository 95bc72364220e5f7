#include "editor/Commands.h"

#include <algorithm>

#include "editor/CameraBookmarks.h"
#include "editor/Editor.h"
#include "editor/EditorUi.h"

namespace oe::editor {
namespace {

using Ctx = CommandContext;
using Args = CommandArgs;

bool canUndo(const Ctx& c) {
  return c.editor.doc().undoStack().canUndo();
}
bool canRedo(const Ctx& c) {
  return c.editor.doc().undoStack().canRedo();
}
bool cancellable(const Ctx& c) {
  const BackgroundTask* t = c.editor.tasks().current();
  return t && t->cancellable();
}

// A file command: with a path it runs, without one it asks for it.
template <FileQuestion Q, void (FileTasks::*Run)(const std::string&)>
void fileCommand(Ctx& c, const Args& a) {
  if (a.given)
    (c.editor.files().*Run)(a.path);
  else
    c.ui.askForFile(Q);
}

void newScene(Ctx& c, const Args& a) {
  if (a.given)
    c.editor.files().newScene(a.preset, a.size, a.seed);
  else
    c.ui.askNewScene();
}
void save(Ctx& c, const Args&) {
  if (c.editor.doc().path().empty())
    c.ui.askForFile(FileQuestion::SaveAs);
  else
    c.editor.files().save();
}
void quit(Ctx& c, const Args&) {
  c.ui.quit();
}
void cancelTask(Ctx& c, const Args&) {
  c.editor.tasks().cancel();
}
void undo(Ctx& c, const Args&) {
  c.editor.history().undo();
}
void redo(Ctx& c, const Args&) {
  c.editor.history().redo();
}
template <Mode M>
void setMode(Ctx& c, const Args&) {
  c.editor.tool.mode = M;
}
void frame(Ctx& c, const Args&) {
  Editor& e = c.editor;
  if (e.hover) e.camera().frame(e.hover->position, std::max(15.0f, 4.0f * e.tool.radius));
}
void toggleScatter(Ctx& c, const Args&) {
  c.editor.tool.scatter = !c.editor.tool.scatter;
}
template <int Step>
void cycle(Ctx& c, const Args&) {
  cycleChoice(c.editor.tool, Step, uint32_t(c.editor.doc().catalog().size()));
}
template <int Slot>
void goToBookmark(Ctx& c, const Args&) {
  std::string why = oe::editor::goToBookmark(c.editor.doc(), c.editor.camera().camera(), Slot);
  if (!why.empty()) c.editor.status = why;
}
template <int Slot>
void storeBookmark(Ctx& c, const Args&) {
  Editor& e = c.editor;
  if (e.refuseWhileBusy()) return;  // a save may be reading the scene's settings
  e.status = oe::editor::storeBookmark(e.doc(), e.camera().camera(), Slot);
  e.markEdited();
}

using F = FileTasks;
using Q = FileQuestion;
constexpr auto None = CommandInput::None;
constexpr auto Path = CommandInput::Path;

// The File menu in its order on screen; then the Edit menu; then commands without a menu entry.
const Command kCommands[] = {
    {"new", Menu::File, "New...", {}, CommandInput::NewScene, nullptr, newScene},
    {"open", Menu::File, "Open...", {}, Path, nullptr, fileCommand<Q::Open, &F::open>},
    {"open_recent", Menu::File, "Open Recent", {}, None, nullptr, nullptr, false, Submenu::RecentFiles},
    {"save", Menu::File, "Save", {"Ctrl+S"}, None, nullptr, save},
    {"saveAs", Menu::File, "Save As...", {}, Path, nullptr, fileCommand<Q::SaveAs, &F::saveAs>},
    {"recover", Menu::File, "Recover", {}, None, nullptr, nullptr, false, Submenu::Recover},
    {"export",
     Menu::File,
     "Export glTF...",
     {},
     Path,
     nullptr,
     fileCommand<Q::ExportGltf, &F::exportGltf>,
     true},
    {"importHeightmap",
     Menu::File,
     "Import heightmap...",
     {},
     Path,
     nullptr,
     fileCommand<Q::ImportHeightmap, &F::importHeightmap>},
    {"importModel",
     Menu::File,
     "Import model...",
     {},
     Path,
     nullptr,
     fileCommand<Q::ImportModel, &F::importModel>},
    {"quit", Menu::File, "Quit", {"Ctrl+Q"}, None, nullptr, quit, true},
    {"undo", Menu::Edit, "Undo", {"Ctrl+Z"}, None, canUndo, undo},
    {"redo", Menu::Edit, "Redo", {"Ctrl+Y", "Ctrl+Shift+Z"}, None, canRedo, redo},
    {"cancelTask", Menu::None, "Cancel", {}, None, cancellable, cancelTask},
    {"mode_sculpt", Menu::None, "Sculpt", {"1"}, None, nullptr, setMode<Mode::Sculpt>},
    {"mode_paint", Menu::None, "Paint", {"2"}, None, nullptr, setMode<Mode::Paint>},
    {"mode_place", Menu::None, "Place", {"3"}, None, nullptr, setMode<Mode::Place>},
    {"mode_erase", Menu::None, "Erase", {"4"}, None, nullptr, setMode<Mode::Erase>},
    {"frame", Menu::None, "Frame", {"F"}, None, nullptr, frame},
    {"toggle_scatter", Menu::None, "Scatter brush", {"T"}, None, nullptr, toggleScatter},
    {"next", Menu::None, "Next", {"M"}, None, nullptr, cycle<1>},
    {"previous", Menu::None, "Previous", {"N"}, None, nullptr, cycle<-1>},
    {"bookmark_f5", Menu::None, "Bookmark F5", {"F5"}, None, nullptr, goToBookmark<0>},
    {"bookmark_f6", Menu::None, "Bookmark F6", {"F6"}, None, nullptr, goToBookmark<1>},
    {"bookmark_f7", Menu::None, "Bookmark F7", {"F7"}, None, nullptr, goToBookmark<2>},
    {"bookmark_f8", Menu::None, "Bookmark F8", {"F8"}, None, nullptr, goToBookmark<3>},
    {"store_bookmark_f5", Menu::None, "Store bookmark F5", {"Ctrl+F5"}, None, nullptr, storeBookmark<0>},
    {"store_bookmark_f6", Menu::None, "Store bookmark F6", {"Ctrl+F6"}, None, nullptr, storeBookmark<1>},
    {"store_bookmark_f7", Menu::None, "Store bookmark F7", {"Ctrl+F7"}, None, nullptr, storeBookmark<2>},
    {"store_bookmark_f8", Menu::None, "Store bookmark F8", {"Ctrl+F8"}, None, nullptr, storeBookmark<3>},
};

}  // namespace

std::span<const Command> commands() {
  return kCommands;
}

const Command* findCommand(std::string_view id) {
  for (const Command& c : kCommands)
    if (id == c.id) return &c;
  return nullptr;
}

const char* menuName(Menu menu) {
  switch (menu) {
    case Menu::File:
      return "File";
    case Menu::Edit:
      return "Edit";
    case Menu::None:
      break;
  }
  return "";
}

bool commandEnabled(const Command& c, const CommandContext& ctx) {
  return c.run && (!c.enabled || c.enabled(ctx));
}

bool runCommand(const Command& c, CommandContext& ctx, const CommandArgs& args) {
  if (!commandEnabled(c, ctx)) return false;
  c.run(ctx, args);
  return true;
}

}  // namespace oe::editor
