#include "core/io/SceneGenerator.h"

namespace oe {

std::unique_ptr<Generator> sceneGenerator(const SceneSettings& settings, const Box& bounds,
                                          std::string* error) {
  if (settings.generator != "heightmap")
    return makeGenerator(settings.generator, settings.seed, bounds, error, settings.generatorVersion);
  if (!settings.heightmap) {
    if (error) *error = "the scene's heightmap is missing";
    return nullptr;
  }
  // The heightmap's terrain is the same in every version: it takes the file's.
  auto g = makeHeightmapGenerator(*settings.heightmap, bounds);
  g->setOrigin({"heightmap", 0, settings.generatorVersion});
  return g;
}

}  // namespace oe
