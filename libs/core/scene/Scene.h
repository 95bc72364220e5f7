#pragma once
// A scene as a value: the terrain, the model types it may place, the placed models and its
// settings. Files are read into a Scene and written from one; a SceneSession (session/) edits one.
#include <memory>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

#include "core/scene/Catalog.h"
#include "core/scene/InstanceSet.h"
#include "core/voxel/World.h"
#include "core/voxel/generators/HeightmapGenerator.h"

namespace oe {

// A named viewpoint saved with the scene.
struct CameraBookmark {
  std::string name;
  glm::vec3 position{0.0f};
  float yaw = 0.0f, pitch = 0.0f;  // radians, as in Camera
  float fovYDegrees = 60.0f;
  friend bool operator==(const CameraBookmark&, const CameraBookmark&) = default;
};

inline constexpr size_t kMaxCameraBookmarks = 64;

struct SceneSettings {
  SceneSettings() = default;
  SceneSettings(std::string gen, uint32_t s) : generator(std::move(gen)), seed(s) {}
  std::string generator;  // how the terrain was made: preset name, at most 255 bytes
  uint32_t seed = 0;
  int generatorVersion = kGeneratorVersion;  // which version of the preset's output (Generator.h)
  float sunAzimuthDegrees = 135.0f, sunElevationDegrees = 40.0f;
  std::vector<CameraBookmark> cameras;  // at most kMaxCameraBookmarks
  // The heightmap of a world whose generator is "heightmap" (shared: it never changes).
  std::shared_ptr<const HeightSource> heightmap;
};

struct Scene {
  Scene() = default;
  Scene(std::unique_ptr<World> w, SceneSettings s) : world(std::move(w)), settings(std::move(s)) {}
  std::unique_ptr<World> world;
  SceneSettings settings;
  Catalog catalog = Catalog::builtIn();  // the built-in kit plus the scene's own model types
  InstanceSet instances;
};

}  // namespace oe
