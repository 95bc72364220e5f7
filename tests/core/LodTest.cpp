// Levels of detail: the level source samples the same field as the world at every level, the
// selection covers the world once with neighbours at most one level apart, and the mesh made of
// nodes of several levels has no hole a ray can pass through.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <tuple>

#include "RayGrid.h"
#include "TerrainSculpt.h"
#include "core/edit/BrushStroke.h"
#include "core/mesh/LodTerrain.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {

std::unique_ptr<Generator> hills(const Box& b) {
  return makeGenerator("hills", 7, b, nullptr);
}

TEST(LevelSource, LevelZeroIsTheWorldWithItsEdits) {
  Box b = presetBounds("hills", {128, 96, 128});
  auto gen = hills(b);
  World world(b);
  generateWorld(world, *gen);
  UndoStack undo;
  BrushStroke s = *brushPreset("sphere-full");
  s.centre = {5, 40, 9};
  s.radius = 14;
  ASSERT_TRUE(test::sculpt(world, undo, s).ok());
  ASSERT_GT(world.editedChunkCount(), 0u);
  LevelSource source(gen.get(), b, &world);
  LevelSource generatedOnly(gen.get(), b, nullptr);
  size_t differ = 0;
  for (size_t i = 0; i < world.chunkCount(); ++i) {
    ChunkCoord c = world.chunkAt(i);
    Chunk a, g;
    source.levelChunk(0, c, a);
    generatedOnly.levelChunk(0, c, g);
    const Chunk& w = *world.chunk(c);
    for (int z = 0; z < kChunkEdge; ++z)
      for (int y = 0; y < kChunkEdge; ++y)
        for (int x = 0; x < kChunkEdge; ++x) {
          ASSERT_EQ(a.get(x, y, z), w.get(x, y, z)) << "chunk " << i;
          differ += !(g.get(x, y, z) == w.get(x, y, z));
        }
  }
  EXPECT_GT(differ, 1000u);  // the generator alone does not know the edit
}

TEST(LevelSource, CoarseLevelsSampleTheSameSurface) {
  Box b = presetBounds("hills", {256, 128, 256});
  auto gen = hills(b);
  World world(b);
  generateWorld(world, *gen);
  UndoStack undo;
  BrushStroke s = *brushPreset("sphere-full");
  s.operation = Operation::Subtract;
  s.centre = {0, 30, 0};
  s.radius = 20;
  ASSERT_TRUE(test::sculpt(world, undo, s).ok());
  LevelSource source(gen.get(), b, &world);
  // Levels 1 and 2: the hills leave their tunnels out of coarser levels (coarsest3DLevel).
  for (int level = 1; level <= 2; ++level) {
    int step = 1 << level;
    Box cb = source.levelChunkBox(level);
    size_t compared = 0;
    for (int cz = cb.min.z; cz < cb.max.z; ++cz)
      for (int cy = cb.min.y; cy < cb.max.y; ++cy)
        for (int cx = cb.min.x; cx < cb.max.x; ++cx) {
          Chunk ch;
          source.levelChunk(level, {cx, cy, cz}, ch);
          for (int z = 0; z < kChunkEdge; z += 3)
            for (int y = 0; y < kChunkEdge; ++y)
              for (int x = 0; x < kChunkEdge; x += 3) {
                IVec3 p = (ChunkCoord{cx, cy, cz}.origin() + IVec3(x, y, z)) * step;
                Voxel v0 = world.get(p);
                if (std::abs(int(v0.density)) < 2 * kDensityScale) continue;  // too near the surface to agree
                ASSERT_EQ(ch.get(x, y, z).solid(), v0.solid())
                    << "level " << level << " at " << p.x << "," << p.y << "," << p.z;
                ++compared;
              }
        }
    EXPECT_GT(compared, 10000u);
  }
  // The hollow is in every level that has a sample inside it.
  Chunk ch;
  source.levelChunk(3, chunkOf(IVec3(0, 32, 0) / 8), ch);
  IVec3 l = localOf(IVec3(0, 32, 0) / 8);
  EXPECT_FALSE(ch.get(l.x, l.y, l.z).solid());
}

TEST(LodSelection, FullDetailReachesItsDistance) {
  Box b = presetBounds("hills", {4096, 256, 4096});
  glm::vec3 cam(100.0f, 150.0f, -50.0f);
  LodSettings s;
  s.fullDetailDistance = 300.0f;
  size_t plain = selectLodNodes(b, cam, LodSettings{}).size(), full = 0;
  for (const LodNode& n : selectLodNodes(b, cam, s)) {
    ++full;
    if (distanceToNode(n, b, cam) < 300.0f) {
      EXPECT_EQ(n.level, 0) << n.minX() << "," << n.minZ();
    }
  }
  EXPECT_GT(full, plain);
}

TEST(LodSelection, CoversTheWorldOnceWithTouchingNodesAtMostOneLevelApart) {
  Box b = presetBounds("hills", {4096, 256, 4096});
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-2000.0f, 2000.0f);
  for (int round = 0; round < 20; ++round) {
    glm::vec3 cam(u(rng), 50.0f + float(round) * 20.0f, u(rng));
    // Near splitting alone leaves neighbours two levels apart at 0.6; balancing must not.
    auto nodes = selectLodNodes(b, cam, LodSettings{7, round % 2 ? 0.6f : 3.0f});
    // Level of each 32-voxel column, by painting the nodes on a grid.
    IVec3 n = b.size() / kChunkEdge;
    std::vector<int> level(size_t(n.x * n.z), -1);
    for (const LodNode& node : nodes) {
      int w = node.width() / kChunkEdge;
      for (int z = 0; z < w; ++z)
        for (int x = 0; x < w; ++x) {
          int gx = node.minX() / kChunkEdge + x - b.min.x / kChunkEdge,
              gz = node.minZ() / kChunkEdge + z - b.min.z / kChunkEdge;
          if (gx < 0 || gz < 0 || gx >= n.x || gz >= n.z) continue;
          ASSERT_EQ(level[size_t(gz * n.x + gx)], -1) << "two nodes cover one column";
          level[size_t(gz * n.x + gx)] = node.level;
        }
    }
    for (int z = 0; z < n.z; ++z)
      for (int x = 0; x < n.x; ++x) {
        int l = level[size_t(z * n.x + x)];
        ASSERT_GE(l, 0) << "a column no node covers";
        for (int dz = -1; dz <= 1; ++dz)  // sides and corners
          for (int dx = -1; dx <= 1; ++dx) {
            int nx = x + dx, nz = z + dz;
            if (nx < 0 || nz < 0 || nx >= n.x || nz >= n.z) continue;
            ASSERT_LE(std::abs(l - level[size_t(nz * n.x + nx)]), 1) << "at column " << x << "," << z;
          }
      }
    // Full detail around the camera when it is near the ground.
    if (cam.y < 100) {
      IVec3 c = (IVec3(glm::floor(cam)) - b.min) / kChunkEdge;
      EXPECT_EQ(level[size_t(c.z * n.x + c.x)], 0);
    }
  }
}

// Rays aimed at the seams: from eyes high above the ground towards points of the node borders
// near the surface, from every side. The first surface a ray meets must face it; a ray that first
// strikes a back face has passed through a hole into the solid.
struct RayReport {
  int rays = 0, hits = 0, backFirst = 0;
  std::string firstBack;
};

RayReport castRaysAtSeams(const LodTerrain& terrain, const Box& b) {
  test::RayGrid grid(float(b.min.x), float(b.min.z), float(b.max.x), float(b.max.z), 16.0f);
  std::vector<std::pair<glm::vec3, int>> seamPoints;  // border vertices and their node's level
  std::vector<int> triLevel;
  for (const auto& [node, mesh] : terrain.meshes()) {
    grid.add(mesh);
    triLevel.insert(triLevel.end(), mesh.triangleCount(), node.level);
    float x0 = float(node.minX()), z0 = float(node.minZ()), w = float(node.width());
    for (const MeshVertex& v : mesh.vertices) {
      glm::vec3 p = v.position;
      bool border = p.x == x0 || p.x == x0 + w || p.z == z0 || p.z == z0 + w;
      // Not at the world's sides, where a ray may leave the world past the target.
      float margin = 24.0f + 2.0f * float(1 << node.level);
      if (border && p.x > float(b.min.x) + margin && p.z > float(b.min.z) + margin &&
          p.x < float(b.max.x) - margin && p.z < float(b.max.z) - margin)
        seamPoints.push_back({p, node.level});
    }
  }
  // The same sample whatever order the meshes are kept in.
  std::sort(seamPoints.begin(), seamPoints.end(), [](const auto& a, const auto& c) {
    return std::tie(a.first.x, a.first.y, a.first.z, a.second) <
           std::tie(c.first.x, c.first.y, c.first.z, c.second);
  });
  RayReport r;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (int i = 0; i < 6000 && !seamPoints.empty(); ++i) {
    auto [p, level] = seamPoints[size_t(u(rng) * double(seamPoints.size())) % seamPoints.size()];
    glm::dvec3 target(p);
    target.y += (u(rng) - 0.5) * 4.0 * double(1 << level);
    // Off the seam lines by a hundredth of a voxel: a ray along a line where four meshes meet
    // touches their triangles only on their edges, where the ray test's rounding may miss all.
    target.x += (u(rng) - 0.5) * 0.02;
    target.z += (u(rng) - 0.5) * 0.02;
    double a = u(rng) * 6.2831853, down = 0.1 + 1.5 * u(rng);
    glm::dvec3 d = glm::normalize(glm::dvec3(std::cos(a), -down, std::sin(a)));
    double back = (double(b.max.y) - 1.0 - target.y) / -d.y;  // to the eye, high in the air
    auto h = grid.cast(target - d * back, d);
    ++r.rays;
    if (!h.front && !h.back) continue;
    ++r.hits;
    // Coincident hits (a ray grazing the edge where a strip meets the surface) are no hole.
    if (h.throughHole(1e-3) && r.backFirst++ == 0) {
      glm::dvec3 q = target - d * back + d * h.back->t;
      r.firstBack = "at " + std::to_string(q.x) + "," + std::to_string(q.y) + "," + std::to_string(q.z) +
                    " on a level " + std::to_string(triLevel[h.back->triangle]) + " triangle";
    }
  }
  return r;
}

TEST(LodTerrain, NoRayPassesThroughASeamBetweenLevels) {
  Box b = presetBounds("hills", {2048, 128, 2048});
  auto gen = hills(b);
  LevelSource source(gen.get(), b, nullptr);
  glm::vec3 camera(40.0f, 90.0f, -30.0f);
  LodTerrain terrain(source, LodSettings{4, 2.0f});
  auto u = terrain.update(camera);
  std::map<int, int> perLevel;
  for (const LodNode& n : u.added) perLevel[n.level]++;
  ASSERT_GE(perLevel.size(), 4u) << "the test needs seams between several levels";
  RayReport r = castRaysAtSeams(terrain, b);
  EXPECT_GT(r.hits, r.rays * 9 / 10);
  EXPECT_EQ(r.backFirst, 0) << "of " << r.hits << " rays that hit; the first " << r.firstBack;

  // The same nodes without skirts leave a hole the rays find (one, with the seam samples shared):
  // the check can fail.
  LodTerrain bare(source, LodSettings{4, 2.0f, false});
  bare.update(camera);
  RayReport open = castRaysAtSeams(bare, b);
  EXPECT_GT(open.backFirst, 0);
  EXPECT_LT(bare.triangleCount(), terrain.triangleCount());
}

// Simplified meshes keep their border vertices (the seams with neighbours) and have far fewer
// triangles than the whole ones.
TEST(LodTerrain, SimplifiedMeshesKeepTheirBordersWithFewerTriangles) {
  Box b = presetBounds("hills", {1024, 128, 1024});
  auto gen = hills(b);
  LevelSource source(gen.get(), b, nullptr);
  LodSettings whole{4, 2.0f};
  whole.simplifyLevel0 = whole.simplifyCells = 0.0f;
  LodTerrain simplified(source, LodSettings{4, 2.0f}), full(source, whole);
  glm::vec3 eye(0, 80, 0);
  simplified.update(eye);
  full.update(eye);
  ASSERT_EQ(simplified.meshes().size(), full.meshes().size());
  EXPECT_LT(double(simplified.triangleCount()), 0.7 * double(full.triangleCount()));
  auto borders = [](const LodNode& n, const ChunkMesh& m) {
    std::vector<std::tuple<float, float, float>> out;
    float x0 = float(n.minX()), z0 = float(n.minZ()), w = float(n.width());
    for (const MeshVertex& v : m.vertices) {
      glm::vec3 p = v.position;
      if (p.x == x0 || p.x == x0 + w || p.z == z0 || p.z == z0 + w) out.emplace_back(p.x, p.y, p.z);
    }
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  };
  for (const auto& [n, m] : full.meshes())
    ASSERT_EQ(borders(n, simplified.meshes().at(n)), borders(n, m))
        << "node " << n.level << ":" << n.x << "," << n.z;
}

// Settings without the resting refinement: the selection follows the camera only.
LodSettings travelling(int coarsest, float detail) {
  LodSettings s{coarsest, detail};
  s.restFullDetailDistance = 0.0f;
  return s;
}

TEST(LodTerrain, MovingTheCameraRemakesOnlyTheNodesThatChange) {
  Box b = presetBounds("hills", {1024, 128, 1024});
  auto gen = hills(b);
  LevelSource source(gen.get(), b, nullptr);
  LodTerrain terrain(source, travelling(4, 2.0f));
  auto first = terrain.update({0, 80, 0});
  EXPECT_TRUE(first.removed.empty());
  size_t nodes = terrain.meshes().size();
  EXPECT_EQ(first.added.size(), nodes);
  auto same = terrain.update({0, 80, 0});
  EXPECT_TRUE(same.added.empty() && same.removed.empty());
  auto moved = terrain.update({200, 80, 0});
  EXPECT_FALSE(moved.added.empty());
  EXPECT_FALSE(moved.removed.empty());
  EXPECT_LT(moved.added.size(), nodes);
  // A filter (a view frustum) leaves the nodes it does not pass unmade until an update sees them.
  LodTerrain half(source, travelling(4, 2.0f));
  auto east = half.update({0, 80, 0}, [](glm::vec3 lo, glm::vec3) { return lo.x < 40.0f; });
  ASSERT_FALSE(east.added.empty());
  for (const LodNode& n : east.added) EXPECT_LT(n.minX(), 40);
  // Each mesh made is the one made without the filter, seams with unmade neighbours included.
  LodTerrain all(source, travelling(4, 2.0f));
  all.update({0, 80, 0});
  for (const auto& [n, m] : half.meshes()) {
    const ChunkMesh& want = all.meshes().at(n);
    ASSERT_EQ(m.indices, want.indices) << "node " << n.level << ":" << n.x << "," << n.z;
    ASSERT_EQ(m.vertices.size(), want.vertices.size());
    for (size_t i = 0; i < m.vertices.size(); ++i) {
      ASSERT_EQ(m.vertices[i].position, want.vertices[i].position);
      ASSERT_EQ(m.vertices[i].ambient, want.vertices[i].ambient);
    }
  }
  auto rest = half.update({0, 80, 0});
  EXPECT_TRUE(rest.removed.empty());
  EXPECT_EQ(east.added.size() + rest.added.size(), nodes);
  EXPECT_EQ(half.meshes().size(), nodes);
  // An edit's box makes the meshes that read it stale (still drawn); the next update remakes them.
  terrain.invalidate({{190, 40, -10}, {210, 60, 10}});
  EXPECT_GT(terrain.staleCount(), 0u);
  EXPECT_LT(terrain.staleCount(), nodes);
  auto again = terrain.update({200, 80, 0});
  EXPECT_FALSE(again.added.empty());
  // The dropped meshes are reported removed (a renderer drops them even if they are not remade).
  EXPECT_EQ(again.removed.size(), again.added.size());
  for (const LodNode& n : again.removed)
    EXPECT_TRUE(std::find(again.added.begin(), again.added.end(), n) != again.added.end());
  terrain.invalidate({{190, 40, -10}, {210, 60, 10}});
  auto away = terrain.update({-400, 80, 0});
  for (const LodNode& n : again.added)
    EXPECT_TRUE(std::find(away.removed.begin(), away.removed.end(), n) != away.removed.end());
}

TEST(LodTerrain, AStillCameraRefinesToFullDetailOutToTheRestingDistanceAndAMovingOneDoesNot) {
  Box b = presetBounds("hills", {1024, 128, 1024});
  auto gen = hills(b);
  LevelSource source(gen.get(), b, nullptr);
  LodSettings s{4, 2.0f};
  s.restFullDetailDistance = 200.0f;
  s.restAfterSeconds = 0.0f;  // at the first still update
  LodTerrain t(source, s);
  glm::vec3 cam(0, 80, 0);
  ASSERT_TRUE(t.update(cam).complete);
  EXPECT_FALSE(t.resting());
  float travel = t.fullDetailReach(cam);
  EXPECT_LT(travel, 150.0f);  // the selection for a moving camera: level 0 reaches only so far
  // The same camera again, the view complete: it rests, and level 0 reaches the resting distance.
  auto refined = t.update(cam);
  EXPECT_TRUE(t.resting());
  EXPECT_TRUE(refined.complete);
  EXPECT_FALSE(refined.added.empty());
  EXPECT_GE(t.fullDetailReach(cam), 200.0f);
  // A step within kRestReach keeps it; further, the camera travels and the selection coarsens.
  glm::vec3 step = cam + glm::vec3(LodTerrain::kRestReach * 0.5f, 0, 0);
  t.update(step);
  EXPECT_TRUE(t.resting());
  EXPECT_GE(t.fullDetailReach(step), 200.0f);
  glm::vec3 away = cam + glm::vec3(2.0f * LodTerrain::kRestReach, 0, 0);
  ASSERT_TRUE(t.update(away).complete);
  EXPECT_FALSE(t.resting());
  EXPECT_LT(t.fullDetailReach(away), 150.0f);
  // A camera that moves at every update never rests, however complete each view.
  for (int i = 1; i <= 4; ++i) {
    ASSERT_TRUE(t.update(away + glm::vec3(0, 0, 2.0f * float(i))).complete);
    EXPECT_FALSE(t.resting());
  }
  // A view with nodes still pending (a budget of one batch of two nodes) does not rest either.
  tbb::task_arena two(2);
  two.execute([&] {
    LodTerrain sliced(source, s);
    sliced.update(cam, {}, 0.0);
    ASSERT_GT(sliced.pendingInViewCount(), 0u);
    sliced.update(cam, {}, 0.0);
    EXPECT_FALSE(sliced.resting());
  });
  // Nor a camera still for less than restAfterSeconds.
  LodSettings later = s;
  later.restAfterSeconds = 3600.0f;
  LodTerrain waiting(source, later);
  ASSERT_TRUE(waiting.update(cam).complete);
  waiting.update(cam);
  EXPECT_FALSE(waiting.resting());
  EXPECT_TRUE(waiting.awaitsRest());
}

// Streams in the background until the view is complete; counts the calls that found a batch still
// being made (they return at once, changing nothing).
int streamInBackground(LodTerrain& t, glm::vec3 cam, int* whileBusy) {
  int calls = 0;
  for (; calls < 20000; ++calls) {
    bool busy = t.backgroundBusy();
    auto u = t.updateInBackground(cam, {}, true);
    if (busy && u.added.empty() && u.removed.empty()) ++*whileBusy;
    if (u.complete) break;
    std::this_thread::sleep_for(std::chrono::microseconds(200));
  }
  return calls;
}

void expectSameMeshes(const LodTerrain& got, const LodTerrain& want) {
  ASSERT_EQ(got.meshes().size(), want.meshes().size());
  for (const auto& [n, m] : want.meshes()) {
    ASSERT_TRUE(got.meshes().contains(n)) << "node " << n.level << ":" << n.x << "," << n.z;
    const ChunkMesh& g = got.meshes().at(n);
    EXPECT_EQ(g.indices, m.indices);
    ASSERT_EQ(g.vertices.size(), m.vertices.size());
    for (size_t i = 0; i < g.vertices.size(); ++i) {
      ASSERT_EQ(g.vertices[i].position, m.vertices[i].position);
      ASSERT_EQ(g.vertices[i].ambient, m.vertices[i].ambient) << "the occlusion follows the edits too";
    }
  }
}

// The editor's streaming: batches made on a worker thread while the caller goes on. It ends with
// the meshes update makes, after moving and after an edit that came while a batch was made.
TEST(LodTerrain, StreamingInTheBackgroundEndsWithWhatUpdateMakes) {
  Box b = presetBounds("hills", {1024, 128, 1024});
  auto gen = hills(b);
  LevelSource source(gen.get(), b, nullptr);
  LodTerrain bg(source, LodSettings{4, 2.0f});
  int whileBusy = 0;
  glm::vec3 cam(0, 80, 0), moved(-300, 80, 250);
  EXPECT_GT(streamInBackground(bg, cam, &whileBusy), 3);
  EXPECT_GT(whileBusy, 0) << "calls return while the worker makes a batch";
  EXPECT_FALSE(bg.backgroundBusy());
  {
    LodTerrain want(source, LodSettings{4, 2.0f});
    want.update(cam);
    expectSameMeshes(bg, want);
  }
  // Moving on, and an edit's box invalidated while a batch is being made.
  bg.updateInBackground(moved, {}, true);
  ASSERT_TRUE(bg.backgroundBusy());
  bg.invalidate({{-310, 40, 240}, {-290, 60, 260}});
  EXPECT_FALSE(bg.backgroundBusy()) << "invalidate waits for the batch";
  EXPECT_GT(bg.staleCount(), 0u);
  streamInBackground(bg, moved, &whileBusy);
  EXPECT_EQ(bg.staleCount(), 0u);
  LodTerrain want(source, LodSettings{4, 2.0f});
  want.update(moved);
  expectSameMeshes(bg, want);
}

// How many drawn nodes hold each column of a grid over the bounds (every 16 voxels).
std::vector<int> drawnCover(const LodTerrain& t, const Box& b) {
  std::vector<int> cover;
  for (int z = b.min.z + 8; z < b.max.z; z += 16)
    for (int x = b.min.x + 8; x < b.max.x; x += 16) {
      int k = 0;
      for (const auto& [n, m] : t.meshes())
        k += x >= n.minX() && x < n.minX() + n.width() && z >= n.minZ() && z < n.minZ() + n.width();
      cover.push_back(k);
    }
  return cover;
}

// Streams with a budget of one batch per update: called with two threads.
void streamInSlices() {
  Box b = presetBounds("hills", {1024, 128, 1024});
  auto gen = hills(b);
  LevelSource source(gen.get(), b, nullptr);
  LodTerrain whole(source, LodSettings{4, 2.0f}), sliced(source, LodSettings{4, 2.0f});
  int badColumns = 0;  // columns drawn by no node or by two, over all checked updates
  auto settle = [&](glm::vec3 cam, bool checkCover) {
    int updates = 0;
    do {
      sliced.update(cam, {}, 0.0);  // one batch per update
      ++updates;
      for (int k : drawnCover(sliced, b)) badColumns += checkCover && k != 1;
    } while (sliced.pendingCount() > 0 && updates < 1000);
    return updates;
  };
  glm::vec3 start(0, 80, 0), end(-350, 80, 300);
  int first = settle(start, false);
  EXPECT_GT(first, 2) << "a budget of 0 makes a few nodes per update";
  whole.update(start);
  ASSERT_EQ(sliced.meshes().size(), whole.meshes().size());
  for (const auto& [n, m] : whole.meshes()) {
    ASSERT_TRUE(sliced.meshes().contains(n));
    EXPECT_EQ(sliced.meshes().at(n).indices, m.indices);
  }
  // Moving, every column stays drawn by exactly one node at every step (no hole, no overlap).
  for (int step = 1; step <= 4; ++step) settle(start + (end - start) * (float(step) / 4.0f), true);
  EXPECT_EQ(badColumns, 0);
  whole.update(end);
  EXPECT_EQ(sliced.meshes().size(), whole.meshes().size());
  EXPECT_EQ(sliced.triangleCount(), whole.triangleCount());
  // An edit: the stale node stays drawn until remade, and then it is.
  sliced.invalidate({{-360, 40, 290}, {-340, 60, 310}});
  ASSERT_GT(sliced.staleCount(), 0u);
  for (int k : drawnCover(sliced, b)) ASSERT_EQ(k, 1);
  settle(end, true);
  EXPECT_EQ(badColumns, 0);
  EXPECT_EQ(sliced.staleCount(), 0u);

  // Turning the view (a filter that sees ever less): a column drawn stays drawn, by one node.
  LodTerrain turning(source, LodSettings{4, 2.0f});
  std::vector<int> before;
  for (int step = 0; step < 6; ++step) {
    float limit = 500.0f - 150.0f * float(step);
    glm::vec3 cam(-100.0f * float(step), 80.0f, 0.0f);
    auto seen = [limit](glm::vec3 lo, glm::vec3) { return lo.x < limit; };
    int updates = 0;
    do {
      turning.update(cam, seen, 0.0);
      std::vector<int> now = drawnCover(turning, b);
      for (size_t i = 0; i < now.size(); ++i)
        badColumns += now[i] > 1 || (!before.empty() && before[i] > 0 && now[i] == 0);
      before = now;
    } while (turning.pendingCount() > 0 && ++updates < 1000);
  }
  EXPECT_EQ(badColumns, 0);
}

TEST(LodTerrain, StreamingInSlicesNeverLeavesAHoleAndEndsWithTheFullSelection) {
  tbb::task_arena two(2);  // batches of one node per thread: as many threads as this VM has
  two.execute([] { streamInSlices(); });
}

// Streaming in slices to a moved camera, the view first: once nothing in view is pending, the view
// shows the new selection wherever it is in view, also where a mesh it replaces reaches out of
// view (that mesh goes only with all the nodes replacing it, which are made with the view's).
void viewFirst() {
  Box b = presetBounds("hills", {1024, 128, 1024});
  auto gen = hills(b);
  LevelSource source(gen.get(), b, nullptr);
  LodSettings s{4, 2.0f};
  s.restFullDetailDistance = 0.0f;
  LodTerrain t(source, s);
  t.update({0, 80, 0});
  glm::vec3 cam(-350, 80, 300);
  auto inView = [](glm::vec3 lo, glm::vec3) { return lo.x < -200.0f; };  // a view that looks west
  int updates = 0;
  do {
    t.update(cam, inView, 0.0, true);
  } while (t.pendingInViewCount() > 0 && ++updates < 1000);
  EXPECT_GT(updates, 2);
  ASSERT_GT(t.pendingCount(), 0u) << "what is out of view comes after";
  size_t seen = 0, shown = 0;
  for (const LodNode& n : selectLodNodes(b, cam, s)) {
    if (!inView(glm::vec3(float(n.minX()), 0.0f, 0.0f), {})) continue;
    ++seen;
    shown += t.meshes().contains(n);
  }
  EXPECT_GT(seen, 20u);
  EXPECT_EQ(shown, seen);
}

TEST(LodTerrain, OnceNothingInViewIsPendingTheViewShowsTheNewSelection) {
  tbb::task_arena two(2);
  two.execute([] { viewFirst(); });
}

}  // namespace
}  // namespace oe
