#pragma once
// The generator of a scene's unedited chunks: its preset, or the heightmap it was imported from.
#include <memory>
#include <string>

#include "core/scene/Scene.h"
#include "core/voxel/generators/Generator.h"

namespace oe {

// nullptr (and *error) when the scene has none that can make its chunks again. The generator of a
// heightmap refers to settings.heightmap, which must outlive it.
std::unique_ptr<Generator> sceneGenerator(const SceneSettings& settings, const Box& bounds,
                                          std::string* error);

}  // namespace oe
