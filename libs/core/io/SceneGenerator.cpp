#include "core/io/SceneGenerator.h"

namespace oe {

std::unique_ptr<Generator> sceneGenerator(const SceneSettings& settings, const Box& bounds,
                                          std::string* error) {
  if (settings.generator != "heightmap")
    return makeGenerator(settings.generator, settings.seed, bounds, error);
  if (!settings.heightmap) {
    if (error) *error = "the scene's heightmap is missing";
    return nullptr;
  }
  return makeHeightmapGenerator(*settings.heightmap, bounds);
}

}  // namespace oe
