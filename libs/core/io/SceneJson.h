#pragma once
// The scene as human-readable JSON ("outdoor-editor-scene-json", version 1): settings in plain
// fields, each non-air chunk as its uniform value or the base64 of a checked zstd frame of its
// voxels, the scene's own model types and every instance (rotation as an exact quaternion).
// Round trips bit-exactly with the scene file. Nothing read is trusted.
#include <string>

#include "core/io/SceneFile.h"

namespace oe {

inline constexpr int kSceneJsonVersion = 1;

std::string sceneToJson(const Scene& scene);
Result<Scene> sceneFromJson(const std::string& text);

Status exportSceneJson(const std::string& path, const Scene& scene);
Result<Scene> importSceneJson(const std::string& path);

}  // namespace oe
