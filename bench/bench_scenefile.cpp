// The native scene file on a 512 x 128 x 512 default world: full save, load and file size against
// the raw voxel bytes, for the world as its preset made it (stored as the preset, generated again
// on load) and with every chunk edited (every chunk stored); an in-place save after one radius-8
// edit (bars: 1 s, 1 s, 10%, 50 ms); and `new` of a 2048 x 256 x 2048 world (bar: well under 1 s).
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

// Arg 0: the world as generated (no chunk stored); 1: every chunk edited (every chunk stored).
void markEdited(oe::World& w, bool all) {
  for (size_t i = 0; i < w.chunkCount(); ++i)
    all ? w.markEdited(w.chunkAt(i)) : w.markGenerated(w.chunkAt(i));
}

// Both worlds of markEdited, three timed runs each.
void bothWorlds(benchmark::internal::Benchmark* b) {
  b->ArgName("all_edited")->Arg(0)->Arg(1)->Iterations(3)->Unit(benchmark::kMillisecond)->UseRealTime();
}

void BM_SaveFull(benchmark::State& state) {
  BenchScene& s = scene();
  markEdited(*s.world, state.range(0) == 1);
  for (auto _ : state) {
    s.world->markAllUnsaved();
    if (!oe::saveScene(s.path, s.scene, oe::SaveMode::Full).ok()) state.SkipWithError("save failed");
  }
  double size = double(std::filesystem::file_size(s.path)), raw = 2.0 * double(s.world->bounds().volume());
  state.counters["file_MB"] = size / 1e6;
  state.counters["of_raw_%"] = 100.0 * size / raw;
}
BENCHMARK(BM_SaveFull)->Apply(bothWorlds);

// Loads what BM_SaveFull with the same argument wrote (a generated world is generated again).
void BM_Load(benchmark::State& state) {
  BenchScene& s = scene();
  markEdited(*s.world, state.range(0) == 1);
  s.world->markAllUnsaved();
  if (!oe::saveScene(s.path, s.scene, oe::SaveMode::Full).ok()) state.SkipWithError("save failed");
  for (auto _ : state) {
    auto r = oe::loadScene(s.path);
    if (!r.ok()) state.SkipWithError("load failed");
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_Load)->Apply(bothWorlds);

void BM_NewScene2km(benchmark::State& state) {
  std::string path = scene().path + "-new.oescene";
  oe::Box b = oe::presetBounds("hills", {2048, 256, 2048});
  for (auto _ : state)
    if (!oe::writeNewScene(path, {"hills", 1}, b).ok()) state.SkipWithError("new failed");
  state.counters["file_kB"] = double(std::filesystem::file_size(path)) / 1e3;
  std::filesystem::remove(path);
}
BENCHMARK(BM_NewScene2km)->Iterations(5)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_SaveAfterOneEdit(benchmark::State& state) {
  BenchScene& s = scene();
  markEdited(*s.world, false);
  s.world->markAllUnsaved();
  if (!oe::saveScene(s.path, s.scene, oe::SaveMode::Full).ok()) state.SkipWithError("save failed");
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
  double saveGen = reporter.find("BM_SaveFull/all_edited:0"),
         saveAll = reporter.find("BM_SaveFull/all_edited:1"), loadGen = reporter.find("BM_Load/all_edited:0"),
         loadAll = reporter.find("BM_Load/all_edited:1"), edit = reporter.find("BM_SaveAfterOneEdit"),
         made = reporter.find("BM_NewScene2km");
  std::printf(
      "512x128x512 as generated: save %.0f ms, load (generating) %.0f ms; every chunk edited: save %.0f ms, "
      "load %.0f ms (bars 1000); save after one radius-8 edit %.1f ms (bar 50); new 2048x256x2048 %.1f ms\n",
      saveGen * 1e3, loadGen * 1e3, saveAll * 1e3, loadAll * 1e3, edit * 1e3, made * 1e3);
  std::filesystem::remove(scene().path);
  benchmark::Shutdown();
  return 0;
}
