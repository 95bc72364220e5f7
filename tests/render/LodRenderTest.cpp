// The terrain drawn as levels of detail: a low view across a 1 km hills world, drawn once from
// the world's chunks at full detail and once from LodTerrain nodes, validation layer on. The two
// pictures agree (the coarse levels are far away), no sky shows through the levels' terrain where
// the full-detail terrain has none, and a camera move swaps the nodes the renderer holds without
// leaving old ones behind.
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
