#pragma once
// The provisional scene file (.oevox): a world's voxels plus how it was generated. Specified in
// docs/formats/oevox.md. Nothing read from a file is trusted: every field is checked.
#include <memory>

#include <glm/vec3.hpp>
#include <string>
#include <vector>

#include "core/scene/Catalog.h"
#include "core/scene/InstanceSet.h"
#include "core/util/Result.h"
#include "core/voxel/World.h"

namespace oe {

inline constexpr uint32_t kVoxelFileVersion = 1;

// A named viewpoint saved with the scene.
struct CameraBookmark {
  std::string name;
  glm::vec3 position{0.0f};
  float yaw = 0.0f, pitch = 0.0f;  // radians, as in Camera
  float fovYDegrees = 60.0f;
  friend bool operator==(const CameraBookmark&, const CameraBookmark&) = default;
};

struct VoxelFileMeta {
  VoxelFileMeta() = default;
  VoxelFileMeta(std::string gen, uint32_t s) : generator(std::move(gen)), seed(s) {}
  std::string generator;  // preset name, at most 255 bytes
  uint32_t seed = 0;
  // Scene settings (the native scene file and the JSON keep them; .oevox does not).
  float sunAzimuthDegrees = 135.0f, sunElevationDegrees = 40.0f;
  std::vector<CameraBookmark> cameras;  // at most 64
};

// The settings as JSON text and back (scene file meta, scene JSON); parse fails with a message.
std::string cameraBookmarksJson(const std::vector<CameraBookmark>& cameras);
Result<std::vector<CameraBookmark>> parseCameraBookmarks(const std::string& json);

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
