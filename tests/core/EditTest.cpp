#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <random>
#include <set>

#include <glm/geometric.hpp>

#include "MeshTestUtil.h"
#include "TerrainSculpt.h"
#include "core/edit/BrushPresets.h"
#include "core/mesh/MarchingCubes.h"
#include "core/pick/TerrainPick.h"
#include "core/voxel/Materials.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {
using test::sculpt;

using test::makeWorld;

using test::surfaceY;

BrushStroke stroke(const char* preset, glm::vec3 c, float r, Operation op) {
  BrushStroke s = *brushPreset(preset);
  s.centre = c;
  s.radius = r;
  s.operation = op;
  return s;
}

TEST(Brush, PresetsAndOperationsByName) {
  EXPECT_EQ(brushPreset("sphere-full")->falloff, Falloff::Constant);
  EXPECT_EQ(brushPreset("sphere-smooth")->falloff, Falloff::Cosine);
  ASSERT_TRUE(findBrushPreset("drill"));
  EXPECT_GT(findBrushPreset("drill")->fixedRadius, 0.0f);
  EXPECT_EQ(brushPreset("drill")->radius, findBrushPreset("drill")->fixedRadius);
  EXPECT_FALSE(findBrushPreset("drill")->sculptChoosesOperation);
  EXPECT_EQ(brushPreset("drill")->operation, Operation::Subtract);
  EXPECT_EQ(brushPreset("cube")->shape, BrushShape::Cube);
  EXPECT_FALSE(brushPreset("banana"));
  EXPECT_EQ(operationByName("paint"), Operation::Paint);
  EXPECT_FALSE(operationByName("explode"));
}

TEST(Brush, TheFootprintGivesEachVoxelItsFalloffWeight) {
  BrushStroke s = *brushPreset("sphere-smooth");
  s.centre = {0, 0, 0};
  s.radius = 4.0f;
  s.strength = 0.8f;
  std::map<std::array<int, 3>, float> w;
  auto collect = [&] {
    w.clear();
    forEachWeightedVoxel(s, strokeBounds(s), [&](IVec3 p, float weight, const ShapeSample&) {
      w[{p.x, p.y, p.z}] = weight;
    });
  };
  auto at = [&](int x, int y, int z) { return w.at({x, y, z}); };
  collect();
  EXPECT_FLOAT_EQ(at(0, 0, 0), 0.8f);
  EXPECT_NEAR(at(2, 0, 0), 0.4f, 1e-5f);  // cosine falloff at half the radius
  // A quarter and three quarters out, where the cosine is not the linear falloff (0.6, 0.2).
  EXPECT_NEAR(at(1, 0, 0), 0.8f * 0.5f * (1.0f + std::cos(3.14159265f * 0.25f)), 1e-5f);
  EXPECT_NEAR(at(0, 3, 0), 0.8f * 0.5f * (1.0f + std::cos(3.14159265f * 0.75f)), 1e-5f);
  EXPECT_EQ(at(4, 0, 0), 0.0f);
  EXPECT_EQ(at(3, 3, 0), 0.0f);  // outside the sphere
  s.shape = BrushShape::Cube;
  s.falloff = Falloff::Linear;
  collect();
  EXPECT_NEAR(at(3, 3, 0), 0.8f * 0.25f, 1e-5f);  // inside the cube; max-norm distance 3 of 4
  EXPECT_NEAR(at(2, -2, 2), 0.4f, 1e-5f);
}

TEST(Brush, BadParametersAreRefusedAndChangeNothing) {
  auto w = makeWorld("flat", {64, 64, 64});
  UndoStack undo;
  uint64_t h = w->contentHash();
  std::vector<BrushStroke> bad;
  BrushStroke s = *brushPreset("sphere-smooth");
  s.centre = {NAN, 0, 0}, bad.push_back(s);
  s = *brushPreset("sphere-smooth"), s.centre = {0, INFINITY, 0}, bad.push_back(s);
  s = *brushPreset("sphere-smooth"), s.radius = 0.1f, bad.push_back(s);
  s = *brushPreset("sphere-smooth"), s.radius = 65.0f, bad.push_back(s);
  s = *brushPreset("sphere-smooth"), s.radius = NAN, bad.push_back(s);
  s = *brushPreset("sphere-smooth"), s.strength = -0.1f, bad.push_back(s);
  s = *brushPreset("sphere-smooth"), s.strength = 1.5f, bad.push_back(s);
  s = *brushPreset("flatten"), s.planeNormal = {0, 0, 0}, bad.push_back(s);
  s = *brushPreset("sphere-smooth"), s.centre = {1e9f, 0, 0}, bad.push_back(s);
  for (const BrushStroke& b : bad) {
    auto r = sculpt(*w, undo, b);
    EXPECT_FALSE(r.ok());
    EXPECT_FALSE(r.error().empty());
  }
  EXPECT_EQ(w->contentHash(), h);
  EXPECT_FALSE(undo.canUndo());
}

TEST(Brush, SphereFullAddMakesASmoothSphere) {
  World w({{-64, -64, -64}, {64, 64, 64}});
  UndoStack undo;
  glm::vec3 c(0.3f, -0.4f, 0.2f);  // straddles the corner of eight chunks
  ASSERT_TRUE(sculpt(w, undo, stroke("sphere-full", c, 12.0f, Operation::Add)).ok());
  EXPECT_TRUE(w.get({0, 0, 0}).solid());
  EXPECT_FALSE(w.get({0, 14, 0}).solid());
  TerrainMesh m(w);
  m.update(w, MarchingCubes());
  test::WeldedMesh wm = test::weld(m);
  double area = 0;
  for (size_t t = 0; t < wm.indices.size(); t += 3)
    area += 0.5 * glm::length(glm::cross(wm.positions[wm.indices[t + 1]] - wm.positions[wm.indices[t]],
                                         wm.positions[wm.indices[t + 2]] - wm.positions[wm.indices[t]]));
  EXPECT_NEAR(area / (4 * std::numbers::pi * 144.0), 1.0, 0.02);
  // No voxel stair steps: every vertex normal is close to the radial direction.
  for (size_t i = 0; i < wm.positions.size(); ++i)
    EXPECT_GT(glm::dot(wm.normals[i], glm::normalize(wm.positions[i] - c)), 0.95f);
}

TEST(Brush, SmoothAddRaisesABumpThatFadesToTheRadius) {
  auto w = makeWorld("flat", {64, 64, 64});
  UndoStack undo;
  float ground = surfaceY(*w, 0, 0);
  ASSERT_TRUE(sculpt(*w, undo, stroke("sphere-smooth", {0, ground, 0}, 8.0f, Operation::Add)).ok());
  float centre = surfaceY(*w, 0, 0), mid = surfaceY(*w, 4, 0), edge = surfaceY(*w, 9, 0);
  EXPECT_GT(centre - ground, 1.5f);
  EXPECT_GT(centre, mid);
  EXPECT_GT(mid, ground + 0.2f);
  EXPECT_NEAR(edge, ground, 0.05f);
}

TEST(Brush, SubtractCarvesAndTheDrillTunnelsAlongTheViewRay) {
  auto w = makeWorld("flat", {64, 64, 64});
  UndoStack undo;
  TerrainMesh m(*w);
  m.update(*w, MarchingCubes());
  Ray view{{-20, 40, 0}, glm::normalize(glm::vec3(1, -1, 0))};
  float last = 0;
  for (int i = 0; i < 8; ++i) {
    auto hit = pickTerrain(*w, m, view);
    ASSERT_TRUE(hit);
    if (i > 0) {
      EXPECT_GT(hit->distance, last + 0.5f) << "stroke " << i;
    }
    last = hit->distance;
    BrushStroke d = *brushPreset("drill");
    d.centre = hit->position;
    ASSERT_TRUE(sculpt(*w, undo, d).ok());
    m.update(*w, MarchingCubes());
  }
  EXPECT_EQ(undo.size(), 8u);
}

TEST(Brush, PaintChangesMaterialsNotShapeWithASoftEdge) {
  auto w = makeWorld("flat", {64, 64, 64});
  UndoStack undo;
  std::vector<int8_t> before(size_t(w->bounds().volume())), after(before.size());
  w->readDensities(w->bounds(), before.data());
  float g = surfaceY(*w, 0, 0);
  BrushStroke p = stroke("sphere-smooth", {0, g, 0}, 10.0f, Operation::Paint);
  p.material = id(Material::Rock);
  ASSERT_TRUE(sculpt(*w, undo, p).ok());
  w->readDensities(w->bounds(), after.data());
  EXPECT_EQ(before, after);
  int y = int(std::floor(g));
  EXPECT_EQ(w->get({0, y, 0}).material, id(Material::Rock));
  EXPECT_EQ(w->get({15, y, 0}).material, id(Material::Grass));
  // Around 70% of the radius the cosine weight is about 0.2: some voxels painted, not all.
  int painted = 0, total = 0;
  for (int a = 0; a < 360; a += 5) {
    int x = int(std::lround(7.0 * std::cos(a * 0.01745))), z = int(std::lround(7.0 * std::sin(a * 0.01745)));
    ++total;
    painted += w->get({x, y, z}).material == id(Material::Rock);
  }
  EXPECT_GT(painted, 0);
  EXPECT_LT(painted, total);
}

TEST(Brush, SmoothFlattenNoiseAndCube) {
  auto w = makeWorld("hills", {96, 64, 96}, 9);
  UndoStack undo;
  auto roughness = [&](int cx, int cz) {
    double s = 0;
    for (int z = cz - 4; z < cz + 4; ++z)
      for (int x = cx - 4; x < cx + 4; ++x) s += std::fabs(surfaceY(*w, x + 1, z) - surfaceY(*w, x, z));
    return s;
  };
  // Noise roughens, smooth calms it again.
  float g = surfaceY(*w, 10, 10);
  double r0 = roughness(10, 10);
  BrushStroke n = stroke("noise", {10, g, 10}, 10.0f, Operation::Noise);
  n.falloff = Falloff::Constant;
  ASSERT_TRUE(sculpt(*w, undo, n).ok());
  double r1 = roughness(10, 10);
  EXPECT_GT(r1, r0);
  for (int i = 0; i < 4; ++i)
    ASSERT_TRUE(sculpt(*w, undo, stroke("smooth", {10, g, 10}, 10.0f, Operation::Smooth)).ok());
  EXPECT_LT(roughness(10, 10), r1);
  // Flatten to the horizontal plane through the centre.
  float h = surfaceY(*w, -20, -20);
  BrushStroke f = stroke("flatten", {-20, h, -20}, 8.0f, Operation::Flatten);
  f.falloff = Falloff::Constant;
  ASSERT_TRUE(sculpt(*w, undo, f).ok());
  for (int dx = -4; dx <= 4; dx += 2) EXPECT_NEAR(surfaceY(*w, -20 + dx, -20), h, 0.2f);
  // A cube reaches its corners; a sphere of the same radius does not.
  World cw({{-32, -32, -32}, {32, 32, 32}});
  ASSERT_TRUE(sculpt(cw, undo, stroke("cube", {0, 0, 0}, 6.0f, Operation::Add)).ok());
  EXPECT_TRUE(cw.get({5, 5, 5}).solid());
  EXPECT_FALSE(cw.get({8, 0, 0}).solid());
}

TEST(Brush, EditsAtTheWorldBordersAreClippedAndKeepTheMinimumFacesAir) {
  World w({{-32, -32, -32}, {32, 32, 32}});
  UndoStack undo;
  auto r = sculpt(w, undo, stroke("sphere-full", {-32, -32, -32}, 10.0f, Operation::Add));
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->min, IVec3(-31));  // clipped to the editable interior
  EXPECT_TRUE(w.get({-31, -31, -31}).solid());
  EXPECT_FALSE(w.get({-32, -31, -31}).solid());
  auto far = sculpt(w, undo, stroke("sphere-full", {500, 0, 0}, 10.0f, Operation::Add));
  ASSERT_TRUE(far.ok());
  EXPECT_TRUE(far->empty());
  ASSERT_TRUE(sculpt(w, undo, stroke("sphere-full", {31, 31, 31}, 5.0f, Operation::Add)).ok());
  EXPECT_TRUE(w.get({31, 31, 31}).solid());
}

TEST(Remesh, AnEditRemeshesOnlyNearbyChunksAndStaysCrackFree) {
  auto w = makeWorld("hills", {128, 64, 128});
  TerrainMesh m(*w);
  m.update(*w, MarchingCubes());
  UndoStack undo;
  float g = surfaceY(*w, 0, 5);
  ASSERT_TRUE(sculpt(*w, undo, stroke("sphere-smooth", {0, g, 5}, 6.0f, Operation::Add)).ok());
  auto dirty = w->dirtyChunks();
  EXPECT_GE(dirty.size(), 2u);  // x = 0 is a chunk border: both sides
  EXPECT_LE(dirty.size(), 12u);
  for (ChunkCoord c : dirty) {
    EXPECT_LE(std::abs(c.x), 1);
    EXPECT_LE(std::abs(c.z), 1);
  }
  m.update(*w, MarchingCubes());
  // The border plane x = 0 between chunks (-1, y, 0) and (0, y, 0) has identical vertices.
  for (int cy = 0; cy < 2; ++cy) {
    auto onPlane = [&](ChunkCoord c) {
      std::set<std::array<float, 6>> s;
      for (const MeshVertex& v : m.mesh(*w, c).vertices)
        if (v.position.x == 0.0f)
          s.insert({v.position.x, v.position.y, v.position.z, v.normal.x, v.normal.y, v.normal.z});
      return s;
    };
    EXPECT_EQ(onPlane({-1, cy, 0}), onPlane({0, cy, 0}));
  }
}

TEST(Undo, TenThousandRandomEditsUndoAndRedoBitForBit) {
  auto w = makeWorld("hills", {128, 64, 128}, 21);
  UndoStack undo(size_t(1) << 30);
  uint64_t initial = w->contentHash();
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> ux(-70, 70), uy(-5, 70), ur(0.5f, 9.0f), us(0, 1);
  auto presets = brushPresets();
  ASSERT_EQ(presets.size(), 7u);
  int applied = 0;
  for (int i = 0; i < 10000; ++i) {
    const BrushPreset& preset = presets[rng() % presets.size()];
    BrushStroke s = presetStroke(preset);
    s.centre = {ux(rng), uy(rng), ux(rng)};  // includes negative coordinates and beyond the borders
    if (preset.fixedRadius == 0.0f) s.radius = ur(rng);
    s.strength = us(rng);
    if (s.operation == Operation::Add && rng() % 3 == 0) s.operation = Operation::Subtract;
    if (rng() % 7 == 0) s.operation = Operation::Paint;
    s.material = MaterialId(rng() % kMaterialCount);
    s.planeNormal = {us(rng) - 0.5f, 1.0f, us(rng) - 0.5f};
    s.seed = rng();
    ASSERT_TRUE(sculpt(*w, undo, s).ok());
    ++applied;
    // Now and then undo a few and redo some of them, as a user would.
    if (rng() % 50 == 0) {
      int k = int(rng() % 4);
      for (int j = 0; j < k; ++j) undo.undo(*w);
      for (int j = 0; j < k / 2; ++j) undo.redo(*w);
    }
  }
  uint64_t final = w->contentHash();
  EXPECT_NE(final, initial);
  size_t steps = undo.undoCount();
  EXPECT_GT(steps, 9000u);
  while (undo.canUndo()) undo.undo(*w);
  EXPECT_EQ(w->contentHash(), initial);
  for (size_t i = 0; i < steps; ++i) undo.redo(*w);
  EXPECT_EQ(w->contentHash(), final);
}

TEST(Undo, AStrokeOfOverlappingStampsMergesIntoOneStepThatUndoesAndRedoesExactly) {
  auto w = makeWorld("hills", {96, 64, 96}, 5);
  UndoStack undo(size_t(1) << 30);
  ASSERT_TRUE(sculpt(*w, undo, stroke("sphere-smooth", {-30, 20, 0}, 5.0f, Operation::Add)).ok());
  uint64_t beforeStroke = w->contentHash();
  uint64_t mark = undo.mark();
  // A drag: stamps overlapping each other, then one far away, a paint and a subtract over them.
  for (int i = 0; i < 6; ++i)
    ASSERT_TRUE(
        sculpt(*w, undo, stroke("sphere-smooth", {float(i) * 2.5f, 22, 0}, 6.0f, Operation::Add)).ok());
  BrushStroke paint = stroke("sphere-full", {5, 22, 0}, 7.0f, Operation::Paint);
  paint.material = 3;
  ASSERT_TRUE(sculpt(*w, undo, paint).ok());
  ASSERT_TRUE(sculpt(*w, undo, stroke("sphere-full", {20, 18, 25}, 4.0f, Operation::Subtract)).ok());
  uint64_t afterStroke = w->contentHash();
  ASSERT_EQ(undo.size(), 9u);
  size_t bytes = undo.bytes();
  undo.mergeSince(mark, "stroke");
  ASSERT_EQ(undo.size(), 2u);
  EXPECT_EQ(undo.bytes(), bytes);  // the stamps' data moved into one step, none counted twice
  EXPECT_EQ(undo.label(1), "stroke");
  EXPECT_EQ(w->contentHash(), afterStroke);  // merging changes nothing in the world
  undo.undo(*w);
  EXPECT_EQ(w->contentHash(), beforeStroke);
  undo.redo(*w);
  EXPECT_EQ(w->contentHash(), afterStroke);
  undo.undo(*w);
  undo.undo(*w);
  EXPECT_NE(w->contentHash(), beforeStroke);  // the step before the stroke is still its own
  undo.redo(*w);
  EXPECT_EQ(w->contentHash(), beforeStroke);
}

TEST(Undo, MergingNeedsTwoStepsAndNothingUndoneSinceTheMark) {
  auto w = makeWorld("flat", {64, 64, 64});
  UndoStack undo;
  uint64_t mark = undo.mark();
  ASSERT_TRUE(sculpt(*w, undo, stroke("sphere-smooth", {0, 16, 0}, 5.0f, Operation::Add)).ok());
  undo.mergeSince(mark, "one");
  EXPECT_NE(undo.label(0), "one");  // a single stamp keeps its own step
  ASSERT_TRUE(sculpt(*w, undo, stroke("sphere-smooth", {4, 16, 0}, 5.0f, Operation::Add)).ok());
  undo.undo(*w);
  undo.mergeSince(mark, "two");
  EXPECT_EQ(undo.size(), 2u);  // one of them is undone: left alone
  EXPECT_EQ(undo.undoCount(), 1u);
}

TEST(Undo, BudgetDropsTheOldestStepsFirst) {
  auto w = makeWorld("flat", {64, 64, 64});
  UndoStack undo(64 << 10);      // 64 KiB
  std::vector<uint64_t> hashes;  // after each stamp
  for (int i = 0; i < 200; ++i) {
    BrushStroke s =
        stroke("sphere-smooth", {float(i % 20) - 10, 16, float(i / 20) - 5}, 6.0f, Operation::Add);
    ASSERT_TRUE(sculpt(*w, undo, s, std::to_string(i)).ok());
    hashes.push_back(w->contentHash());
  }
  EXPECT_LE(undo.bytes(), size_t(64 << 10));
  EXPECT_LT(undo.size(), 200u);
  EXPECT_GT(undo.size(), 5u);
  // The steps kept are the newest ones, in order: stamp i is labelled "i".
  for (size_t k = 0; k < undo.size(); ++k)
    EXPECT_EQ(undo.label(k), std::to_string(200 - undo.size() + k)) << "step " << k;
  // What remains still undoes and redoes cleanly.
  uint64_t now = w->contentHash();
  size_t n = undo.undoCount();
  while (undo.canUndo()) undo.undo(*w);
  EXPECT_EQ(w->contentHash(), hashes[200 - n - 1]) << "undoing every kept step leaves the oldest dropped one";
  for (size_t i = 0; i < n; ++i) undo.redo(*w);
  EXPECT_EQ(w->contentHash(), now);
}

}  // namespace
}  // namespace oe
