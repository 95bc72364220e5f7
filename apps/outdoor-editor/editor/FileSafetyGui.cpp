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

// A modal question with two buttons; Enter takes the first, Escape the second. Returns 1 or 2 for
// the one chosen, 0 while it is still open.
int ask(const char* title, const std::string& text, const char* first, const char* second) {
  // Keys count from the frame after it opens: the Enter that confirmed the dialog before it (Save
  // As onto an existing file) must not answer this one too.
  bool opening = !ImGui::IsPopupOpen(title);
  if (opening) ImGui::OpenPopup(title);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_AlwaysAutoResize)) return 0;
  ImGui::TextUnformatted(text.c_str());
  int answer = ImGui::Button(first) || (!opening && keyPressed(ImGuiKey_Enter)) ? 1 : 0;
  ImGui::SameLine();
  if (ImGui::Button(second) || (!opening && keyPressed(ImGuiKey_Escape))) answer = 2;
  if (answer != 0) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
  return answer;
}

}  // namespace

void recoverMenu(GuiState& st, GuiFrame& f) {
  std::vector<fs::path> found;
  std::error_code ec;
  if (!f.doc.path().empty()) found = autosavesIn(fs::absolute(f.doc.path(), ec).parent_path());
  fs::path untitled = fs::path(Settings::path()).parent_path() / (std::string("untitled") + kAutosaveSuffix);
  if (fs::exists(untitled, ec)) found.push_back(untitled);
  // Recovering replaces the open scene: only once its own edits are saved (or it has none).
  if (!ImGui::BeginMenu("Recover", !found.empty() && !f.doc.modified())) return;
  for (const fs::path& p : found)
    if (ImGui::MenuItem(p.filename().string().c_str())) {
      st.recoverOffer = p.string();
      st.recoverScene = sceneOfAutosave(p);
    }
  ImGui::EndMenu();
}

void offerRecovery(GuiState& st, GuiFrame& f) {
  if (st.recoverOffer.empty()) return;
  std::string text =
      fs::path(st.recoverOffer).filename().string() +
      " holds edits that were never saved\n(the editor closed before saving them). Recover them?";
  int answer = ask("Recover autosave?", text, "Recover", "Ignore");
  if (answer == 1) f.editor.files().recover(st.recoverOffer, st.recoverScene);
  if (answer != 0) st.recoverOffer.clear();
}

void confirmReplace(GuiState& st, GuiFrame& f) {
  if (st.confirmReplace.empty()) return;
  int answer = ask("Replace file?", fs::path(st.confirmReplace).filename().string() + " exists. Replace it?",
                   "Replace", "Cancel");
  if (answer == 1) saveOrExport(f, st.confirmReplace, st.replaceIsExport);
  if (answer != 0) st.confirmReplace.clear();
}

}  // namespace oe::editor
