#pragma once
// The dialogs that keep a user's files safe: asking before Save As or Export replaces a file, and
// offering a newer autosave of a scene (left by a crash) when it is opened or from File > Recover.
#include "editor/EditorGui.h"

namespace oe::editor {

// The File menu's Recover submenu: every autosave in the scene's folder and the untitled one
// (greyed while the open scene has unsaved edits, which recovering would replace).
void recoverMenu(GuiState& st, GuiFrame& f);
// "A newer autosave exists": Recover (Enter) or Ignore (Escape).
void offerRecovery(GuiState& st, GuiFrame& f);
// Save As or Export onto a file that exists: Replace (Enter) or Cancel (Escape).
void confirmReplace(GuiState& st, GuiFrame& f);

}  // namespace oe::editor
