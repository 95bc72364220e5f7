// The native scene file on a 512 x 128 x 512 default world: full save, load, file size against the
// raw voxel bytes, and an in-place save after one radius-8 edit (bars: 1 s, 1 s, 10%, 50 ms).
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "BenchUtil.h"
#include "core/io/SceneFile.h"
#include "core/scene/Resnap.h"
#include "core/voxel/generators/Generator.h"

namespace {

struct BenchScene {
  oe::Scene scene;
  oe::World* world = nullptr;
  std::string path;
};

BenchScene& scene() {
  static BenchScene s = [] {
    BenchScene sc;
    oe::Box b = oe::presetBounds("default", {512, 128, 512});
    sc.scene = oe::Scene(std::make_unique<oe::World>(b), {"default", 1});
    sc.world = sc.scene.world.get();
    std::string err;
    oe::generateWorld(*sc.world, *oe::makeGenerator("default", 1, b, &err));
    sc.path = (std::filesystem::temp_directory_path() / ("oe-bench-" + std::to_string(getpid()) + ".oescene"))
                  .string();
    return sc;
  }();
  return s;
}

void BM_SaveFull(benchmark::State& state) {
  BenchScene& s = scene();
  for (auto _ : state) {
    s.world->markAllUnsaved();
    if (!oe::saveScene(s.path, s.scene, oe::SaveMode::Full).ok()) state.SkipWithError("save failed");
  }
  double size = double(std::filesystem::file_size(s.path)), raw = 2.0 * double(s.world->bounds().volume());
  state.counters["file_MB"] = size / 1e6;
  state.counters["of_raw_%"] = 100.0 * size / raw;
}
BENCHMARK(BM_SaveFull)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_Load(benchmark::State& state) {
  BenchScene& s = scene();
  for (auto _ : state) {
    auto r = oe::loadScene(s.path);
    if (!r.ok()) state.SkipWithError("load failed");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Load)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SaveAfterOneEdit(benchmark::State& state) {
  BenchScene& s = scene();
  oe::UndoStack undo;
  int i = 0;
  for (auto _ : state) {
    state.PauseTiming();
    oe::BrushStroke st = *oe::brushPreset("sphere-smooth");
    st.centre = {float(-200 + 37 * (i % 11)), 40, float(-150 + 29 * (i % 9))};
    ++i;
    (void)oe::sculptScene({*s.world, s.scene.instances, s.scene.catalog, undo}, st);
    state.ResumeTiming();
    if (!oe::saveScene(s.path, s.scene, oe::SaveMode::ChangedChunks).ok()) state.SkipWithError("save failed");
  }
}
BENCHMARK(BM_SaveAfterOneEdit)->Iterations(20)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  oe::bench::RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  double save = reporter.find("BM_SaveFull"), load = reporter.find("BM_Load"),
         edit = reporter.find("BM_SaveAfterOneEdit");
  double size = double(std::filesystem::file_size(scene().path)),
         raw = 2.0 * double(scene().world->bounds().volume());
  std::printf(
      "512x128x512: save %.0f ms (bar 1000), load %.0f ms (bar 1000), file %.1f%% of raw (bar 10%%), "
      "save after one radius-8 edit %.1f ms (bar 50)\n",
      save * 1e3, load * 1e3, 100.0 * size / raw, edit * 1e3);
  std::filesystem::remove(scene().path);
  benchmark::Shutdown();
  return 0;
}
