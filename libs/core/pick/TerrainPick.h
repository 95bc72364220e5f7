#pragma once
// Ray-terrain intersection, exact on the meshed triangles that face the ray (the ones the renderer
// draws; back faces are culled there too): the chunks along the ray are visited in
// order with a 3D DDA over the chunk grid, chunks without triangles are skipped, and the first hit
// inside a visited chunk is the nearest.
#include <optional>

#include "core/mesh/TerrainMesh.h"
#include "core/pick/Camera.h"

namespace oe {

struct TerrainHit {
  glm::vec3 position;  // on the surface
  glm::vec3 normal;    // unit face normal, out of the solid (only front faces are hit, as drawn)
  float distance;      // along the ray
  ChunkCoord chunk;
  int level = 0;  // the level of detail whose mesh was hit (0: full detail)
};

// ray.direction must be unit length and finite. Nothing within maxDistance: std::nullopt.
std::optional<TerrainHit> pickTerrain(const World& world, const TerrainMesh& mesh, const Ray& ray,
                                      float maxDistance = 2000.0f);

}  // namespace oe
