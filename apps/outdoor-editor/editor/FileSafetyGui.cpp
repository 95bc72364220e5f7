#include "editor/FileSafetyGui.h"

#include <imgui.h>

#include <filesystem>

namespace oe::editor {
namespace {

namespace fs = std::filesystem;
constexpr const char* kAutosaveSuffix = ".autosave.oescene";

bool keyPressed(ImGuiKey key) {
  return ImGui::IsKeyPressed(ImGui::GetKeyIndex(key), false);
}

// The scene an autosave belongs to: NAME.autosave.oescene is the autosave of NAME.oescene beside
// it; the config folder's untitled one belongs to no file.
std::string sceneOfAutosave(const fs::path& autosave) {
  std::string name = autosave.filename().string();
  if (name == std::string("untitled") + kAutosaveSuffix) return "";
  return (autosave.parent_path() /
          (name.substr(0, name.size() - std::string(kAutosaveSuffix).size()) + ".oescene"))
      .string();
}

std::vector<fs::path> autosavesIn(const fs::path& folder) {
  std::vector<fs::path> out;
  std::error_code ec;
  for (auto it = fs::directory_iterator(folder, ec); !ec && it != fs::directory_iterator();
       it.increment(ec)) {
    std::string n = it->path().filename().string();
    if (n.size() > std::string(kAutosaveSuffix).size() && n.ends_with(kAutosaveSuffix))
      out.push_back(it->path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

void recoverMenu(GuiState& st, GuiFrame& f, const GuiActions& a) {
  std::vector<fs::path> found;
  if (!f.doc.path().empty()) found = autosavesIn(fs::path(f.doc.path()).parent_path());
  fs::path untitled = fs::path(Settings::path()).parent_path() / (std::string("untitled") + kAutosaveSuffix);
  std::error_code ec;
  if (fs::exists(untitled, ec)) found.push_back(untitled);
  if (!ImGui::BeginMenu("Recover", !found.empty())) return;
  for (const fs::path& p : found)
    if (ImGui::MenuItem(p.filename().string().c_str())) {
      st.recoverOffer = p.string();
      st.recoverScene = sceneOfAutosave(p);
    }
  ImGui::EndMenu();
  (void)a;
}

void offerRecovery(GuiState& st, const GuiActions& a) {
  if (st.recoverOffer.empty()) return;
  const char* title = "Recover autosave?";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s holds edits that were never saved", fs::path(st.recoverOffer).filename().string().c_str());
  ImGui::Text("(the editor closed before saving them). Recover them?");
  bool recover = ImGui::Button("Recover") || keyPressed(ImGuiKey_Enter);
  ImGui::SameLine();
  bool ignore = ImGui::Button("Ignore") || keyPressed(ImGuiKey_Escape);
  if (recover) a.recover(st.recoverOffer, st.recoverScene);
  if (recover || ignore) {
    st.recoverOffer.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

void confirmReplace(GuiState& st, const GuiActions& a) {
  if (st.confirmReplace.empty()) return;
  const char* title = "Replace file?";
  if (!ImGui::IsPopupOpen(title)) ImGui::OpenPopup(title);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return;
  ImGui::Text("%s exists. Replace it?", fs::path(st.confirmReplace).filename().string().c_str());
  bool replace = ImGui::Button("Replace") || keyPressed(ImGuiKey_Enter);
  ImGui::SameLine();
  bool cancel = ImGui::Button("Cancel") || keyPressed(ImGuiKey_Escape);
  if (replace) (st.replaceIsExport ? a.exportGltf : a.saveAs)(st.confirmReplace);
  if (replace || cancel) {
    st.confirmReplace.clear();
    ImGui::CloseCurrentPopup();
  }
  ImGui::EndPopup();
}

}  // namespace oe::editor
