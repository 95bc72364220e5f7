// Marching Cubes throughput over a 256^3 terrain field with caves ("hills" preset), in million cells
// per second, one thread and all threads, mesh buffers reused. When VTK 9 is installed, the same
// field (same int8 samples) is meshed by vtkFlyingEdges3D with normals on, and the ratio printed.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <vector>

#include <tbb/global_control.h>

#include "BenchUtil.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/TerrainMesh.h"
#include "core/voxel/generators/Generator.h"

#ifdef OE_HAVE_VTK
#include "VtkFlyingEdgesPeer.h"
#endif

namespace {

constexpr int kEdge = 256;

oe::World& field() {
  static std::unique_ptr<oe::World> world = [] {
    oe::Box b = oe::presetBounds("hills", oe::IVec3(kEdge));
    auto w = std::make_unique<oe::World>(b);
    std::string err;
    // Version 1 of the hills: caves through the whole field, as every figure of it so far.
    oe::generateWorld(*w, *oe::makeGenerator("hills", 1, b, &err, 1));
    return w;
  }();
  return *world;
}

// Every chunk's solid counts forgotten, as after loading a world or editing all of it: meshing
// with ambient occlusion counts them again (generating a chunk counts them with it).
void forgetSolidCounts(oe::World& w) {
  for (size_t i = 0; i < w.chunkCount(); ++i) w.chunk(w.chunkAt(i))->dropSolidCounts();
}

// Args: threads; ambient occlusion (0: none; 1: with it, the solid counts as the generator left
// them; 2: with it, the solid counts made anew each time).
void BM_MarchingCubes(benchmark::State& state) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, size_t(state.range(0)));
  oe::World& w = field();
  oe::TerrainMesh mesh(w);
  bool occlusion = state.range(1) != 0, recount = state.range(1) == 2;
  oe::MarchingCubes mc(occlusion);
  w.markAllDirty();
  mesh.update(w, mc);  // warm up: buffers reach their steady size
  for (auto _ : state) {
    if (recount) {
      state.PauseTiming();
      forgetSolidCounts(w);
      state.ResumeTiming();
    }
    w.markAllDirty();
    mesh.update(w, mc);
    benchmark::DoNotOptimize(mesh.meshes().data());
  }
  double cells = double(kEdge) * kEdge * kEdge;
  state.counters["Mcells/s"] =
      benchmark::Counter(cells * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles"] = double(mesh.triangleCount());
}
BENCHMARK(BM_MarchingCubes)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

#ifdef OE_HAVE_VTK
void BM_VtkFlyingEdges3D(benchmark::State& state) {
  oe::bench::VtkFlyingEdgesPeer::setThreads(int(state.range(0)));
  bool asFloat = state.range(1) != 0;
  oe::World& w = field();
  std::vector<int8_t> samples(size_t(w.bounds().volume()));
  w.readDensities(w.bounds(), samples.data());
  // int8 samples: > 0 is solid in our mesher; 0.5 classifies every sample the same way.
  oe::bench::VtkFlyingEdgesPeer fe(samples.data(), kEdge, kEdge, kEdge, 0.5, asFloat);
  fe.run();  // warm up
  for (auto _ : state) fe.run();
  double cells = double(kEdge - 1) * (kEdge - 1) * (kEdge - 1);
  state.counters["Mcells/s"] =
      benchmark::Counter(cells * 1e-6, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles"] = double(fe.triangles());
}
// Args: threads, float32 copy of the samples (1) or the same int8 samples (0).
BENCHMARK(BM_VtkFlyingEdges3D)
    ->Args({1, 0})
    ->Args({2, 0})
    ->Args({1, 1})
    ->Args({2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

// The ratio again, one thread, measured in rounds that alternate ours and VTK's (each the best of
// five meshings): the VM's speed changes between runs and within one, and the benchmarks above
// run one after the other. Prints each round's ratio and their median. VTK makes the surface
// alone, so it is compared with ours without ambient occlusion; the occlusion's cost is the
// ratio of ours with it to ours without, in the same rounds: with the solid counts as the
// generator left them, and made anew (forgotten before each meshing).
void alternatingRatio(int rounds) {
  tbb::global_control threads(tbb::global_control::max_allowed_parallelism, 1);
  oe::bench::VtkFlyingEdgesPeer::setThreads(1);
  oe::World& w = field();
  oe::TerrainMesh mesh(w);
  oe::MarchingCubes mc(false), withOcclusion;
  std::vector<int8_t> samples(size_t(w.bounds().volume()));
  w.readDensities(w.bounds(), samples.data());
  oe::bench::VtkFlyingEdgesPeer asInt8(samples.data(), kEdge, kEdge, kEdge, 0.5, false);
  oe::bench::VtkFlyingEdgesPeer asFloat(samples.data(), kEdge, kEdge, kEdge, 0.5, true);
  auto best = [](auto&& run) {
    double ms = 1e30;
    for (int i = 0; i < 5; ++i) {
      auto t0 = std::chrono::steady_clock::now();
      run();
      ms = std::min(ms,
                    std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    }
    return ms;
  };
  auto ours = [&] {
    w.markAllDirty();
    mesh.update(w, mc);
  };
  auto oursOccluded = [&] {
    w.markAllDirty();
    mesh.update(w, withOcclusion);
  };
  auto oursRecounted = [&] {
    forgetSolidCounts(w);
    w.markAllDirty();
    mesh.update(w, withOcclusion);
  };
  ours(), oursRecounted(), asInt8.run(), asFloat.run();  // warm up
  std::vector<double> ratios, costs, recounts;
  for (int r = 0; r < rounds; ++r) {
    double o = best(ours), oo = best(oursOccluded), orc = best(oursRecounted),
           vi = best([&] { asInt8.run(); }), vf = best([&] { asFloat.run(); });
    ratios.push_back(std::min(vi, vf) / o);
    costs.push_back(oo / o);
    recounts.push_back(orc / o);
    std::printf(
        "round %d: ours %.1f ms (with ambient occlusion %.1f ms: %.3fx; counting anew %.1f ms: %.3fx), "
        "vtkFlyingEdges3D int8 %.1f ms, float %.1f ms: %.2fx\n",
        r + 1, o, oo, costs.back(), orc, recounts.back(), vi, vf, ratios.back());
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  double m = median(ratios);
  std::printf("ratio 1 thread, alternating, median of %d rounds: %.2fx (bar: >= 3.00x) -> %s\n", rounds, m,
              m >= 3.0 ? "PASS" : "FAIL");
  std::printf("ambient occlusion, with / without, median of %d rounds: %.3fx (counting anew: %.3fx)\n",
              rounds, median(costs), median(recounts));
  forgetSolidCounts(w);  // as the field was before
  w.markAllDirty();
  mesh.update(w, withOcclusion);
}
#endif

}  // namespace

int main(int argc, char** argv) {
  // VTK allocates its output arrays on every update. Keep freed memory in the process so those
  // allocations reuse warm pages instead of measuring page faults (about 12 us per 4 KiB here):
  // this gives the peer its best case.
  mallopt(M_MMAP_THRESHOLD, 1 << 30);
  mallopt(M_TRIM_THRESHOLD, 1 << 30);
  benchmark::Initialize(&argc, argv);
  oe::bench::RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  for (int t : {1, 2}) {
    double ours = reporter.find("BM_MarchingCubes/" + std::to_string(t) + "/0");
    double vtk = reporter.find("BM_VtkFlyingEdges3D/" + std::to_string(t) + "/0");
    double vtkFloat = reporter.find("BM_VtkFlyingEdges3D/" + std::to_string(t) + "/1");
    if (vtkFloat > 0 && vtkFloat < vtk) vtk = vtkFloat;  // compare with VTK's faster input type
    if (ours > 0 && vtk > 0)
      std::printf("ratio %d thread(s): vtkFlyingEdges3D time / ours = %.2fx (bar: >= 3.00x) -> %s\n", t,
                  vtk / ours, vtk / ours >= 3.0 ? "PASS" : "FAIL");
    else if (ours > 0)
      std::printf("ratio %d thread(s): VTK not available, no peer ratio\n", t);
  }
#ifdef OE_HAVE_VTK
  alternatingRatio(7);
#endif
  benchmark::Shutdown();
  return 0;
}
