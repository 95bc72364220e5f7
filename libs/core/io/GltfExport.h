#pragma once
// glTF 2.0 export of the terrain: one mesh with a primitive per chunk (positions, unit normals,
// vertex colours from each material's mean albedo), one rough, non-metallic material. Written as
// a single .glb, or as .gltf with a .bin beside it.
#include <string>

#include "core/mesh/TerrainMesh.h"
#include "core/util/Result.h"

namespace oe {

struct GltfOptions {
  bool binary = true;  // .glb; false: .gltf + .bin
  // Linear RGB mean albedo per material id (index = id); ids past the end export as mid grey.
  std::vector<glm::vec3> materialColours;
};

// path's extension is not looked at: options.binary decides. The .bin of a .gltf is named after it.
Status exportGltf(const std::string& path, const World& world, const TerrainMesh& mesh,
                  const GltfOptions& options);

}  // namespace oe
