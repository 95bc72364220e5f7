#pragma once
// Where the ground is, read from the voxel densities (not the meshes, so it works before remeshing
// and headless): the surface of the trilinear density field at the mesher's iso level, within a
// fraction of a voxel of the Marching Cubes surface.
#include <optional>

#include <glm/vec3.hpp>

#include "core/voxel/World.h"

namespace oe {

struct GroundHit {
  glm::vec3 point;
  glm::vec3 normal;     // unit, pointing out of the solid
  MaterialId material;  // of the solid voxel under the point
};

// The ground surface (solid below, air above) in the vertical line through (x, z) whose height is
// nearest to nearY, searched within [yMin, yMax]. nullopt if there is none (or arguments are NaN).
std::optional<GroundHit> probeGround(const World& world, float x, float z, float nearY, float yMin,
                                     float yMax);

// The density field (density - iso, in density units; positive is solid) at a point, trilinear.
float densityField(const World& world, glm::vec3 p);

}  // namespace oe
