// The terrain drawn as levels of detail: a low view across a 1 km hills world, drawn once from
// the world's chunks at full detail and once from LodTerrain nodes, validation layer on. The two
// pictures agree (the coarse levels are far away), no sky shows through the levels' terrain where
// the full-detail terrain has none, and a camera move swaps the nodes the renderer holds without
// leaving old ones behind. A still view is not drawn again until what it shows changes.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <cstdlib>
#include <functional>
#include <string>
#include <vector>

#include "DefaultScene.h"
#include "ImageChecks.h"
#include "core/mesh/LodTerrain.h"
#include "core/mesh/MarchingCubes.h"
#include "core/pick/Frustum.h"
#include "core/pick/RayShapes.h"
#include "core/voxel/generators/Generator.h"
#include "render/Renderer.h"
#include "render/vk/OffscreenTarget.h"

namespace oe {
namespace {

constexpr VkExtent2D kSize{320, 180};

class LodRender : public ::testing::Test {
 protected:
  void SetUp() override {
    ctx_ = test::makeValidatedContext();
    ASSERT_TRUE(ctx_);
  }
  void TearDown() override { test::releaseExpectingNoValidationMessages(ctx_); }

  Image8 draw(render::Renderer& r, const render::FrameParams& p) {
    render::OffscreenTarget target(*ctx_, kSize);
    EXPECT_TRUE(r.render(p, target));
    return target.readPixels();
  }
  static int channelDiff(test::Rgb8 p, test::Rgb8 q) {
    return std::max({std::abs(p.r - q.r), std::abs(p.g - q.g), std::abs(p.b - q.b)});
  }
  // The meshes drawn (those of the terrain that `drawn` passes), with their boxes, to tell whether
  // the ray through the centre of pixel (x, y) misses every face turned to the camera: what the
  // rasteriser shows there is then the sky.
  struct DrawnMeshes {
    struct Entry {
      const ChunkMesh* mesh;
      glm::vec3 lo{1e30f}, hi{-1e30f};
    };
    std::vector<Entry> entries;
    const Camera& camera;
    DrawnMeshes(const LodTerrain& terrain, const Camera& cam,
                const std::function<bool(const LodNode&)>& drawn = {})
        : camera(cam) {
      for (const auto& [n, m] : terrain.meshes()) {
        if ((drawn && !drawn(n)) || m.empty()) continue;
        Entry e{&m};
        for (const MeshVertex& v : m.vertices)
          e.lo = glm::min(e.lo, v.position), e.hi = glm::max(e.hi, v.position);
        entries.push_back(e);
      }
    }
    bool missed(int x, int y) const {
      Ray ray = camera.rayThroughPixel(float(x) + 0.5f, float(y) + 0.5f, int(kSize.width), int(kSize.height));
      for (const Entry& e : entries) {
        if (!intersectBox(ray, e.lo, e.hi)) continue;
        const ChunkMesh& m = *e.mesh;
        for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
          glm::vec3 a = m.vertices[m.indices[t]].position, b = m.vertices[m.indices[t + 1]].position,
                    c = m.vertices[m.indices[t + 2]].position;
          if (glm::dot(glm::cross(b - a, c - a), ray.direction) < 0.0f && intersectTriangle(ray, a, b, c))
            return false;
        }
      }
      return true;
    }
    std::function<bool(int, int)> misses() const {
      return [this](int x, int y) { return missed(x, y); };
    }
  };
  // Sky seen through holes in `lod` that `full` (the same view at full detail) does not have:
  // pixels where lod shows what `sky` (the view with no terrain at all; below the horizon the sky
  // is ground-coloured) shows while full clearly does not, and that are cut off from the open sky
  // above (sky joined to it is a silhouette: a coarse far ridge is a little lower). Far rock in
  // fog can take the sky's colour, so a candidate counts only where `missesTerrain` (the ray
  // through it misses the meshes drawn) confirms it.
  static size_t skyThroughHoles(const Image8& lod, const Image8& full, const Image8& sky,
                                const std::function<bool(int x, int y)>& missesTerrain) {
    const int w = lod.width, h = lod.height;
    auto isSky = [&](int x, int y) {
      return channelDiff(test::pixel(lod, x, y), test::pixel(sky, x, y)) <= 6;
    };
    std::vector<uint8_t> open(size_t(w * h), 0);
    std::vector<int> stack;
    for (int x = 0; x < w; ++x)
      if (isSky(x, 0)) stack.push_back(x), open[size_t(x)] = 1;
    while (!stack.empty()) {
      int i = stack.back(), x = i % w, y = i / w;
      stack.pop_back();
      const int next[4][2] = {{x - 1, y}, {x + 1, y}, {x, y - 1}, {x, y + 1}};
      for (auto [nx, ny] : next) {
        if (nx < 0 || ny < 0 || nx >= w || ny >= h) continue;
        int j = ny * w + nx;
        if (!open[size_t(j)] && isSky(nx, ny)) open[size_t(j)] = 1, stack.push_back(j);
      }
    }
    std::vector<uint8_t> hole(size_t(w * h), 0);
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x)
        hole[size_t(y * w + x)] = !open[size_t(y * w + x)] && isSky(x, y) &&
                                  channelDiff(test::pixel(full, x, y), test::pixel(sky, x, y)) > 40 &&
                                  missesTerrain(x, y);
    // A crack is a run of pixels; a lone one is grey rock that happens to match the ground-coloured
    // lower sky. Count the pixels of groups (8-connected) of at least 4.
    size_t n = 0;
    for (int i = 0; i < w * h; ++i) {
      if (hole[size_t(i)] != 1) continue;
      std::vector<int> group{i};
      hole[size_t(i)] = 2;
      for (size_t k = 0; k < group.size(); ++k) {
        int x = group[k] % w, y = group[k] / w;
        for (int dy = -1; dy <= 1; ++dy)
          for (int dx = -1; dx <= 1; ++dx) {
            int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= w || ny >= h || hole[size_t(ny * w + nx)] != 1) continue;
            hole[size_t(ny * w + nx)] = 2;
            group.push_back(ny * w + nx);
          }
      }
      if (group.size() >= 4) n += group.size();
    }
    return n;
  }

  // The 1 km hills world in levels of detail (nothing made yet), and a low view across it at a
  // given time (the fades' clock).
  struct HillsView {
    Box bounds = presetBounds("hills", {1024, 128, 1024});
    std::unique_ptr<Generator> generator = makeGenerator("hills", 3, bounds, nullptr);
    LevelSource source{generator.get(), bounds, nullptr};
    LodTerrain terrain{source, LodSettings{}};
    render::FrameParams params = [] {
      render::FrameParams q;
      q.camera = Camera::lookAt({-480, 90, 0}, {0, 40, 0}, 60.0f, 16.0f / 9.0f);
      q.timeSeconds = 0.0;
      return q;
    }();
  };

  std::unique_ptr<vk::VulkanContext> ctx_;
};

TEST_F(LodRender, LevelsOfDetailDrawWhatFullDetailDraws) {
  Box b = presetBounds("hills", {1024, 128, 1024});
  auto gen = makeGenerator("hills", 3, b, nullptr);
  World world(b);
  generateWorld(world, *gen);
  render::FrameParams p;
  p.camera = Camera::lookAt({-480, 90, 0}, {0, 40, 0}, 60.0f, 16.0f / 9.0f);

  render::Renderer skyOnly(*ctx_, render::RendererOptions::forDevice(*ctx_));
  Image8 sky = draw(skyOnly, p);
  render::Renderer full(*ctx_, render::RendererOptions::forDevice(*ctx_));
  TerrainMesh mesh(world);
  full.updateChunks(world, mesh, mesh.update(world, MarchingCubes()));
  Image8 a = draw(full, p);

  render::Renderer lod(*ctx_, render::RendererOptions::forDevice(*ctx_));
  LevelSource source(gen.get(), b, &world);
  LodTerrain terrain(source, LodSettings{});
  lod.updateLodNodes(terrain, terrain.update(p.camera.position));
  Image8 c = draw(lod, p);
  ASSERT_GE(terrain.meshes().size(), 20u);
  EXPECT_LT(lod.lastFrame().trianglesDrawn, full.lastFrame().trianglesDrawn);
  EXPECT_EQ(
      lod.terrain().chunks().size(), terrain.meshes().size() - [&] {
        size_t empty = 0;
        for (const auto& [n, m] : terrain.meshes()) empty += m.empty();
        return empty;
      }());

  EXPECT_LT(test::fractionDiffering(a, c, 48), 0.05);
  // The levels' meshes are simplified within 0.15 of a cell: their shading differs a little more
  // than the whole meshes' did.
  EXPECT_LT(test::meanAbsDifference(a, c), 5.5);
  EXPECT_EQ(skyThroughHoles(c, a, sky, DrawnMeshes(terrain, p.camera).misses()), 0u);
  {  // The check can fail: take out the nodes of the ground 60 to 200 m ahead and sky shows through.
    LodTerrain::Update cut;
    for (const auto& [n, m] : terrain.meshes())
      if (n.minX() + n.width() > -420 && n.minX() < -280 && n.minZ() < 40 && n.minZ() + n.width() > -40)
        cut.removed.push_back(n);
    ASSERT_FALSE(cut.removed.empty());
    lod.updateLodNodes(terrain, cut);
    Image8 cutImage = draw(lod, p);
    auto drawn = [&](const LodNode& n) {
      return std::find(cut.removed.begin(), cut.removed.end(), n) == cut.removed.end();
    };
    EXPECT_GT(skyThroughHoles(cutImage, a, sky, DrawnMeshes(terrain, p.camera, drawn).misses()), 50u);
    LodTerrain::Update back;
    back.added = cut.removed;
    lod.updateLodNodes(terrain, back);
  }

  // Flying on: the renderer drops the nodes the terrain dropped and shows the ones it added.
  p.camera.position.x += 300.0f;
  auto u = terrain.update(p.camera.position);
  ASSERT_FALSE(u.added.empty());
  ASSERT_FALSE(u.removed.empty());
  lod.updateLodNodes(terrain, u);
  {  // once the level changes have cross-faded
    render::FrameParams later = p;
    later.timeSeconds = 1e6;
    draw(lod, later);
  }
  for (const LodNode& n : u.removed) {
    if (!terrain.meshes().contains(n)) {
      EXPECT_FALSE(lod.terrain().chunks().contains({n.x, n.level, n.z}));
    }
  }
  for (const LodNode& n : u.added)
    EXPECT_EQ(lod.terrain().chunks().contains({n.x, n.level, n.z}), !terrain.meshes().at(n).empty());
  Image8 moved = draw(lod, p), movedFull = draw(full, p);
  EXPECT_EQ(skyThroughHoles(moved, movedFull, draw(skyOnly, p), DrawnMeshes(terrain, p.camera).misses()), 0u);
  EXPECT_LT(test::fractionDiffering(moved, movedFull, 48), 0.05);
  lod.waitIdle();
  full.waitIdle();
  skyOnly.waitIdle();
}

// A still view is not drawn again: the renderer copies its last picture until something it shows
// changes. Levels changed out of view change nothing drawn, and are not drawn; in view they are,
// and a level change is drawn at every frame of its fade. Every frame is compared with a peer
// renderer that draws each one. Through the graphics pipeline (false) and the compute rasteriser.
class LodReuse : public LodRender, public ::testing::WithParamInterface<bool> {};

TEST_P(LodReuse, AStillViewReusesItsPictureUntilWhatItShowsChanges) {
  HillsView h;
  const Box& b = h.bounds;
  LodTerrain& terrain = h.terrain;
  render::FrameParams& p = h.params;
  render::RendererOptions o = render::RendererOptions::forDevice(*ctx_);
  ASSERT_TRUE(o.reuseUnchangedFrames);
  o.lodMapsIntervalSeconds = 1e6f;  // the depth maps take no swap on the clock in this test
  ASSERT_TRUE(!GetParam() || ctx_->computeRasterSupported());
  o.raster = GetParam() ? render::RasterPath::Compute : render::RasterPath::Pipeline;
  render::Renderer r(*ctx_, o);
  o.reuseUnchangedFrames = false;
  render::Renderer drawing(*ctx_, o);
  auto update = [&](const LodTerrain::Update& u) {
    r.updateLodNodes(terrain, u);
    drawing.updateLodNodes(terrain, u);
  };
  render::OffscreenTarget target(*ctx_, kSize);
  Image8 drawn;  // the peer's picture of the last frame
  auto frame = [&](const render::FrameParams& q) {
    EXPECT_TRUE(drawing.render(q, target));
    drawn = target.readPixels();
    EXPECT_FALSE(drawing.lastFrame().sceneReused);
    EXPECT_TRUE(r.render(q, target));
    return target.readPixels();
  };
  auto reused = [&] { return r.lastFrame().sceneReused; };
  update(terrain.update(p.camera.position));
  frame(p);
  EXPECT_FALSE(reused());
  // Drawn again: the sky's depth map follows the shadow map's a frame later, and a picture is kept
  // only once the view stands still.
  Image8 first = frame(p);
  EXPECT_FALSE(reused());
  size_t triangles = r.lastFrame().trianglesDrawn;
  Image8 again = frame(p);
  EXPECT_TRUE(reused());
  EXPECT_EQ(test::fractionDiffering(first, again, 0), 0.0);
  EXPECT_LT(test::fractionDiffering(again, drawn, 8), 0.001);
  EXPECT_EQ(r.lastFrame().trianglesDrawn, triangles);  // the drawn frame's counts

  render::FrameParams turned = p;
  turned.camera.yaw += 0.01f;
  frame(turned);
  EXPECT_FALSE(reused());
  frame(p);
  EXPECT_FALSE(reused());
  frame(p);  // standing still: drawn once more, kept
  EXPECT_FALSE(reused());
  EXPECT_EQ(test::fractionDiffering(first, frame(p), 0), 0.0);
  EXPECT_TRUE(reused());

  // Out of view: the nodes beside the view go.
  LodTerrain::Update beside;
  Frustum view(p.camera.viewProjection());
  for (const auto& [n, m] : terrain.meshes()) {
    glm::vec3 lo(float(n.minX()), float(b.min.y), float(n.minZ()));
    if (!view.intersectsBox(lo, lo + glm::vec3(float(n.width()), float(b.max.y - b.min.y), float(n.width()))))
      beside.removed.push_back(n);
  }
  ASSERT_GT(beside.removed.size(), 3u);
  update(beside);
  Image8 kept = frame(p);
  EXPECT_TRUE(reused());
  EXPECT_LT(test::fractionDiffering(kept, drawn, 8), 0.001) << "as a drawn frame shows it";

  // In view: the nodes of the ground 60 to 200 m ahead go.
  LodTerrain::Update ahead;
  for (const auto& [n, m] : terrain.meshes())
    if (n.minX() + n.width() > -420 && n.minX() < -280 && n.minZ() < 40 && n.minZ() + n.width() > -40)
      ahead.removed.push_back(n);
  ASSERT_FALSE(ahead.removed.empty());
  update(ahead);
  Image8 cut = frame(p);
  EXPECT_FALSE(reused());
  EXPECT_GT(test::fractionDiffering(cut, kept, 24), 0.01);
  EXPECT_LT(test::fractionDiffering(cut, drawn, 8), 0.001);
  LodTerrain::Update back;
  back.added = ahead.removed;
  update(back);
  frame(p);
  EXPECT_FALSE(reused());

  // A level change in view: every frame of its fade is drawn, and once it is over the picture is
  // kept again.
  ASSERT_GT(o.lodFadeSeconds, 0.0f);
  update(terrain.update(p.camera.position + glm::vec3(600, 0, 0)));
  for (double t : {0.0, 0.0, 0.1, 0.1}) {
    p.timeSeconds = t;
    frame(p);
    EXPECT_FALSE(reused()) << "at " << t << " s";
  }
  p.timeSeconds = 1.0;
  frame(p);
  EXPECT_FALSE(reused());
  Image8 faded = frame(p);
  EXPECT_FALSE(reused());
  Image8 still = frame(p);
  EXPECT_TRUE(reused());
  EXPECT_EQ(test::fractionDiffering(faded, still, 0), 0.0);
  EXPECT_LT(test::fractionDiffering(still, drawn, 8), 0.001);
  r.waitIdle();
  drawing.waitIdle();
}

INSTANTIATE_TEST_SUITE_P(Raster, LodReuse, ::testing::Bool());

// A change of levels cross-fades: the frame right after it shows the picture before, one halfway
// through mixes the two pictures pixel by pixel (each pixel the one's or the other's), and once
// the fade is over the picture is that of the new levels alone, as a renderer that swaps shows it.
// Through the graphics pipeline (false) and the compute rasteriser (true), whose 2x2 samples a
// pixel average the dither's: there a halfway pixel lies between the two pictures.
class LodCrossFade : public LodRender, public ::testing::WithParamInterface<bool> {};

TEST_P(LodCrossFade, ALevelChangeCrossFadesInsteadOfPopping) {
  HillsView h;
  LodTerrain& terrain = h.terrain;
  render::FrameParams& p = h.params;
  render::RendererOptions o = render::RendererOptions::forDevice(*ctx_);
  ASSERT_GT(o.lodFadeSeconds, 0.3f);
  const bool compute = GetParam();
  ASSERT_TRUE(!compute || ctx_->computeRasterSupported());
  o.raster = compute ? render::RasterPath::Compute : render::RasterPath::Pipeline;
  render::Renderer fading(*ctx_, o);
  o.lodFadeSeconds = 0.0f;
  render::Renderer swapping(*ctx_, o);
  // The levels chosen from 600 m ahead of the camera (coarse where it is), then from the camera.
  LodTerrain::Update first = terrain.update(p.camera.position + glm::vec3(600, 0, 0));
  fading.updateLodNodes(terrain, first);
  swapping.updateLodNodes(terrain, first);
  Image8 before = draw(fading, p);
  LodTerrain::Update change = terrain.update(p.camera.position);
  size_t splits = 0;
  for (const LodNode& n : change.added)
    splits += std::any_of(change.removed.begin(), change.removed.end(),
                          [&](const LodNode& r) { return r.level == n.level + 1; });
  ASSERT_GT(splits, 8u);
  fading.updateLodNodes(terrain, change);
  swapping.updateLodNodes(terrain, change);
  Image8 swapped = draw(swapping, p);
  Image8 start = draw(fading, p);
  p.timeSeconds = 0.2;  // halfway through the fading renderer's 0.4 s
  Image8 mid = draw(fading, p);
  p.timeSeconds = 1.0;
  Image8 end = draw(fading, p);
  EXPECT_GT(test::fractionDiffering(before, swapped, 24), 0.02) << "the change shows";
  EXPECT_LT(test::fractionDiffering(start, before, 24), 0.005) << "nothing popped";
  EXPECT_LT(test::fractionDiffering(end, swapped, 24), 0.005) << "the new levels alone";
  // Of the pixels the change changes: how many the halfway frame shows as before, as after, and
  // how many outside the span of the two (each channel beyond both by more than 12).
  size_t changed = 0, old = 0, fresh = 0, outside = 0;
  auto between = [](int v, int p0, int p1) {
    return v >= std::min(p0, p1) - 12 && v <= std::max(p0, p1) + 12;
  };
  for (int y = 0; y < int(kSize.height); ++y)
    for (int x = 0; x < int(kSize.width); ++x) {
      test::Rgb8 b0 = test::pixel(before, x, y), s = test::pixel(swapped, x, y), m = test::pixel(mid, x, y);
      if (channelDiff(b0, s) <= 24) continue;
      ++changed;
      old += channelDiff(m, b0) <= 12;
      fresh += channelDiff(m, s) <= 12;
      outside += !between(m.r, b0.r, s.r) || !between(m.g, b0.g, s.g) || !between(m.b, b0.b, s.b);
    }
  SCOPED_TRACE(::testing::Message() << changed << " changed: " << old << " as before, " << fresh
                                    << " as after, " << outside << " outside");
  EXPECT_LT(outside, changed / 10);
  if (!compute) {  // one sample a pixel: each pixel is the one picture's or the other's
    EXPECT_GT(old, changed / 4);
    EXPECT_GT(fresh, changed / 4);
    EXPECT_GT(old + fresh, changed * 9 / 10);
  } else {  // averaged: most pixels are neither picture's, between the two
    EXPECT_LT(old, changed * 3 / 4);
    EXPECT_LT(fresh, changed * 3 / 4);
  }
  fading.waitIdle();
  swapping.waitIdle();
}

INSTANTIATE_TEST_SUITE_P(Raster, LodCrossFade, ::testing::Bool());

// Flying and turning with streaming in slices (a few nodes made per frame, those in view first,
// then the rest, as the editor streams): at every frame, with some nodes of the new view made and
// others not yet, no sky shows through the terrain where the full-detail terrain has none.
TEST_F(LodRender, FlyingWhileStreamingInSlicesShowsNoSkyThroughTheTerrain) {
  Box b = presetBounds("hills", {1024, 128, 1024});
  auto gen = makeGenerator("hills", 3, b, nullptr);
  World world(b);
  generateWorld(world, *gen);
  render::Renderer skyOnly(*ctx_, render::RendererOptions::forDevice(*ctx_));
  render::Renderer full(*ctx_, render::RendererOptions::forDevice(*ctx_));
  TerrainMesh mesh(world);
  full.updateChunks(world, mesh, mesh.update(world, MarchingCubes()));
  render::Renderer lod(*ctx_, render::RendererOptions::forDevice(*ctx_));
  LevelSource source(gen.get(), b, &world);
  LodTerrain terrain(source, LodSettings{});
  render::FrameParams p;
  tbb::task_arena two(2);
  size_t holes = 0, frames = 0, partial = 0;
  for (int step = 0; step <= 6; ++step) {
    glm::vec3 eye(-480.0f + 70.0f * float(step), 90.0f, 20.0f * float(step % 3));
    p.camera =
        Camera::lookAt(eye, eye + glm::vec3(480.0f, -50.0f, -30.0f * float(step % 2)), 60.0f, 16.0f / 9.0f);
    Frustum view(p.camera.viewProjection());
    auto seen = [&](glm::vec3 lo, glm::vec3 hi) { return view.intersectsBox(lo, hi); };
    // One batch of nodes, two threads' worth (as on this VM, whatever the machine).
    auto slice = [&] {
      LodTerrain::Update u;
      two.execute([&] { u = terrain.update(eye, seen, 0.0, true); });
      lod.updateLodNodes(terrain, u);
    };
    Image8 sky = draw(skyOnly, p), fullImage = draw(full, p);
    if (step == 0)  // the first view complete
      for (int k = 0; k < 1000 && (k == 0 || terrain.pendingCount() > 0); ++k) slice();
    for (int k = 0; k < 3; ++k) {
      slice();
      partial += terrain.pendingCount() > 0;
      // 0.15 s a frame: the levels' changes are seen partway through their 0.4 s cross-fades.
      p.timeSeconds = 0.15 * double(frames);
      holes += skyThroughHoles(draw(lod, p), fullImage, sky, DrawnMeshes(terrain, p.camera).misses());
      ++frames;
    }
  }
  EXPECT_GE(partial, 6u) << "most frames drawn with the view still streaming";
  EXPECT_EQ(holes, 0u) << "over " << frames << " frames";
  lod.waitIdle();
  full.waitIdle();
  skyOnly.waitIdle();
}

}  // namespace
}  // namespace oe
