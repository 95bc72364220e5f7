#pragma once
// The native scene file (.oescene): one SQLite database. Specified in docs/formats/oescene.md.
// Saving can write only the chunks changed since the scene was loaded from or last saved to the
// same file, in one transaction, so an interrupted save leaves the previous scene intact.
#include <string>

#include "core/io/VoxelFile.h"
#include "core/util/Progress.h"

namespace oe {

inline constexpr int kSceneFormatVersion = 1;
inline constexpr int32_t kSceneApplicationId = 0x4F455343;  // "OESC"

enum class SaveMode {
  Full,           // a new file, written beside the target and renamed over it
  ChangedChunks,  // update the file in place: only chunks marked unsaved (the file must hold the rest)
  Copy,           // like Full, but the unsaved marks stay (autosave to a sibling file)
};

inline constexpr size_t kMaxSceneInstances = 20'000'000;

// Writes the terrain, the settings, the scene's own model types and its instances (in place: only
// the chunks and instances marked unsaved). On success (except for a Copy) clears the unsaved
// marks. chunksWritten (optional) counts chunk rows written or deleted.
Status saveScene(const std::string& path, Scene& scene, SaveMode mode, Progress* progress = nullptr,
                 size_t* chunksWritten = nullptr);
// The world comes back with no unsaved chunks. Nothing from the file is trusted.
Result<Scene> loadScene(const std::string& path, Progress* progress = nullptr);

// Either format, told apart by the file's first bytes (SQLite or .oevox).
Result<Scene> loadAnyScene(const std::string& path, Progress* progress = nullptr);
// .oevox paths get the terrain-only format; everything else the native one.
// Refuses to save placed models or user model types to .oevox (it holds terrain only).
Status saveAnyScene(const std::string& path, Scene& scene, SaveMode mode, Progress* progress = nullptr);

}  // namespace oe
