#pragma once
// Wavefront OBJ export of the terrain mesh (positions, normals, triangles), for any 3D viewer.
#include <string>

#include "core/mesh/TerrainMesh.h"
#include "core/util/Result.h"

namespace oe {

// Writes every chunk mesh of `mesh` to path (atomically). One object group per non-empty chunk.
Status exportObj(const std::string& path, const World& world, const TerrainMesh& mesh);

}  // namespace oe
