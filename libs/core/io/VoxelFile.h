#pragma once
// The terrain-only scene file (.oevox): a world's voxels plus how it was generated, in one small
// zstd file with no SQLite, for scripts and exchange. Specified in docs/formats/oevox.md. Only the
// terrain and the generator survive: saving refuses a scene with placed or user models, and a
// loaded one has the built-in kit, no instances and default sun and bookmarks. Nothing read from
// a file is trusted: every field is checked.
#include <memory>

#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "core/scene/Scene.h"
#include "core/util/Result.h"
#include "core/voxel/World.h"

namespace oe {

inline constexpr uint32_t kVoxelFileVersion = 1;

// Serializes to bytes / parses bytes. decode fails with a message on any malformed input.
std::vector<uint8_t> encodeVoxelFile(const Scene& scene);
Result<Scene> decodeVoxelFile(const uint8_t* data, size_t size);
// Why a scene cannot be saved as .oevox (empty: it can).
std::string whyNotVoxelFile(const Scene& scene);

// Writes atomically: a temporary file beside path is written, flushed and renamed over path, so
// path holds either the old or the new scene, never a partial one.
// Refuses (whyNotVoxelFile) a scene with models of its own.
Status saveVoxelFile(const std::string& path, const Scene& scene);
Result<Scene> loadVoxelFile(const std::string& path);

}  // namespace oe
