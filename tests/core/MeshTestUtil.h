#pragma once
// Helpers for mesh tests: fill a world from an analytic signed distance, and weld chunk meshes
// into one mesh by exact vertex position (border vertices of neighbouring chunks are bit-identical).
#include <memory>
#include <string_view>

#include <cstring>
#include <functional>
#include <map>
#include <tuple>
#include <vector>
#include "core/voxel/generators/Generator.h"

#include <glm/vec3.hpp>

#include "core/mesh/TerrainMesh.h"
#include "core/voxel/World.h"

namespace oe::test {

// dist(p) in voxels, positive inside the solid.
inline void fillFromDistance(World& w, const Box& box, const std::function<float(glm::vec3)>& dist,
                             MaterialId m = 2) {
  std::vector<Voxel> v(size_t(box.volume()));
  size_t i = 0;
  for (int z = box.min.z; z < box.max.z; ++z)
    for (int y = box.min.y; y < box.max.y; ++y)
      for (int x = box.min.x; x < box.max.x; ++x) v[i++] = {quantizeDensity(dist(glm::vec3(x, y, z))), m};
  w.writeVoxels(box, v.data());
  w.compactAll();
}

struct WeldedMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
  std::vector<uint32_t> indices;
};

inline WeldedMesh weld(const TerrainMesh& tm) {
  WeldedMesh out;
  std::map<std::tuple<uint32_t, uint32_t, uint32_t>, uint32_t> index;
  auto bits = [](float f) {
    uint32_t u;
    std::memcpy(&u, &f, 4);
    return u;
  };
  for (const ChunkMesh& m : tm.meshes()) {
    std::vector<uint32_t> remap(m.vertices.size());
    for (size_t i = 0; i < m.vertices.size(); ++i) {
      const MeshVertex& v = m.vertices[i];
      auto key = std::make_tuple(bits(v.position.x), bits(v.position.y), bits(v.position.z));
      auto [it, added] = index.emplace(key, uint32_t(out.positions.size()));
      if (added) {
        out.positions.push_back(v.position);
        out.normals.push_back(v.normal);
      }
      remap[i] = it->second;
    }
    for (uint32_t idx : m.indices) out.indices.push_back(remap[idx]);
  }
  return out;
}

// Height where the surface of column (x, z) crosses, as the mesher places it (sub-voxel).
inline float surfaceY(const World& w, int x, int z) {
  for (int y = w.bounds().max.y - 1; y > w.bounds().min.y; --y)
    if (w.get({x, y, z}).solid()) {
      float a = w.get({x, y, z}).density, b = w.get({x, y + 1, z}).density;
      return float(y) + (a - 0.5f) / (a - b);
    }
  return float(w.bounds().min.y);
}

// A world of a generator preset (seeded).
inline std::unique_ptr<World> makeWorld(std::string_view preset, IVec3 size, uint32_t seed = 3) {
  Box b = presetBounds(preset, size);
  auto w = std::make_unique<World>(b);
  std::string err;
  generateWorld(*w, *makeGenerator(preset, seed, b, &err));
  return w;
}

}  // namespace oe::test
