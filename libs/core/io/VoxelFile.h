#pragma once
// The provisional scene file (.oevox): a world's voxels plus how it was generated. Specified in
// docs/formats/oevox.md. Nothing read from a file is trusted: every field is checked.
#include <memory>
#include <string>
#include <vector>

#include "core/scene/Catalog.h"
#include "core/scene/InstanceSet.h"
#include "core/util/Result.h"
#include "core/voxel/World.h"

namespace oe {

inline constexpr uint32_t kVoxelFileVersion = 1;

struct VoxelFileMeta {
  std::string generator;  // preset name, at most 255 bytes
  uint32_t seed = 0;
};

struct VoxelFileContents {
  VoxelFileContents() = default;
  VoxelFileContents(std::unique_ptr<World> w, VoxelFileMeta m) : world(std::move(w)), meta(std::move(m)) {}
  std::unique_ptr<World> world;
  VoxelFileMeta meta;
  // Only the native scene file holds these; other formats give the built-in kit and no instances.
  Catalog catalog = Catalog::builtIn();
  InstanceSet instances;
};

// Serializes to bytes / parses bytes. decode fails with a message on any malformed input.
std::vector<uint8_t> encodeVoxelFile(const World& world, const VoxelFileMeta& meta);
Result<VoxelFileContents> decodeVoxelFile(const uint8_t* data, size_t size);

// Writes atomically: a temporary file beside path is written, flushed and renamed over path, so
// path holds either the old or the new scene, never a partial one.
Status saveVoxelFile(const std::string& path, const World& world, const VoxelFileMeta& meta);
Result<VoxelFileContents> loadVoxelFile(const std::string& path);

}  // namespace oe
