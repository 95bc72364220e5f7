// Frame time of the default scene (256 x 128 x 256, with its shadow map cached and re-rendered),
// with 20,000 trees and 200,000 grass billboards on it, and chunk upload cost. Runs on whatever Vulkan device
// there is: lavapipe here, an H100 through the device tool. Prints frames per second against the bars (10 fps
// at 1280x720 on lavapipe, 240 fps at 1920x1080 on an H100).
//   bench_render [--size WxH] [--msaa N] [--cheap 0|1] [--lod DETAIL,IMPOSTOR,GRASS] [--raster
//   compute|pipeline]
//                [--scale N] [--shade resolve|pass] [--smooth 0|1] [--small PIXELS] [--big-groups N]
//                [--rows together|own] [--phases METRES,...] [--benchmark_* options]
// (defaults: RendererOptions::forDevice)
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <set>
#include <string>

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include "BenchUtil.h"
#include "GroundAt.h"
#include "core/mesh/MarchingCubes.h"
#include "core/pick/Frustum.h"
#include "core/scene/GroundProbe.h"
#include "core/scene/InstanceSet.h"
#include "core/scene/ModelLibrary.h"
#include "core/scene/Placement.h"
#include "core/util/Random.h"
#include "core/voxel/generators/Generator.h"
#include "render/Renderer.h"
#include "render/vk/OffscreenTarget.h"
#include "render/vk/VulkanContext.h"

namespace {

struct Scene {
  std::unique_ptr<oe::World> world;
  std::unique_ptr<oe::TerrainMesh> mesh;
  std::vector<oe::ChunkCoord> chunks;
  std::unique_ptr<oe::vk::VulkanContext> ctx;
  std::unique_ptr<oe::render::Renderer> renderer;
  std::unique_ptr<oe::render::OffscreenTarget> target;
  oe::render::FrameParams params;
};

VkExtent2D gSize{1280, 720};
int gMsaa = 0;              // 0: the device default
int gCheap = -1;            // < 0: the device default
float gLod[3] = {0, 0, 0};  // detail, impostor and grass distances (0: the device default)
int gRaster = -1;           // < 0: the device default; 0 graphics pipeline; 1 compute rasteriser
int gScale = 0;             // compute rasteriser samples per pixel along each axis (0: the default)
int gSmall = 0, gBigGroups = 0, gRows = 0;  // compute rasteriser tuning (0: its defaults)
const char* gPhases = nullptr;              // --phases M,M,...: the compute rasteriser's phase ends (metres)
int gSmooth = -1;  // < 0: the default; else edge smoothing at one sample a pixel off (0) or on
int gShade = -1;   // < 0: the default; 1 shading in the resolve; 0 in a pass of its own

Scene& scene() {
  static Scene s = [] {
    Scene sc;
    oe::Box b = oe::presetBounds("default", {256, 128, 256});
    sc.world = std::make_unique<oe::World>(b);
    std::string err;
    oe::generateWorld(*sc.world, *oe::makeGenerator("default", 1, b, &err));
    sc.mesh = std::make_unique<oe::TerrainMesh>(*sc.world);
    sc.chunks = sc.mesh->update(*sc.world, oe::MarchingCubes());
    auto ctx = oe::vk::VulkanContext::create({});
    if (!ctx) {
      std::fprintf(stderr, "bench_render: %s\n", ctx.error().c_str());
      std::exit(1);
    }
    sc.ctx = std::move(ctx.value());
    std::printf("device: %s, image %ux%u\n", sc.ctx->deviceName().c_str(), gSize.width, gSize.height);
    oe::render::RendererOptions o = oe::render::RendererOptions::forDevice(*sc.ctx);
    o.reuseUnchangedFrames = false;  // every frame timed is drawn
    if (gMsaa) o.msaa = VkSampleCountFlagBits(gMsaa);
    if (gCheap >= 0) o.cheapSampling = gCheap != 0;
    if (gLod[0] > 0) o.detailDistance = gLod[0];
    if (gLod[1] > 0) o.impostorDistance = gLod[1];
    if (gLod[2] > 0) o.grassDistance = gLod[2];
    bool compute = gRaster == 1 && sc.ctx->computeRasterSupported();
    o.raster = compute ? oe::render::RasterPath::Compute : oe::render::RasterPath::Pipeline;
    if (!compute && !gMsaa && sc.ctx->properties().deviceType != VK_PHYSICAL_DEVICE_TYPE_CPU)
      o.msaa = oe::render::RendererOptions{}.msaa;  // the pipeline's GPU default
    if (compute) o.msaa = VK_SAMPLE_COUNT_1_BIT;
    if (gScale > 0) o.computeScale = uint32_t(gScale);
    if (gShade >= 0) o.computeShadeInResolve = gShade == 1;
    if (gSmooth >= 0) o.computeSmoothEdges = gSmooth != 0;
    if (gPhases) {
      o.computePhaseMetres.clear();
      for (const char* q = gPhases; *q;) {
        char* end = nullptr;
        float m = std::strtof(q, &end);
        if (end == q) break;
        if (m > 0 && (o.computePhaseMetres.empty() || m > o.computePhaseMetres.back()))
          o.computePhaseMetres.push_back(m);
        q = *end == ',' ? end + 1 : end;
      }
    }
    std::printf("levels: full mesh to %.0f m, simplified to %.0f m, grass to %.0f m\n", o.detailDistance,
                o.impostorDistance, o.grassDistance);
    std::printf(
        "options: %s, %s sampling\n",
        compute ? ("compute rasteriser, " + std::to_string(o.computeScale) + "x" +
                   std::to_string(o.computeScale) + " samples a pixel, shading " +
                   (o.computeShadeInResolve ? "in the resolve, " : "in its own pass, ") +
                   (o.computeScale == 1 && o.computeSmoothEdges ? "edges smoothed, " : "") +
                   (sc.ctx->bufferInt64Atomics() ? "one depth pass (64-bit atomics)" : "depth and id passes"))
                      .c_str()
                : ("graphics pipeline, " + std::to_string(int(o.msaa)) + "x MSAA").c_str(),
        o.cheapSampling ? "cheap" : "full tri-planar");
    sc.renderer = std::make_unique<oe::render::Renderer>(*sc.ctx, o);
    if (oe::render::ComputeRaster* r = sc.renderer->computeRaster())
      r->tune(uint32_t(std::max(gSmall, 0)), uint32_t(std::max(gBigGroups, 0)), uint32_t(std::max(gRows, 0)));
    sc.target = std::make_unique<oe::render::OffscreenTarget>(*sc.ctx, gSize);
    sc.renderer->updateChunks(*sc.world, *sc.mesh, sc.chunks);
    sc.params.camera = oe::Camera::overview(b, 60.0f, float(gSize.width) / float(gSize.height));
    return sc;
  }();
  return s;
}

// Steady state: two frames in flight, shadow map cached (the sun and terrain do not change).
void BM_Frame(benchmark::State& state) {
  Scene& s = scene();
  for (int i = 0; i < 3; ++i) s.renderer->render(s.params, *s.target);  // shader compilation, shadow map
  s.renderer->waitIdle();
  for (auto _ : state) s.renderer->render(s.params, *s.target);
  s.renderer->waitIdle();
  state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles"] = double(s.renderer->lastFrame().trianglesDrawn);
}
BENCHMARK(BM_Frame)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Every frame re-renders the shadow map (the sun moves a little each frame).
void BM_FrameWithShadowUpdate(benchmark::State& state) {
  Scene& s = scene();
  oe::render::FrameParams p = s.params;
  for (auto _ : state) {
    p.sunAzimuthDegrees += 0.01f;
    s.renderer->render(p, *s.target);
  }
  s.renderer->waitIdle();
  state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_FrameWithShadowUpdate)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// Re-uploading changed chunks as after an edit: the Arg chunks nearest to a point on the meadow,
// with the camera looking at it from 40 voxels away (Arg2 = 1), or seen from the far overview
// (Arg2 = 0: they get simplified meshes too). Time per call; us/chunk per chunk.
void BM_ChunkUpload(benchmark::State& state) {
  Scene& s = scene();
  glm::vec3 target(-51.0f, 40.0f, 51.0f);
  oe::render::FrameParams p = s.params;
  if (state.range(1))
    p.camera = oe::Camera::lookAt(target + glm::vec3(0, 25, 32), target, 60.0f, 16.0f / 9.0f);
  s.renderer->render(p, *s.target);  // the renderer now knows where the camera is
  std::vector<std::pair<float, oe::ChunkCoord>> byDistance;
  for (oe::ChunkCoord c : s.chunks)
    if (!s.mesh->mesh(*s.world, c).empty())
      byDistance.push_back({glm::length(glm::vec3(c.origin()) + glm::vec3(16.0f) - target), c});
  std::sort(byDistance.begin(), byDistance.end(), [](auto& a, auto& b) { return a.first < b.first; });
  std::vector<oe::ChunkCoord> some;
  for (size_t i = 0; i < byDistance.size() && some.size() < size_t(state.range(0)); ++i)
    some.push_back(byDistance[i].second);
  for (auto _ : state) s.renderer->updateChunks(*s.world, *s.mesh, some);
  state.counters["us/chunk"] =
      benchmark::Counter(double(some.size()) * 1e-6,
                         benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  s.renderer->render(s.params, *s.target);
  s.renderer->updateChunks(*s.world, *s.mesh, s.chunks);  // restore simplified meshes everywhere
}
BENCHMARK(BM_ChunkUpload)
    ->Args({8, 1})
    ->Args({8, 0})
    ->Args({64, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

// The nature load: 20,000 trees (broadleaf, conifer, birch) and 200,000 grass billboards
// on the default scene, placed at random on the ground, seen from the overview (Arg 0) or from
// the ground inside the forest (Arg 1).
struct Nature {
  oe::Catalog catalog = oe::Catalog::builtIn();
  oe::InstanceSet instances;
  std::unique_ptr<oe::ModelLibrary> library;
};

Nature& nature() {
  static Nature n = [] {
    Nature nt;
    Scene& s = scene();
    const oe::Box& b = s.world->bounds();
    oe::Random rng(7);
    auto scatterType = [&](const char* name, size_t count) {
      uint32_t t = *nt.catalog.indexOf(name);
      size_t placed = 0;
      while (placed < count) {
        float x = rng.uniform(float(b.min.x) + 2, float(b.max.x) - 2),
              z = rng.uniform(float(b.min.z) + 2, float(b.max.z) - 2);
        auto g = oe::probeGround(*s.world, x, z, float(b.max.y), float(b.min.y), float(b.max.y));
        uint32_t seed = rng.next32();
        if (!g || g->normal.y < 0.75f) continue;
        nt.instances.add(oe::makeInstance(nt.catalog[t], t, g->point, g->normal, {0, 0, -1}, seed));
        ++placed;
      }
    };
    scatterType("broadleaf", 8000);
    scatterType("conifer", 7000);
    scatterType("birch", 5000);
    scatterType("grass", 200000);
    nt.library = std::make_unique<oe::ModelLibrary>(nt.catalog, oe::ModelLoadContext{});
    return nt;
  }();
  return n;
}

void BM_FrameNature(benchmark::State& state) {
  Scene& s = scene();
  Nature& n = nature();
  s.renderer->updateInstances(n.instances, *n.library, n.instances.takeChangedTypes());
  oe::render::FrameParams p = s.params;
  if (state.range(0) == 1) {
    const oe::Box& b = s.world->bounds();
    glm::vec3 c = 0.5f * (glm::vec3(b.min) + glm::vec3(b.max));
    auto g = oe::probeGround(*s.world, c.x - 60, c.z + 40, float(b.max.y), float(b.min.y), float(b.max.y));
    glm::vec3 eye = g->point + glm::vec3(0, 3, 0);
    p.camera = oe::Camera::lookAt(eye, eye + glm::vec3(40, -2, -60), 60.0f, 16.0f / 9.0f);
  }
  // Three frames, finished: both frame slots used, and the results of the first one read back.
  auto drawThree = [&] {
    for (int i = 0; i < 3; ++i) s.renderer->render(p, *s.target);
    s.renderer->waitIdle();
  };
  drawThree();
  for (auto _ : state) s.renderer->render(p, *s.target);
  s.renderer->waitIdle();
  const oe::render::FrameStats& st = s.renderer->lastFrame();
  state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["meshes"] = double(st.instancesDrawn);
  state.counters["impostors"] = double(st.impostorsDrawn);
  state.counters["grass"] = double(st.billboardsDrawn);
  state.counters["draws"] = double(st.modelDrawCalls);
  state.counters["model_tris"] = double(st.modelTriangles);
  state.counters["terrain_tris"] = double(st.trianglesDrawn);
  state.counters["cpu_ms"] = st.cpuMs;
  if (oe::render::ComputeRaster* r = s.renderer->computeRaster()) {
    // GPU time of the compute rasteriser's steps (ms), from frames drawn after the timed loop:
    // reading timestamps may serialise the host and the device, so the loop runs without them.
    r->timeSteps(true);
    drawThree();
    r->timeSteps(false);
    // One name a timed step: a step added to ComputeRaster without a name here does not compile.
    const std::array<const char*, oe::render::ComputeRaster::kTimedSteps> names = {
        "gpu_occluders", "gpu_depth", "gpu_depth_tiles", "gpu_id", "gpu_shade", "gpu_resolve", "gpu_copy"};
    double total = 0;
    for (int i = 0; i < oe::render::ComputeRaster::kTimedSteps; ++i) {
      state.counters[names[i]] = r->lastTimings()[size_t(i)];
      total += r->lastTimings()[size_t(i)];
    }
    state.counters["gpu_ms"] = total;
    // The work done, counted in frames of its own (counting slows them).
    r->countWork(true);
    drawThree();
    r->countWork(false);
    const oe::render::ComputeRaster::WorkCounts& w = r->lastWork();
    state.counters["work_clusters_skipped"] = double(w.clustersSkipped);
    state.counters["work_tris_set_up"] = double(w.trianglesSetUp);
    state.counters["work_tris_drawn"] = double(w.triangles);
    state.counters["work_tiles"] = double(w.tiles);
    state.counters["work_small_px"] = double(w.smallCandidates);
    state.counters["work_tile_px"] = double(w.tileCandidates);
    state.counters["work_fragments"] = double(w.fragments);
  }
}
BENCHMARK(BM_FrameNature)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// The horizon view of a large world: an 8192 x 512 x 8192 hills world drawn as levels of detail
// (LodTerrain), the camera 100 m above the ground near its west end, looking east along it to the
// far side, 8 km away. BM_HorizonCold8km times the view from nothing in a running program (one
// that has drawn a small world before): generating and meshing the nodes in the view (as
// `render --lod` does), uploading them and drawing the first frame (written to $OE_BENCH_SHOT as
// PNG when set); first_ms is the first of its iterations, the first view of the process.
// BM_HorizonFrame8km: the following frames.
struct Horizon {
  oe::Box bounds = oe::presetBounds("hills", {8192, 512, 8192});
  std::unique_ptr<oe::Generator> gen = oe::makeGenerator("hills", 1, bounds, nullptr);
  oe::LevelSource source{gen.get(), bounds, nullptr};
  std::unique_ptr<oe::render::Renderer> renderer;
  std::unique_ptr<oe::LodTerrain> terrain;
  oe::render::FrameParams params;
  glm::vec3 eye{0.0f};
};

// The levels' settings: the defaults, with --full-detail METRES level 0 out to that distance.
float gFullDetail = 0.0f;
oe::LodSettings horizonLod() {
  oe::LodSettings s;
  s.fullDetailDistance = gFullDetail;
  return s;
}

Horizon& horizon() {
  static Horizon h = [] {
    Horizon hz;
    Scene& s = scene();  // the device
    oe::render::RendererOptions o = oe::render::RendererOptions::forDevice(*s.ctx);
    o.reuseUnchangedFrames = false;
    bool compute = gRaster == 1 && s.ctx->computeRasterSupported();
    o.raster = compute ? oe::render::RasterPath::Compute : oe::render::RasterPath::Pipeline;
    if (compute) o.msaa = VK_SAMPLE_COUNT_1_BIT;
    hz.renderer = std::make_unique<oe::render::Renderer>(*s.ctx, o);
    int x = hz.bounds.min.x + 200;
    hz.eye = {float(x), oe::bench::groundAt(*hz.gen, hz.bounds, x, 0) + 100.0f, 0.0f};
    hz.params.camera = oe::Camera::lookAt(hz.eye, hz.eye + glm::vec3(1000.0f, -60.0f, 0.0f), 60.0f,
                                          float(gSize.width) / float(gSize.height));
    hz.params.camera.nearPlane = 1.0f;
    hz.params.camera.farPlane = 12000.0f;
    // A running program has drawn terrain before: one frame of a small world first (lavapipe
    // compiles its shader variants at the first draws that need them).
    oe::Box small = oe::presetBounds("hills", {256, 128, 256});
    auto smallGen = oe::makeGenerator("hills", 1, small, nullptr);
    oe::LevelSource smallSource(smallGen.get(), small, nullptr);
    {
      oe::LodTerrain warm(smallSource, horizonLod());
      hz.renderer->updateLodNodes(warm, warm.update(glm::vec3(0.0f, 100.0f, 0.0f)));
      hz.renderer->render(hz.params, *s.target);
      hz.renderer->clearChunks();
    }
    return hz;
  }();
  return h;
}

void BM_HorizonCold8km(benchmark::State& state) {
  Horizon& h = horizon();
  double meshMs = 0, uploadMs = 0, frameMs = 0, firstMs = -1;
  for (auto _ : state) {
    h.renderer->clearChunks();
    h.terrain = std::make_unique<oe::LodTerrain>(h.source, horizonLod());
    oe::Frustum view(h.params.camera.viewProjection());
    auto t0 = std::chrono::steady_clock::now();
    auto u = h.terrain->update(h.eye, [&](glm::vec3 lo, glm::vec3 hi) { return view.intersectsBox(lo, hi); });
    auto t1 = std::chrono::steady_clock::now();
    h.renderer->updateLodNodes(*h.terrain, u);
    auto t2 = std::chrono::steady_clock::now();
    h.renderer->render(h.params, *scene().target);
    h.renderer->waitIdle();
    auto t3 = std::chrono::steady_clock::now();
    meshMs += std::chrono::duration<double, std::milli>(t1 - t0).count();
    uploadMs += std::chrono::duration<double, std::milli>(t2 - t1).count();
    frameMs += std::chrono::duration<double, std::milli>(t3 - t2).count();
    if (firstMs < 0) firstMs = std::chrono::duration<double, std::milli>(t3 - t0).count();
  }
  double runs = double(state.iterations());
  state.counters["make_ms"] = meshMs / runs;
  state.counters["upload_ms"] = uploadMs / runs;
  state.counters["frame_ms"] = frameMs / runs;
  state.counters["first_ms"] = firstMs;
  if (const char* path = std::getenv("OE_BENCH_SHOT")) (void)oe::writePng(path, scene().target->readPixels());
  state.counters["triangles_M"] = double(h.renderer->lastFrame().trianglesDrawn) / 1e6;
  state.counters["meshed_M"] = double(h.terrain->triangleCount()) / 1e6;
  state.counters["nodes"] = double(h.terrain->meshes().size());
}
BENCHMARK(BM_HorizonCold8km)->Iterations(4)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_HorizonFrame8km(benchmark::State& state) {
  Horizon& h = horizon();
  if (!h.terrain) {
    h.terrain = std::make_unique<oe::LodTerrain>(h.source, horizonLod());
    h.renderer->updateLodNodes(*h.terrain, h.terrain->update(h.eye));
  }
  for (int i = 0; i < 3; ++i) h.renderer->render(h.params, *scene().target);
  h.renderer->waitIdle();
  for (auto _ : state) h.renderer->render(h.params, *scene().target);
  h.renderer->waitIdle();
  state.counters["fps"] = benchmark::Counter(1.0, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["triangles_M"] = double(h.renderer->lastFrame().trianglesDrawn) / 1e6;
}
BENCHMARK(BM_HorizonFrame8km)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

// A million models in the 8 km world: 1,000,000 trees, bushes and boulders spread over all of it
// (Arg 0), or only those of them in the horizon camera's view (Arg 1, about a sixth), drawn with
// the terrain of BM_HorizonFrame8km. A frame's work should follow what is in view: Arg 0's frame
// within a few per cent of Arg 1's. The models stand on the ground as level 5 of the field has it
// (a sample every 32 m, so some float or sink a little: this times drawing, not placing).
struct Forest8km {
  oe::Catalog catalog = oe::Catalog::builtIn();
  oe::InstanceSet all, inView;
  std::unique_ptr<oe::ModelLibrary> library;
};

// The ground's height every 32 m (level 5 of the field), bilinear between.
struct CoarseGround {
  static constexpr int kLevel = 5, kStep = 1 << kLevel;
  oe::Box bounds;
  int nx = 0, nz = 0;
  std::vector<float> h;
  CoarseGround(const oe::Generator& g, const oe::Box& b) : bounds(b) {
    nx = b.size().x / kStep, nz = b.size().z / kStep;
    h.assign(size_t(nx) * size_t(nz), float(b.min.y));
    const int span = oe::kChunkEdge * kStep;
    oe::Chunk ch;
    for (int cz = b.min.z / span; cz < b.max.z / span; ++cz)
      for (int cx = b.min.x / span; cx < b.max.x / span; ++cx)
        for (int cy = b.min.y / span; cy < (b.max.y + span - 1) / span; ++cy) {
          g.generateLevelChunk({cx, cy, cz}, kLevel, ch);
          for (int z = 0; z < oe::kChunkEdge; ++z)
            for (int x = 0; x < oe::kChunkEdge; ++x)
              for (int y = oe::kChunkEdge - 1; y >= 0; --y)
                if (ch.get(x, y, z).density > 0) {
                  float top = float((cy * oe::kChunkEdge + y) * kStep);
                  size_t i = size_t(cz * oe::kChunkEdge + z - b.min.z / kStep) * size_t(nx) +
                             size_t(cx * oe::kChunkEdge + x - b.min.x / kStep);
                  h[i] = std::max(h[i], top);
                  break;
                }
        }
  }
  float at(float x, float z) const {
    float fx = (x - float(bounds.min.x)) / kStep, fz = (z - float(bounds.min.z)) / kStep;
    int ix = std::clamp(int(fx), 0, nx - 2), iz = std::clamp(int(fz), 0, nz - 2);
    float tx = std::clamp(fx - float(ix), 0.0f, 1.0f), tz = std::clamp(fz - float(iz), 0.0f, 1.0f);
    auto H = [&](int a, int c) { return h[size_t(c) * size_t(nx) + size_t(a)]; };
    return glm::mix(glm::mix(H(ix, iz), H(ix + 1, iz), tx), glm::mix(H(ix, iz + 1), H(ix + 1, iz + 1), tx),
                    tz);
  }
};

Forest8km& forest8km() {
  static Forest8km f = [] {
    Forest8km fo;
    Horizon& h = horizon();
    CoarseGround ground(*h.gen, h.bounds);
    oe::Frustum view(h.params.camera.viewProjection());
    oe::Random rng(11);
    const std::pair<const char*, int> kinds[] = {{"conifer", 300000},
                                                 {"broadleaf", 300000},
                                                 {"birch", 200000},
                                                 {"bush", 150000},
                                                 {"rock_boulder", 50000}};
    for (auto [name, count] : kinds) {
      uint32_t t = *fo.catalog.indexOf(name);
      for (int k = 0; k < count; ++k) {
        float x = rng.uniform(float(h.bounds.min.x) + 2, float(h.bounds.max.x) - 2),
              z = rng.uniform(float(h.bounds.min.z) + 2, float(h.bounds.max.z) - 2);
        glm::vec3 p(x, ground.at(x, z), z);
        oe::Instance i = oe::makeInstance(fo.catalog[t], t, p, {0, 1, 0}, {0, 0, -1}, rng.next32());
        fo.all.add(i);
        if (view.intersectsSphere(p, 15.0f)) fo.inView.add(i);
      }
    }
    fo.library = std::make_unique<oe::ModelLibrary>(fo.catalog, oe::ModelLoadContext{});
    return fo;
  }();
  return f;
}

void BM_Instances8km(benchmark::State& state) {
  Horizon& h = horizon();
  Forest8km& f = forest8km();
  if (!h.terrain) {
    h.terrain = std::make_unique<oe::LodTerrain>(h.source, horizonLod());
    h.renderer->updateLodNodes(*h.terrain, h.terrain->update(h.eye));
  }
  oe::InstanceSet& set = state.range(0) == 0 ? f.all : f.inView;
  std::set<uint32_t> types;
  for (const oe::Instance& i : set.all()) types.insert(i.type);
  h.renderer->updateInstances(set, *f.library, types);
  for (int i = 0; i < 3; ++i) h.renderer->render(h.params, *scene().target);
  h.renderer->waitIdle();
  for (auto _ : state) h.renderer->render(h.params, *scene().target);
  h.renderer->waitIdle();
  // A frame that redraws the shadow map too (the sun moved, or the maps followed the camera).
  oe::render::FrameParams moved = h.params;
  double shadowMs = 0;
  for (int i = 0; i < 4; ++i) {
    moved.sunAzimuthDegrees += 0.5f;
    auto t0 = std::chrono::steady_clock::now();
    h.renderer->render(moved, *scene().target);
    h.renderer->waitIdle();
    shadowMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / 4;
  }
  if (const char* path = std::getenv("OE_BENCH_SHOT")) (void)oe::writePng(path, scene().target->readPixels());
  const oe::render::FrameStats& st = h.renderer->lastFrame();
  state.counters["instances"] = double(set.size());
  state.counters["meshes"] = double(st.instancesDrawn);
  state.counters["impostors"] = double(st.impostorsDrawn);
  state.counters["draws"] = double(st.modelDrawCalls);
  state.counters["cpu_ms"] = st.cpuMs;
  state.counters["shadow_frame_ms"] = shadowMs;
  h.renderer->clearInstances();
}
BENCHMARK(BM_Instances8km)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(2.0);

}  // namespace

// Takes "NAME VALUE" out of argv (leaving the rest to Google Benchmark); VALUE, or null.
static const char* takeOption(int& argc, char** argv, const char* name) {
  for (int i = 1; i + 1 < argc; ++i)
    if (std::strcmp(argv[i], name) == 0) {
      const char* value = argv[i + 1];
      for (int j = i; j + 2 <= argc; ++j) argv[j] = argv[j + 2];
      argc -= 2;
      return value;
    }
  return nullptr;
}

int main(int argc, char** argv) {
  if (const char* v = takeOption(argc, argv, "--size")) {
    unsigned w = 0, h = 0;
    if (std::sscanf(v, "%ux%u", &w, &h) == 2 && w > 0 && h > 0) gSize = {w, h};
  }
  if (const char* v = takeOption(argc, argv, "--msaa")) gMsaa = std::atoi(v);
  if (const char* v = takeOption(argc, argv, "--lod"))
    std::sscanf(v, "%f,%f,%f", &gLod[0], &gLod[1], &gLod[2]);
  if (const char* v = takeOption(argc, argv, "--raster")) gRaster = std::strcmp(v, "compute") == 0 ? 1 : 0;
  if (const char* v = takeOption(argc, argv, "--scale")) gScale = std::atoi(v);
  if (const char* v = takeOption(argc, argv, "--small")) gSmall = std::atoi(v);
  if (const char* v = takeOption(argc, argv, "--big-groups")) gBigGroups = std::atoi(v);
  if (const char* v = takeOption(argc, argv, "--rows")) gRows = std::strcmp(v, "together") == 0 ? 1 : 2;
  if (const char* v = takeOption(argc, argv, "--smooth")) gSmooth = std::atoi(v);
  if (const char* v = takeOption(argc, argv, "--shade")) gShade = std::strcmp(v, "resolve") == 0 ? 1 : 0;
  if (const char* v = takeOption(argc, argv, "--cheap")) gCheap = std::atoi(v);
  if (const char* v = takeOption(argc, argv, "--full-detail")) gFullDetail = float(std::atof(v));
  gPhases = takeOption(argc, argv, "--phases");
  benchmark::Initialize(&argc, argv);
  oe::bench::RecordingReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  double frame = reporter.find("BM_Frame/min_time");
  double shadow = reporter.find("BM_FrameWithShadowUpdate");
  std::string dev = scene().ctx->deviceName();
  bool cpu = dev.find("llvmpipe") != std::string::npos;
  double bar = cpu ? 10.0 : 240.0;
  if (frame > 0)
    std::printf(
        "default scene %ux%u on %s: %.1f fps steady (bar %.0f fps: %s, %.2fx), %.1f fps with shadow update\n",
        gSize.width, gSize.height, dev.c_str(), 1.0 / frame, bar, 1.0 / frame >= bar ? "PASS" : "FAIL",
        (1.0 / frame) / bar, shadow > 0 ? 1.0 / shadow : 0.0);
  for (int view = 0; view < 2; ++view) {
    double t = reporter.find(view ? "BM_FrameNature/1" : "BM_FrameNature/0");
    if (t > 0)
      std::printf("20,000 trees + 200,000 grass, %s, %ux%u on %s: %.1f fps (bar %.0f fps: %s, %.2fx)\n",
                  view ? "ground view in the forest" : "overview", gSize.width, gSize.height, dev.c_str(),
                  1.0 / t, bar, 1.0 / t >= bar ? "PASS" : "FAIL", (1.0 / t) / bar);
  }
  double cold = reporter.find("BM_HorizonCold8km"), hframe = reporter.find("BM_HorizonFrame8km");
  if (cold > 0)
    std::printf(
        "horizon view of an 8 km world (levels of detail), %ux%u on %s: %.2f s from nothing "
        "(bar 1 s: %s), then %.1f fps; default scene frame / horizon frame: %.2fx\n",
        gSize.width, gSize.height, dev.c_str(), cold, cold <= 1.0 ? "PASS" : "FAIL",
        hframe > 0 ? 1.0 / hframe : 0.0, hframe > 0 && frame > 0 ? frame / hframe : 0.0);
  double all = reporter.find("BM_Instances8km/0"), inView = reporter.find("BM_Instances8km/1");
  if (all > 0 && inView > 0)
    std::printf(
        "1,000,000 models over the 8 km world, %ux%u on %s: %.1f ms a frame; only the %zu in view: %.1f ms "
        "(%.2fx)\n",
        gSize.width, gSize.height, dev.c_str(), 1e3 * all, forest8km().inView.size(), 1e3 * inView,
        all / inView);
  horizon().renderer.reset();
  scene().renderer.reset();
  scene().target.reset();
  scene().ctx.reset();
  benchmark::Shutdown();
  return 0;
}
