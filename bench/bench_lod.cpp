// Levels of detail: how long the terrain of a view takes to make and how many triangles it has.
//  - BM_HorizonView8km: an 8192 x 512 x 8192 hills world, the camera 100 m above its ground at
//    one end; everything from a cold start (generation and meshing of every node, on all cores).
//  - BM_FlyStep8km: the same world, the camera moving 10 m per update (100 m/s at 10 updates a
//    second); the time of one update.
//  - BM_Lod512 against its peer BM_FullDetail512: a 512 x 128 x 512 world made at levels of detail
//    against generated and meshed at full detail, in the same run.
#include <cstdio>

#include <benchmark/benchmark.h>

#include "BenchUtil.h"
#include "GroundAt.h"
#include "core/mesh/LodTerrain.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/TerrainMesh.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {

struct BigWorld {
  Box bounds = presetBounds("hills", {8192, 512, 8192});
  std::unique_ptr<Generator> gen = makeGenerator("hills", 1, bounds, nullptr);
  LevelSource source{gen.get(), bounds, nullptr};
  glm::vec3 camera() const {
    int x = bounds.min.x + 200, z = 0;
    return {float(x), bench::groundAt(*gen, bounds, x, z) + 100.0f, float(z)};
  }
};

void BM_HorizonView8km(benchmark::State& state) {
  BigWorld w;
  glm::vec3 cam = w.camera();
  size_t triangles = 0, nodes = 0, chunks = 0;
  for (auto _ : state) {
    LodTerrain terrain(w.source, LodSettings{});
    terrain.update(cam);
    triangles = terrain.triangleCount();
    nodes = terrain.meshes().size();
    chunks = terrain.cachedChunkCount();
  }
  state.counters["triangles_M"] = double(triangles) / 1e6;
  state.counters["nodes"] = double(nodes);
  state.counters["level_chunks"] = double(chunks);
}
BENCHMARK(BM_HorizonView8km)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FlyStep8km(benchmark::State& state) {
  BigWorld w;
  glm::vec3 cam = w.camera();
  LodTerrain terrain(w.source, LodSettings{});
  terrain.update(cam);
  size_t remade = 0, steps = 0;
  for (auto _ : state) {
    cam.x += 10.0f;
    remade += terrain.update(cam).added.size();
    ++steps;
  }
  state.counters["nodes_remade_per_step"] = double(remade) / double(steps);
}
BENCHMARK(BM_FlyStep8km)->Iterations(60)->Unit(benchmark::kMillisecond)->UseRealTime();

Box smallBounds() {
  return presetBounds("hills", {512, 128, 512});
}

void BM_Lod512(benchmark::State& state) {
  Box b = smallBounds();
  auto gen = makeGenerator("hills", 1, b, nullptr);
  LevelSource source(gen.get(), b, nullptr);
  size_t triangles = 0;
  for (auto _ : state) {
    LodTerrain terrain(source, LodSettings{});
    terrain.update({float(b.min.x) + 40.0f, 100.0f, 0.0f});
    triangles = terrain.triangleCount();
  }
  state.counters["triangles_M"] = double(triangles) / 1e6;
}
BENCHMARK(BM_Lod512)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_FullDetail512(benchmark::State& state) {
  Box b = smallBounds();
  auto gen = makeGenerator("hills", 1, b, nullptr);
  size_t triangles = 0;
  for (auto _ : state) {
    World world(b);
    generateWorld(world, *gen);
    TerrainMesh mesh(world);
    mesh.update(world, MarchingCubes());
    triangles = mesh.triangleCount();
  }
  state.counters["triangles_M"] = double(triangles) / 1e6;
}
BENCHMARK(BM_FullDetail512)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
}  // namespace oe

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  oe::bench::RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  double lod = reporter.find("BM_Lod512"), full = reporter.find("BM_FullDetail512");
  if (lod > 0 && full > 0)
    std::printf("512 x 128 x 512 world: levels of detail %.2fx faster than full detail\n", full / lod);
  benchmark::Shutdown();
  return 0;
}
