#pragma once
// Camera bookmarks kept in the scene: slot 0..3 is named F5..F8 after its default key. Storing
// one changes the scene (it is saved with it); going to one only moves the camera.
#include <string>

#include "core/pick/Camera.h"
#include "editor/Document.h"

namespace oe::editor {

inline constexpr int kBookmarkSlots = 4;
std::string bookmarkName(int slot);  // "F5" for slot 0
// Returns the status line to show.
std::string storeBookmark(Document& doc, const Camera& camera, int slot);
// Returns "" when the camera moved, else why not (no such bookmark yet).
std::string goToBookmark(const Document& doc, Camera& camera, int slot);

}  // namespace oe::editor
