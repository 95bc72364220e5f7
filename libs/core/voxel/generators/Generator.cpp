#include "core/voxel/generators/Generator.h"

#include <array>

#include <tbb/parallel_for.h>

#include "core/voxel/generators/Presets.h"

namespace oe {
namespace {
constexpr std::array<std::string_view, 4> kPresets = {"default", "flat", "hills", "planet"};
}

std::span<const std::string_view> presetNames() {
  return kPresets;
}

Box presetBounds(std::string_view preset, IVec3 size) {
  // Centre on 0 while keeping the box chunk-aligned when size is a multiple of the chunk edge.
  auto half = [](int s) { return -(s / 2 / kChunkEdge) * kChunkEdge; };
  IVec3 lo(half(size.x), preset == "planet" ? half(size.y) : 0, half(size.z));
  return {lo, lo + size};
}

std::unique_ptr<Generator> makeGenerator(std::string_view preset, uint32_t seed, const Box& bounds,
                                         std::string* error, int version) {
  if (version < 1 || version > kGeneratorVersion) {
    if (error)
      *error = "terrain generator version " + std::to_string(version) +
               " is not one this program makes (1 to " + std::to_string(kGeneratorVersion) + ")";
    return nullptr;
  }
  std::unique_ptr<Generator> g;
  if (preset == "default") g = makeDefaultGenerator(seed, bounds, version);
  if (preset == "flat") g = makeFlatGenerator(seed, bounds);
  if (preset == "hills") g = makeHillsGenerator(seed, bounds, version);
  if (preset == "planet") g = makePlanetGenerator(seed, bounds);
  if (!g) {
    if (error)
      *error = "unknown preset '" + std::string(preset) + "' (choose default, flat, hills or planet)";
    return nullptr;
  }
  g->setOrigin({std::string(preset), seed, version});
  return g;
}

namespace {

// The outermost voxel layer on the minimum side of each axis stays air, so the surface closes
// there as it does beyond the maximum side.
void clearMinimumFaces(const Box& b, ChunkCoord c, Chunk& ch) {
  IVec3 o = c.origin();
  if (o.x != b.min.x && o.y != b.min.y && o.z != b.min.z) return;
  bool touched = false;
  for (int z = 0; z < kChunkEdge; ++z)
    for (int y = 0; y < kChunkEdge; ++y)
      for (int x = 0; x < kChunkEdge; ++x) {
        if (o.x + x != b.min.x && o.y + y != b.min.y && o.z + z != b.min.z) continue;
        Voxel v = ch.get(x, y, z);
        if (v.density != kDensityAir) {
          ch.set(x, y, z, {kDensityAir, v.material});
          touched = true;
        }
      }
  if (touched) ch.compact();
}

}  // namespace

void generateWorldChunk(const Box& b, const Generator& generator, ChunkCoord c, Chunk& ch) {
  generator.generateChunk(c, ch);
  clearMinimumFaces(b, c, ch);
  ch.solidCounts();  // while its voxels are in the cache: its and its neighbours' meshes read them
}

void generateWorld(World& world, const Generator& generator, Progress* progress,
                   const std::vector<uint8_t>* keep) {
  progressBegin(progress, "Generating terrain", world.chunkCount());
  tbb::parallel_for(size_t(0), world.chunkCount(), [&](size_t i) {
    if (progressCancelled(progress)) return;  // the caller drops the half-made world
    if (keep && (*keep)[i]) return progressAdvance(progress);
    ChunkCoord c = world.chunkAt(i);
    generateWorldChunk(world.bounds(), generator, c, *world.chunk(c));
    progressAdvance(progress);
  });
  for (size_t i = 0; i < world.chunkCount(); ++i)  // here, not in parallel: it may drop map entries
    if (!keep || !(*keep)[i]) world.markGenerated(world.chunkAt(i));
  world.setGeneratedBy(generator.origin());
  world.markAllDirty();
}

}  // namespace oe
