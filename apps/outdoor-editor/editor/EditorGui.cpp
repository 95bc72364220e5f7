#include "editor/EditorGui.h"

#include <array>
#include <cctype>

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <filesystem>

#include "core/voxel/Materials.h"
#include "editor/FileSafetyGui.h"

namespace oe::editor {
namespace {

namespace fs = std::filesystem;
const char* const kPresets[] = {"default", "flat", "hills", "planet"};

// GUI colours are linear: the swapchain encodes them to sRGB.
ImVec4 display(glm::vec3 linear) {
  return ImVec4(linear.r, linear.g, linear.b, 1.0f);
}

// A thick white frame around the last item: the material or model in use.
void selectedFrame() {
  ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  ImGui::GetWindowDrawList()->AddRect(ImVec2(lo.x - 1, lo.y - 1), ImVec2(hi.x + 1, hi.y + 1),
                                      IM_COL32(255, 255, 255, 255), 0.0f, 0, 3.0f);
}

// The File menu's Open Recent submenu.
void recentMenu(GuiState& st, GuiFrame& f) {
  if (!ImGui::BeginMenu("Open Recent", !f.settings.recentFiles.empty())) return;
  for (const std::string& r : f.settings.recentFiles)
    if (ImGui::MenuItem(r.c_str())) st.pendingOpen = r;
  ImGui::EndMenu();
}

void commandItem(const Command& c, GuiState& st, GuiFrame& f) {
  if (c.separatorBefore) ImGui::Separator();
  switch (c.submenu) {
    case Submenu::RecentFiles:
      return recentMenu(st, f);
    case Submenu::Recover:
      return recoverMenu(st, f);
    case Submenu::None:
      break;
  }
  std::string keys = f.settings.keys.label(c);
  if (ImGui::MenuItem(c.label, keys.c_str(), false, commandEnabled(c, f.commands))) runCommand(c, f.commands);
}

// The menus, drawn from the command table; greyed while a long operation runs.
void menuBar(GuiState& st, GuiFrame& f) {
  if (!ImGui::BeginMainMenuBar()) return;
  for (Menu m : {Menu::File, Menu::Edit}) {
    if (!ImGui::BeginMenu(menuName(m), f.task == nullptr)) continue;
    for (const Command& c : commands())
      if (c.menu == m) commandItem(c, st, f);
    ImGui::EndMenu();
  }
  ImGui::EndMainMenuBar();
}

void modeButtons(ToolSettings& t, const KeyBindings& k) {
  const char* ids[] = {"mode_sculpt", "mode_paint", "mode_place", "mode_erase"};
  for (int m = 0; m < 4; ++m) {
    if (m % 2) ImGui::SameLine(140);
    std::string label = k.label(ids[m]) + " " + modeName(Mode(m));
    if (ImGui::RadioButton(label.c_str(), int(t.mode) == m)) t.mode = Mode(m);
  }
}

void brushControls(ToolSettings& t) {
  if (t.mode == Mode::Sculpt) {
    auto name = [](void*, int i, const char** out) {
      *out = brushPresets()[size_t(i)].name;
      return true;
    };
    ImGui::Combo("Brush", &t.brush, name, nullptr, int(brushPresets().size()));
    if (toolBrush(t).sculptChoosesOperation) {
      int op = t.sculptOperation == Operation::Add ? 0 : 1;
      const char* ops[] = {"Add", "Subtract"};
      if (ImGui::Combo("Operation", &op, ops, 2))
        t.sculptOperation = op == 0 ? Operation::Add : Operation::Subtract;
    }
  }
  if (t.mode == Mode::Sculpt || t.mode == Mode::Paint) {
    int fo = int(t.falloff);
    // The core's falloff names, capitalised, in enum order.
    static const auto labels = [] {
      std::array<std::string, kFalloffNames.size()> l;
      for (size_t i = 0; i < l.size(); ++i) l[i] = kFalloffNames[i], l[i][0] = char(std::toupper(l[i][0]));
      return l;
    }();
    auto label = [](void*, int i, const char** out) { return *out = labels[size_t(i)].c_str(), true; };
    if (ImGui::Combo("Falloff", &fo, label, nullptr, int(labels.size()))) t.falloff = Falloff(fo);
    ImGui::SliderFloat("Strength", &t.strength, 0.02f, 1.0f, "%.2f", ImGuiSliderFlags_AlwaysClamp);
  }
  ImGui::SliderFloat("Radius", &t.radius, kMinBrushRadius, kMaxBrushRadius, "%.1f m",
                     ImGuiSliderFlags_Logarithmic | ImGuiSliderFlags_AlwaysClamp);
}

void materialPalette(GuiState& st, ToolSettings& t) {
  ImGui::TextUnformatted("Material");
  for (int m = 0; m < kMaterialCount && m < int(st.swatches.size()); ++m) {
    if (m % 4) ImGui::SameLine();
    ImGui::PushID(m);
    bool clicked;
    if (size_t(m) < st.materialImages.size()) {
      const AtlasImage& im = st.materialImages[size_t(m)];
      clicked = ImGui::ImageButton(ImGui::GetIO().Fonts->TexID, ImVec2(52, 52), im.uv0, im.uv1, 2);
    } else {
      clicked = ImGui::ColorButton("##swatch", display(st.swatches[size_t(m)]), ImGuiColorEditFlags_NoAlpha,
                                   ImVec2(56, 56));
    }
    if (clicked) t.material = MaterialId(m);
    if (t.material == m) selectedFrame();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", std::string(materialName(MaterialId(m))).c_str());
    ImGui::PopID();
  }
  ImGui::Text("Painting: %s", std::string(materialName(t.material)).c_str());
}

// One model type of the palette: its thumbnail in a row of four, or its name.
void modelChoice(GuiState& st, ToolSettings& t, const Catalog& c, uint32_t i, bool pictures, int& column) {
  ImGui::PushID(int(i));
  if (pictures) {
    if (column % 4) ImGui::SameLine();
    ++column;
    const AtlasImage& im = st.modelImages[i];
    if (ImGui::ImageButton(ImGui::GetIO().Fonts->TexID, ImVec2(50, 50), im.uv0, im.uv1, 2,
                           ImVec4(0.02f, 0.02f, 0.02f, 1.0f)))
      t.modelType = i;
    if (t.modelType == i) selectedFrame();
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("%s", c[i].name.c_str());
  } else if (ImGui::Selectable(("  " + c[i].name).c_str(), t.modelType == i)) {
    t.modelType = i;
  }
  ImGui::PopID();
}

void modelPalette(GuiState& st, GuiFrame& f) {
  ToolSettings& t = f.tool;
  const KeyBindings& k = f.settings.keys;
  ImGui::Checkbox(("Scatter brush (" + k.label("toggle_scatter") + ")").c_str(), &t.scatter);
  if (t.scatter)
    ImGui::SliderFloat("Density", &t.scatterDensity, -1.0f, 3.0f,
                       t.scatterDensity < 0 ? "type default" : "%.2f /m2", ImGuiSliderFlags_AlwaysClamp);
  const Catalog& c = f.doc.catalog();
  ImGui::Text("Model (%s / %s): %s", k.label("next").c_str(), k.label("previous").c_str(),
              t.modelType < c.size() ? c[t.modelType].name.c_str() : "-");
  bool pictures = st.modelImagesOf == &f.doc && st.modelImages.size() == c.size();
  if (!pictures) st.wantModelImages = true;
  ImGui::BeginChild("models", ImVec2(0, 300), true);
  std::vector<std::string> categories;  // in the order they first appear
  for (uint32_t i = 0; i < c.size(); ++i)
    if (std::find(categories.begin(), categories.end(), c[i].category) == categories.end())
      categories.push_back(c[i].category);
  for (const std::string& category : categories) {
    ImGui::TextDisabled("%s", category.c_str());
    int column = 0;
    for (uint32_t i = 0; i < c.size(); ++i)
      if (c[i].category == category) modelChoice(st, t, c, i, pictures, column);
  }
  ImGui::EndChild();
  ImGui::TextUnformatted("Shift+click erases this model");
}

void sceneSettings(GuiFrame& f) {
  if (!ImGui::CollapsingHeader("Scene")) return;
  ImGui::BeginDisabled(f.task != nullptr);  // a save may be reading the settings
  float az = f.doc.settings().sunAzimuthDegrees, el = f.doc.settings().sunElevationDegrees;
  // Clamped also when a value is typed (Ctrl+click).
  if (ImGui::SliderFloat("Sun azimuth", &az, 0.0f, 360.0f, "%.0f deg", ImGuiSliderFlags_AlwaysClamp))
    f.doc.editSettings().sunAzimuthDegrees = az;
  if (ImGui::SliderFloat("Sun elevation", &el, 2.0f, 90.0f, "%.0f deg", ImGuiSliderFlags_AlwaysClamp))
    f.doc.editSettings().sunElevationDegrees = el;
  ImGui::EndDisabled();
  ImGui::TextDisabled("F5-F8: camera bookmarks (Ctrl+F5-F8 store)");
}

void flyHelp(const KeyBindings& k) {
  std::string fly;
  for (Move m : {Move::Forward, Move::Left, Move::Back, Move::Right, Move::Down, Move::Up})
    fly += k.label(m) + " ";
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyle().Colors[ImGuiCol_TextDisabled]);
  ImGui::TextWrapped(
      "%sfly, %s faster, right drag look; middle or Alt+left drag orbits the point; scroll: "
      "radius, Ctrl+scroll: strength, %s: frame",
      fly.c_str(), k.label(Move::Faster).c_str(), k.label("frame").c_str());
  ImGui::PopStyleColor();
}

void toolPanel(GuiState& st, GuiFrame& f) {
  ToolSettings& t = f.tool;
  ImGui::SetNextWindowPos(ImVec2(8, 28), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(300, std::min(560.0f, ImGui::GetIO().DisplaySize.y - 70.0f)),
                           ImGuiCond_FirstUseEver);
  ImGui::Begin("Tools");
  modeButtons(t, f.settings.keys);
  ImGui::Separator();
  brushControls(t);
  if (t.mode == Mode::Paint) materialPalette(st, t);
  if (t.mode == Mode::Place) modelPalette(st, f);
  if (t.mode == Mode::Erase) ImGui::TextUnformatted("Click to erase models in the brush");
  sceneSettings(f);
  ImGui::Separator();
  flyHelp(f.settings.keys);
  ImGui::End();
}

void historyPanel(GuiFrame& f) {
  const UndoStack& u = f.doc.undoStack();
  ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x - 228, 28), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSize(ImVec2(220, 240), ImGuiCond_FirstUseEver);
  ImGui::Begin("History");
  for (size_t i = 0; i < u.size(); ++i) {
    bool done = i < u.undoCount();
    ImGui::TextColored(done ? ImVec4(1, 1, 1, 1) : ImVec4(0.5f, 0.5f, 0.5f, 1), "%s %s",
                       i + 1 == u.undoCount() ? ">" : " ", u.label(i).c_str());
  }
  if (u.size() == 0) ImGui::TextDisabled("nothing to undo");
  ImGui::End();
}

void statusBar(GuiFrame& f) {
  ImVec2 size = ImGui::GetIO().DisplaySize;
  float h = ImGui::GetFrameHeight() + 8;
  ImGui::SetNextWindowPos(ImVec2(0, size.y - h));
  ImGui::SetNextWindowSize(ImVec2(size.x, h));
  ImGui::Begin("status", nullptr,
               ImGuiWindowFlags_NoDecoration | ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings);
  std::string where = f.hover ? "(" + std::to_string(int(std::lround(f.hover->position.x))) + ", " +
                                    std::to_string(int(std::lround(f.hover->position.y))) + ", " +
                                    std::to_string(int(std::lround(f.hover->position.z))) + ")"
                              : "-";
  if (f.hover && f.hover->level > 0) where += " level " + std::to_string(f.hover->level);
  std::string file = f.doc.path().empty() ? "untitled" : fs::path(f.doc.path()).filename().string();
  // A streamed world says how much of the view is still being made.
  std::string streaming;
  if (const StreamedTerrain* t = f.doc.streamedTerrain())
    streaming = t->pending() ? " | streaming " + std::to_string(t->pending()) + " nodes" : " | streamed";
  ImGui::Text("%s%s | %s | %.1f ms | %zu tris, %zu chunks%s | %zu models | edit %.1f ms | cursor %s | %s",
              file.c_str(), f.doc.modified() ? "*" : "", modeName(f.tool.mode), f.frameMs,
              f.stats.trianglesDrawn + f.stats.modelTriangles, f.stats.chunksDrawn, streaming.c_str(),
              f.doc.instances().size(), f.doc.lastEditMilliseconds(), where.c_str(), f.status.c_str());
  ImGui::End();
}

// The two forms of placed models in a glTF export, named by the programs that read each.
void exportFormChoice(FileTasks& files) {
  ImGui::TextUnformatted("Placed models, for the program that will read the file:");
  if (ImGui::RadioButton("instanced: three.js, Blender 4, Unity glTFast", files.exportInstanced))
    files.exportInstanced = true;
  if (ImGui::RadioButton("one node per model: Godot, Blender 3", !files.exportInstanced))
    files.exportInstanced = false;
}

// A small ImGui file browser: folders to walk, files to pick, a name to type.
void fileDialog(GuiState& st, GuiFrame& f) {
  using D = GuiState::FileDialog;
  if (st.fileDialog == D::None) return;
  const char* titles[] = {"",
                          "Open scene",
                          "Save scene as",
                          "Export glTF",
                          "Import heightmap",
                          "Import model (glTF, GLB, OBJ, FBX) from the scene's folder"};
  const char* title = titles[int(st.fileDialog)];
  if (st.dialogFolder.empty()) st.dialogFolder = fs::current_path().string();
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  // The export dialog is taller by its choice of model form.
  ImGui::SetNextWindowSize(ImVec2(520, st.fileDialog == D::ExportGltf ? 430.0f : 380.0f),
                           ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr)) return;
  ImGui::TextWrapped("%s", st.dialogFolder.c_str());
  ImGui::BeginChild("files", ImVec2(0, 250), true);
  std::error_code ec;
  if (ImGui::Selectable("..")) st.dialogFolder = fs::path(st.dialogFolder).parent_path().string();
  std::vector<fs::directory_entry> entries;
  for (auto it = fs::directory_iterator(st.dialogFolder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec))
    entries.push_back(*it);
  std::sort(entries.begin(), entries.end(),
            [](auto& x, auto& y) { return x.path().filename() < y.path().filename(); });
  for (const auto& e : entries) {
    std::string name = e.path().filename().string();
    if (!name.empty() && name[0] == '.') continue;
    if (e.is_directory(ec)) {
      if (ImGui::Selectable((name + "/").c_str())) st.dialogFolder = e.path().string();
    } else if (ImGui::Selectable(name.c_str(), st.dialogName == name)) {
      st.dialogName = name;
    }
  }
  ImGui::EndChild();
  char buf[512];
  std::snprintf(buf, sizeof buf, "%s", st.dialogName.c_str());
  if (ImGui::InputText("File", buf, sizeof buf)) st.dialogName = buf;
  if (st.fileDialog == D::ExportGltf) exportFormChoice(f.editor.files());
  // Enter (also while typing the name) is OK, Escape cancels.
  bool go = ImGui::Button("OK") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false);
  ImGui::SameLine();
  bool cancel = ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
  if (go && !st.dialogName.empty()) {
    std::string path = (fs::path(st.dialogFolder) / st.dialogName).string();
    switch (st.fileDialog) {
      case D::Open:
        st.pendingOpen = path;
        break;
      case D::SaveAs:
      case D::ExportGltf: {
        if (fs::exists(path, ec)) {  // asks first
          st.confirmReplace = path;
          st.replaceIsExport = st.fileDialog == D::ExportGltf;
        } else {
          saveOrExport(f, path, st.fileDialog == D::ExportGltf);
        }
        break;
      }
      case D::ImportHeightmap:
        f.editor.files().importHeightmap(path);
        break;
      case D::ImportModel:
        f.editor.files().importModel(path);
        break;
      case D::None:
        break;
    }
  }
  if (go || cancel) {
    st.fileDialog = D::None;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

// The scene the user chose to open, or the new one set up in its dialog.
void openPending(GuiState& st, GuiFrame& f) {
  if (!st.pendingOpen.empty())
    f.editor.files().open(st.pendingOpen);
  else
    f.editor.files().newScene(kPresets[st.newPreset], {st.newSize[0], st.newSize[1], st.newSize[2]},
                              uint32_t(std::max(st.newSeed, 0)));
}

// Opening or creating a scene over unsaved changes asks first.
void confirmDiscard(GuiState& st, GuiFrame& f) {
  if (st.pendingOpen.empty() && !st.pendingNew) return;
  if (!f.doc.modified()) {
    openPending(st, f);
    st.pendingOpen.clear(), st.pendingNew = false;
    return;
  }
  if (!ImGui::IsPopupOpen("Discard changes?")) ImGui::OpenPopup("Discard changes?");
  if (!ImGui::BeginPopupModal("Discard changes?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("The scene has unsaved changes. Discard them?");
  bool discard = ImGui::Button("Discard");
  ImGui::SameLine();
  bool cancel = ImGui::Button("Cancel");
  if (discard) openPending(st, f);
  if (discard || cancel) {
    st.pendingOpen.clear(), st.pendingNew = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void newSceneDialog(GuiState& st) {
  if (!st.openNewScene) return;
  if (!ImGui::IsPopupOpen("New scene")) ImGui::OpenPopup("New scene");
  if (!ImGui::BeginPopupModal("New scene", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Combo("Preset", &st.newPreset, kPresets, 4);
  ImGui::InputInt3("Size (voxels, x32)", st.newSize);
  ImGui::InputInt("Seed", &st.newSeed);
  bool go = ImGui::Button("Create");
  ImGui::SameLine();
  bool cancel = ImGui::Button("Cancel");
  if (go) st.pendingNew = true;
  if (go || cancel) {
    st.openNewScene = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void confirmQuit(GuiState& st, GuiFrame& f, const GuiActions& a) {
  if (!st.confirmQuit) return;
  if (!ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
  if (!ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("Save the changes to %s before quitting?",
              f.doc.path().empty() ? "the new scene" : f.doc.path().c_str());
  // Enter saves, Escape cancels.
  bool save = ImGui::Button("Save") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Enter), false),
       discard = false, cancel = false;
  ImGui::SameLine();
  discard = ImGui::Button("Don't save");
  ImGui::SameLine();
  cancel = ImGui::Button("Cancel") || ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape), false);
  if (save) a.saveAndQuit();
  if (discard) a.discardAndQuit();
  if (save || discard || cancel) {
    st.confirmQuit = false;
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

// A long operation: its stage and progress, over a window that keeps drawing.
void progressDialog(GuiFrame& f) {
  if (!f.task) {
    if (ImGui::IsPopupOpen("Working")) {
      if (ImGui::BeginPopupModal("Working", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
        ImGui::CloseCurrentPopup();
        ImGui::EndPopup();
      }
    }
    return;
  }
  if (!ImGui::IsPopupOpen("Working")) ImGui::OpenPopup("Working");
  ImVec2 size = ImGui::GetIO().DisplaySize;
  ImGui::SetNextWindowPos(ImVec2(size.x * 0.5f, size.y * 0.5f), ImGuiCond_Always, ImVec2(0.5f, 0.5f));
  if (!ImGui::BeginPopupModal("Working", nullptr,
                              ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove))
    return;
  ImGui::TextUnformatted(f.task->title().c_str());
  std::string stage = f.task->progress().stage();
  float fr = f.task->progress().fraction();
  char overlay[96];
  std::snprintf(overlay, sizeof overlay, "%s %.0f%%", stage.empty() ? "Starting" : stage.c_str(),
                100.0f * fr);
  ImGui::ProgressBar(fr, ImVec2(360, 0), overlay);
  ImGui::TextDisabled("%.1f s", f.task->seconds());
  if (f.task->cancellable()) {
    ImGui::SameLine(ImGui::GetWindowWidth() - 80);
    bool asked = f.task->progress().cancelled();
    ImGui::BeginDisabled(asked);
    if (ImGui::Button(asked ? "Stopping" : "Cancel")) f.editor.tasks().cancel();
    ImGui::EndDisabled();
  }
  ImGui::EndPopup();
}

}  // namespace

void saveOrExport(GuiFrame& f, const std::string& path, bool isExport) {
  if (isExport)
    f.editor.files().exportGltf(path);
  else
    f.editor.files().saveAs(path);
}

void drawGui(GuiState& st, GuiFrame& f, const GuiActions& a) {
  if (st.openSaveAs) {
    st.fileDialog = GuiState::FileDialog::SaveAs;
    st.openSaveAs = false;
  }
  menuBar(st, f);
  toolPanel(st, f);
  historyPanel(f);
  statusBar(f);
  fileDialog(st, f);
  newSceneDialog(st);
  confirmDiscard(st, f);
  confirmQuit(st, f, a);
  confirmReplace(st, f);
  offerRecovery(st, f);
  progressDialog(f);
}

}  // namespace oe::editor
