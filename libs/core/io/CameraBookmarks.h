#pragma once
// Camera bookmarks as JSON text and back (the scene file's meta table, the scene JSON):
// [{"name": ..., "position": [x, y, z], "yaw": r, "pitch": r, "fov": d}]. Parsing checks every
// value and fails with a message.
#include <string>
#include <vector>

#include "core/scene/Scene.h"
#include "core/util/Result.h"

namespace oe {

std::string cameraBookmarksJson(const std::vector<CameraBookmark>& cameras);
Result<std::vector<CameraBookmark>> parseCameraBookmarks(const std::string& json);

}  // namespace oe
