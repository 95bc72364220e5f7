#pragma once
// The native scene file (.oescene): one SQLite database. Specified in docs/formats/oescene.md.
// A world made by a preset is stored as that preset, its seed and the chunks edited since; the
// rest is generated again on load. Saving can write only the chunks changed since the scene was
// loaded from or last saved to the same file, in one transaction, so an interrupted save leaves
// the previous scene intact. Every row of every table is checked on load (format 2: checksums).
#include <string>

#include "core/io/VoxelFile.h"
#include "core/util/Progress.h"

namespace oe {

inline constexpr int kSceneFormatVersion = 2;               // 1 is still read (docs/formats/oescene.md)
inline constexpr int32_t kSceneApplicationId = 0x4F455343;  // "OESC"

enum class SaveMode {
  Full,           // a new file, written beside the target and renamed over it
  ChangedChunks,  // update the file in place: only chunks marked unsaved (the file must hold the rest);
                  // a file of an older format is written whole instead
  Copy,           // like Full, but the unsaved marks stay (autosave to a sibling file)
};

inline constexpr size_t kMaxSceneInstances = 20'000'000;

// Writes the terrain, the settings, the scene's own model types and its instances (in place: only
// the chunks and instances marked unsaved). On success (except for a Copy) clears the unsaved
// marks. chunksWritten (optional) counts chunk rows written or deleted.
Status saveScene(const std::string& path, Scene& scene, SaveMode mode, Progress* progress = nullptr,
                 size_t* chunksWritten = nullptr);
// A scene of the preset settings.generator over bounds, none of it edited, written at once: no
// voxel is generated (that happens when it is opened).
Status writeNewScene(const std::string& path, const SceneSettings& settings, const Box& bounds);

// How a save would store the world: chunks as rows, and chunks left to the preset to generate.
struct StoredChunks {
  size_t stored = 0, generated = 0;
};
StoredChunks storedChunks(const Scene& scene);

// How much of the world a load makes. Whole: every chunk, the stored ones read and the others
// generated (worlds up to kMaxWholeWorldVoxels). EditedOnly: the stored chunks only, the others
// left air and unedited, for a reader that takes the rest from the generator itself (levels of
// detail, LevelSource); any size of world. Saving such a scene writes what it read.
enum class WorldLoad { Whole, EditedOnly };

// The world comes back with no unsaved chunks. Nothing from the file is trusted.
Result<Scene> loadScene(const std::string& path, Progress* progress = nullptr,
                        WorldLoad load = WorldLoad::Whole);

// Either format, told apart by the file's first bytes (SQLite or .oevox; a .oevox holds every
// voxel, so it always loads whole).
Result<Scene> loadAnyScene(const std::string& path, Progress* progress = nullptr,
                           WorldLoad load = WorldLoad::Whole);
// A scene as an editing session holds it: whole, or (a world too large to generate whole) its
// stored chunks only, the rest left to its generator (*streamed tells which; may be null).
Result<Scene> loadSceneAsEdited(const std::string& path, Progress* progress = nullptr,
                                bool* streamed = nullptr);
// .oevox paths get the terrain-only format; everything else the native one.
// Refuses to save placed models or user model types to .oevox (it holds terrain only).
Status saveAnyScene(const std::string& path, Scene& scene, SaveMode mode, Progress* progress = nullptr);

}  // namespace oe
