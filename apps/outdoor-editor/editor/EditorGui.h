#pragma once
// The editor's Dear ImGui panels: menu bar, tool panel with material and model palettes, undo
// history, status bar, and the file and confirmation dialogs. They read the document and call
// back for anything that changes it.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/pick/TerrainPick.h"
#include "editor/Commands.h"
#include "editor/Editor.h"
#include "editor/ImGuiLayer.h"
#include "render/Renderer.h"

namespace oe::editor {

// What the panels and dialogs keep between frames (the tool and the status line are the editor's).
struct GuiState {
  std::vector<glm::vec3> swatches;         // mean colour of each terrain material (linear)
  std::vector<AtlasImage> materialImages;  // each terrain material's texture, in the GUI atlas
  std::vector<AtlasImage> modelImages;     // each model type's thumbnail (once rendered)
  const void* modelImagesOf = nullptr;     // the document they were rendered for
  bool wantModelImages = false;            // the palette is on screen without them
  bool openSaveAs = false, confirmQuit = false;
  std::string pendingOpen;                 // a scene to open once the user agreed to drop unsaved changes
  std::string recoverOffer, recoverScene;  // an autosave offered for recovery, and its scene file
  std::string confirmReplace;              // Save As or Export asked to replace this file
  bool replaceIsExport = false;
  bool pendingNew = false;
  // Dialogs.
  enum class FileDialog {
    None,
    Open,
    SaveAs,
    ExportGltf,
    ImportHeightmap,
    ImportModel
  } fileDialog = FileDialog::None;
  std::string dialogFolder, dialogName;
  bool openNewScene = false;
  int newPreset = 0, newSize[3] = {256, 128, 256}, newSeed = 1;
};

// What one frame's GUI reads and changes: the editor, and the commands that the menus run.
struct GuiFrame {
  Editor& editor;
  CommandContext& commands;
  double frameMs;
  const render::FrameStats& stats;
  Document& doc = editor.doc();
  ToolSettings& tool = editor.tool;
  std::string& status = editor.status;
  const std::optional<TerrainHit>& hover = editor.hover;
  Settings& settings = editor.settings();
  const BackgroundTask* task = editor.tasks().current();  // the long operation running, or null
};

// What only the window can do, asked for by the quit prompt.
struct GuiActions {
  std::function<void()> saveAndQuit, discardAndQuit;
};

void drawGui(GuiState& state, GuiFrame& frame, const GuiActions& actions);
// A file dialog's answer: Save As or Export glTF to `path`.
void saveOrExport(GuiFrame& f, const std::string& path, bool isExport);

}  // namespace oe::editor
