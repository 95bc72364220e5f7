#include "editor/CameraBookmarks.h"

#include <algorithm>

namespace oe::editor {
namespace {

auto named(const std::string& name) {
  return [name](const CameraBookmark& b) { return b.name == name; };
}

}  // namespace

std::string bookmarkName(int slot) {
  return "F" + std::to_string(5 + slot);
}

std::string storeBookmark(Document& doc, const Camera& c, int slot) {
  std::string name = bookmarkName(slot);
  auto& list = doc.editSettings().cameras;
  CameraBookmark b{name, c.position, c.yaw, c.pitch, c.fovYDegrees};
  auto at = std::find_if(list.begin(), list.end(), named(name));
  if (at != list.end())
    *at = b;
  else
    list.push_back(b);
  return "camera bookmark " + name + " stored";
}

std::string goToBookmark(const Document& doc, Camera& cam, int slot) {
  std::string name = bookmarkName(slot);
  const auto& list = doc.settings().cameras;
  auto it = std::find_if(list.begin(), list.end(), named(name));
  if (it == list.end()) return "no bookmark " + name + " (Ctrl+" + name + " stores one)";
  cam.position = it->position, cam.yaw = it->yaw, cam.pitch = it->pitch, cam.fovYDegrees = it->fovYDegrees;
  return "";
}

}  // namespace oe::editor
