#pragma once
// Shared by commands: load a scene file or fail with a UserError.
#include <string>

#include <memory>

#include "commands/Command.h"
#include "core/io/SceneFile.h"
#include "core/io/SceneGenerator.h"

namespace oe::cli {

inline Scene loadSceneOrThrow(const std::string& path, WorldLoad load = WorldLoad::Whole) {
  auto r = loadAnyScene(path, nullptr, load);
  if (!r) throw UserError(r.error());
  return std::move(r.value());
}

// The generator of a scene loaded with WorldLoad::EditedOnly, for its levels of detail (with the
// world as their edits): null where the world's edited flags do not hold for it (a JSON import,
// or a world another generator made), so that every voxel comes from the world.
inline std::unique_ptr<Generator> generatorForLevels(const Scene& scene) {
  const World& world = *scene.world;
  World::Origin origin{scene.settings.generator, scene.settings.seed, scene.settings.generatorVersion};
  if (world.generatedBy().preset.empty() || !(world.generatedBy() == origin)) return nullptr;
  std::string err;
  return sceneGenerator(scene.settings, world.bounds(), &err);
}

}  // namespace oe::cli
