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
#include "editor/BackgroundTask.h"
#include "editor/EditorDocument.h"
#include "editor/EditorTools.h"
#include "editor/ImGuiLayer.h"
#include "editor/Settings.h"
#include "render/Renderer.h"

namespace oe::editor {

struct GuiState {
  ToolSettings tool;
  std::string status;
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

struct GuiFrame {
  EditorDocument& doc;
  const Camera& camera;
  const std::optional<TerrainHit>& hover;
  double frameMs;
  const render::FrameStats& stats;
  Settings& settings;
  const BackgroundTask* task;  // the long operation running, or null
};

struct GuiActions {
  std::function<void()> undo, redo, save, saveAndQuit, discardAndQuit, quit, cancelTask;
  std::function<void(const std::string&)> saveAs, open, exportGltf, importHeightmap, importModel;
  std::function<void(const std::string& preset, IVec3 size, uint32_t seed)> newScene;
  std::function<void(const std::string& autosave, const std::string& scenePath)> recover;
};

void drawGui(GuiState& state, GuiFrame& frame, const GuiActions& actions);

}  // namespace oe::editor
