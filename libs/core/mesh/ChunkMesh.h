#pragma once
// The indexed triangle mesh of one chunk, in world coordinates.
#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/voxel/Voxel.h"

namespace oe {

struct MeshVertex {
  glm::vec3 position;   // world space, voxels
  glm::vec3 normal;     // unit, pointing out of the solid
  MaterialId material;  // material id of the solid side of the crossed edge
  // Share of the ambient light that reaches the vertex, 0..255 (AmbientOcclusion). With material,
  // the low 16 bits of one 32-bit word that the shaders read.
  uint8_t ambient = 255;
  uint16_t unused = 0;
};
static_assert(sizeof(MeshVertex) == 28);
// The shaders read material and ambient as the low two bytes of one 32-bit word.
static_assert(offsetof(MeshVertex, ambient) == offsetof(MeshVertex, material) + 1);
static_assert(offsetof(MeshVertex, material) % 4 == 0);

struct ChunkMesh {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;  // three per triangle, counter-clockwise seen from outside

  // Empties the mesh and keeps its capacity, so remeshing allocates nothing in steady state.
  void clear() {
    vertices.clear();
    indices.clear();
  }
  bool empty() const { return indices.empty(); }
  size_t triangleCount() const { return indices.size() / 3; }
};

}  // namespace oe
