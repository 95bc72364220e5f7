// Placing, scattering, erasing and re-snapping models, and undoing all of it.
#include <gtest/gtest.h>

#include <cmath>

#include <glm/geometric.hpp>

#include "MeshTestUtil.h"
#include "core/edit/BrushStroke.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/TerrainMesh.h"
#include "core/pick/TerrainPick.h"
#include "core/scene/GroundProbe.h"
#include "core/scene/Model.h"
#include "core/scene/Placement.h"
#include "core/scene/Resnap.h"
#include "core/voxel/Materials.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {

using test::makeWorld;

struct Fixture {
  std::unique_ptr<World> world;
  InstanceSet instances;
  Catalog catalog = Catalog::builtIn();
  UndoStack undo;
  SceneRefs refs() { return {*world, instances, catalog, undo}; }
  uint32_t type(const char* name) { return *catalog.indexOf(name); }
};

glm::vec3 centreOf(const World& w) {
  glm::vec3 c = 0.5f * (glm::vec3(w.bounds().min) + glm::vec3(w.bounds().max));
  c.y = test::surfaceY(w, int(c.x), int(c.z));
  return c;
}

TEST(Placement, GroundProbeAgreesWithTheMeshedSurface) {
  auto w = makeWorld("hills", {96, 64, 96});
  TerrainMesh mesh(*w);
  mesh.update(*w, MarchingCubes());
  int checked = 0;
  for (float x = 10.3f; x < 86; x += 7.1f)
    for (float z = 9.7f; z < 86; z += 6.9f) {
      Ray down{{x, 63.0f, z}, {0, -1, 0}};
      auto pick = pickTerrain(*w, mesh, down, 200.0f);
      if (!pick) continue;
      auto g = probeGround(*w, x, z, pick->position.y, pick->position.y - 3, pick->position.y + 3);
      ASSERT_TRUE(g) << x << "," << z;
      EXPECT_NEAR(g->point.y, pick->position.y, 0.35f) << x << "," << z;
      EXPECT_GT(glm::dot(g->normal, pick->normal), 0.8f);
      ++checked;
    }
  EXPECT_GT(checked, 50);
  EXPECT_FALSE(probeGround(*w, NAN, 5, 5, 0, 10));
  EXPECT_FALSE(probeGround(*w, 1e9f, 5, 5, 0, 10));
}

TEST(Placement, PlaceFacesAwayFromTheViewerOrAlongTheNormal) {
  Fixture f;
  f.world = makeWorld("flat", {64, 64, 64});
  glm::vec3 c = centreOf(*f.world);
  glm::vec3 view = glm::normalize(glm::vec3(0.6f, -0.5f, -0.8f));
  auto id = placeModel(f.refs(), {f.type("stag"), c, {0, 1, 0}, view, 7});
  ASSERT_TRUE(id) << id.error();
  const Instance* stag = f.instances.find(id.value());
  ASSERT_TRUE(stag);
  glm::vec3 forward = stag->rotation * glm::vec3(0, 0, 1);
  glm::vec3 viewXZ = glm::normalize(glm::vec3(view.x, 0, view.z));
  EXPECT_GT(glm::dot(forward, viewXZ), 0.999f);
  EXPECT_NEAR(glm::length(stag->position - c), 0.0f, 1e-5f);

  glm::vec3 slope = glm::normalize(glm::vec3(0.5f, 1.0f, 0.2f));
  auto rock = placeModel(f.refs(), {f.type("grass"), c + glm::vec3(3, 0, 0), slope, view, 8});
  ASSERT_TRUE(rock);
  EXPECT_GT(glm::dot(f.instances.find(rock.value())->rotation * glm::vec3(0, 1, 0), slope), 0.999f);
  auto tree = placeModel(f.refs(), {f.type("broadleaf"), c + glm::vec3(-6, 0, 0), slope, view, 9});
  ASSERT_TRUE(tree);
  // Trees stay (nearly) upright on slopes: only their small random tilt.
  EXPECT_GT((f.instances.find(tree.value())->rotation * glm::vec3(0, 1, 0)).y, std::cos(glm::radians(3.01f)));

  // Same seed, same instance; bad input refused without a change.
  EXPECT_EQ(makeInstance(f.catalog[2], 2, c, {0, 1, 0}, view, 11),
            makeInstance(f.catalog[2], 2, c, {0, 1, 0}, view, 11));
  size_t before = f.instances.size();
  EXPECT_FALSE(placeModel(f.refs(), {9999, c, {0, 1, 0}, view, 1}));
  EXPECT_FALSE(placeModel(f.refs(), {0, {NAN, 0, 0}, {0, 1, 0}, view, 1}));
  EXPECT_FALSE(placeModel(f.refs(), {0, {-1e6f, 0, 0}, {0, 1, 0}, view, 1}));
  EXPECT_EQ(f.instances.size(), before);
}

TEST(Placement, ScatterIsDeterministicAndKeepsItsSpacing) {
  auto run = [](uint32_t seed) {
    Fixture f;
    f.world = makeWorld("hills", {96, 64, 96});
    ScatterParams p;
    p.type = f.type("bush");
    p.centre = centreOf(*f.world);
    p.radius = 30;
    p.density = 0.2f;
    p.spacing = 2.0f;
    p.seed = seed;
    auto n = scatter(f.refs(), p);
    EXPECT_TRUE(n) << n.error();
    return std::vector<Instance>(f.instances.all().begin(), f.instances.all().end());
  };
  auto a = run(5), b = run(5), c = run(6);
  ASSERT_GT(a.size(), 100u);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  for (size_t i = 0; i < a.size(); ++i)
    for (size_t j = i + 1; j < a.size(); ++j) {
      glm::vec2 d(a[i].position.x - a[j].position.x, a[i].position.z - a[j].position.z);
      // Bushes have a 0.8 m footprint: 1.6 m apart at least, and the 2 m spacing.
      ASSERT_GE(glm::length(d), 2.0f - 1e-4f) << i << " " << j;
    }
}

// Where all the ground qualifies and the spacing leaves room, the brush places what its density
// asks for over the disc, no more and no fewer; a denser request than the spacing allows stops
// short of it, never over.
TEST(Placement, ScatterMeetsTheRequestedDensityOnOpenGround) {
  for (float density : {0.02f, 0.1f, 0.4f}) {
    Fixture f;
    f.world = makeWorld("flat", {128, 64, 128});
    ScatterParams p;
    p.type = f.type("grass");
    p.centre = centreOf(*f.world);
    p.radius = 20;
    p.density = density;
    p.spacing = 0.5f;
    auto n = scatter(f.refs(), p);
    ASSERT_TRUE(n) << n.error();
    size_t wanted = size_t(std::lround(density * 3.14159265 * 400.0));
    EXPECT_EQ(n.value(), wanted) << "density " << density;
    EXPECT_EQ(f.instances.size(), wanted);
    for (const Instance& i : f.instances.all())
      EXPECT_LE(glm::length(glm::vec2(i.position.x - p.centre.x, i.position.z - p.centre.z)), p.radius + 1e-3f);
  }
  Fixture f;
  f.world = makeWorld("flat", {128, 64, 128});
  ScatterParams p;
  p.type = f.type("grass");
  p.centre = centreOf(*f.world);
  p.radius = 10;
  p.density = 5.0f;  // 1571 asked for; 1 m spacing fits about 360
  p.spacing = 1.0f;
  auto n = scatter(f.refs(), p);
  ASSERT_TRUE(n) << n.error();
  EXPECT_GT(n.value(), 150u);
  EXPECT_LT(n.value(), 500u);
}

TEST(Placement, ScatterRespectsSlopeHeightAndMaterialFilters) {
  Fixture f;
  f.world = makeWorld("default", {160, 96, 160});
  glm::vec3 c = centreOf(*f.world);
  ScatterParams p;
  p.type = f.type("grass");
  p.centre = c;
  p.radius = 60;
  p.density = 0.3f;
  p.spacing = 0.8f;
  p.slopeMaxDegrees = 15;
  p.heightMin = c.y - 8;
  p.heightMax = c.y + 6;
  p.materialMask = 1u << id(Material::Grass);
  auto n = scatter(f.refs(), p);
  ASSERT_TRUE(n) << n.error();
  ASSERT_GT(n.value(), 200u);
  for (const Instance& i : f.instances.all()) {
    auto g = probeGround(*f.world, i.position.x, i.position.z, i.position.y, i.position.y - 0.5f,
                         i.position.y + 0.5f);
    ASSERT_TRUE(g);
    EXPECT_NEAR(g->point.y, i.position.y, 1e-3f);
    EXPECT_LE(std::acos(std::min(g->normal.y, 1.0f)), glm::radians(15.0f) + 1e-3f);
    EXPECT_GE(i.position.y, p.heightMin);
    EXPECT_LE(i.position.y, p.heightMax);
    EXPECT_EQ(g->material, id(Material::Grass));
  }
  // Without the filters more ground qualifies.
  Fixture g;
  g.world = makeWorld("default", {160, 96, 160});
  p.slopeMaxDegrees = 90;
  p.heightMin = -1e9f, p.heightMax = 1e9f;
  p.materialMask = 0;
  EXPECT_GT(scatter(g.refs(), p).value(), n.value());
  // Bad parameters change nothing.
  size_t before = f.instances.size();
  ScatterParams bad = p;
  bad.radius = NAN;
  EXPECT_FALSE(scatter(f.refs(), bad));
  bad = p;
  bad.density = 1e6f;
  EXPECT_FALSE(scatter(f.refs(), bad));
  bad = p;
  bad.slopeMinDegrees = 50, bad.slopeMaxDegrees = 10;
  EXPECT_FALSE(scatter(f.refs(), bad));
  EXPECT_EQ(f.instances.size(), before);
}

TEST(Placement, EraseRemovesWhatIsInsideTheBrushAndUndoBringsItBack) {
  Fixture f;
  f.world = makeWorld("flat", {96, 64, 96});
  glm::vec3 c = centreOf(*f.world);
  ScatterParams p;
  p.centre = c;
  p.radius = 30;
  p.type = f.type("grass");
  p.density = 0.5f;
  p.spacing = 0.7f;
  ASSERT_TRUE(scatter(f.refs(), p));
  p.type = f.type("flowers");
  p.seed = 2;
  p.density = 0.2f;
  ASSERT_TRUE(scatter(f.refs(), p));
  auto all = std::vector<Instance>(f.instances.all().begin(), f.instances.all().end());
  glm::vec3 e = c + glm::vec3(5, 0, -4);
  size_t inside = 0, insideFlowers = 0;
  for (const Instance& i : all)
    if (glm::length(i.position - e) <= 9.0f) ++inside, insideFlowers += i.type == f.type("flowers");
  ASSERT_GT(insideFlowers, 5u);
  auto n = eraseInstances(f.refs(), {e, 9.0f, f.type("flowers")});
  ASSERT_TRUE(n);
  EXPECT_EQ(n.value(), insideFlowers);
  n = eraseInstances(f.refs(), {e, 9.0f, std::nullopt});
  EXPECT_EQ(n.value(), inside - insideFlowers);
  EXPECT_EQ(f.instances.size(), all.size() - inside);
  f.instances.forEachNear(e, 9.0f, 9.0f,
                          [&](const Instance& i) { EXPECT_GT(glm::length(i.position - e), 9.0f); });

  // Undo both erases, then both scatters; redo all four.
  EXPECT_EQ(f.undo.size(), 4u);
  undoScene(f.refs());
  undoScene(f.refs());
  EXPECT_EQ(f.instances.size(), all.size());
  for (const Instance& i : all) EXPECT_EQ(*f.instances.find(i.id), i);
  undoScene(f.refs());
  undoScene(f.refs());
  EXPECT_EQ(f.instances.size(), 0u);
  for (int i = 0; i < 4; ++i) redoScene(f.refs());
  EXPECT_EQ(f.instances.size(), all.size() - inside);
  EXPECT_FALSE(eraseInstances(f.refs(), {e, -1.0f, std::nullopt}));
}

TEST(Placement, InstancesFollowTheGroundWhenItIsSculpted) {
  Fixture f;
  f.world = makeWorld("flat", {96, 64, 96});
  glm::vec3 c = centreOf(*f.world);
  ScatterParams p;
  p.type = f.type("bush");
  p.centre = c;
  p.radius = 20;
  p.density = 0.3f;
  ASSERT_TRUE(scatter(f.refs(), p));
  auto before = std::vector<Instance>(f.instances.all().begin(), f.instances.all().end());
  ASSERT_GT(before.size(), 40u);

  // Raise a hill and dig a pit under some of them.
  BrushStroke hill = *brushPreset("sphere-smooth");
  hill.centre = c + glm::vec3(-6, 0, 0);
  hill.radius = 8;
  auto r = sculptScene(f.refs(), hill);
  ASSERT_TRUE(r) << r.error();
  BrushStroke pit = *brushPreset("sphere-full");
  pit.operation = Operation::Subtract;
  pit.centre = c + glm::vec3(8, 0, 3);
  pit.radius = 5;
  auto r2 = sculptScene(f.refs(), pit);
  ASSERT_TRUE(r2);
  EXPECT_GT(r.value().moved + r2.value().moved, 5u);

  TerrainMesh mesh(*f.world);
  mesh.update(*f.world, MarchingCubes());
  for (const Instance& i : f.instances.all()) {
    auto hit = pickTerrain(*f.world, mesh, Ray{i.position + glm::vec3(0, 2.0f, 0), {0, -1, 0}}, 20.0f);
    ASSERT_TRUE(hit) << i.id;
    EXPECT_NEAR(hit->position.y, i.position.y, 0.35f) << i.id;  // on the meshed surface
  }
  // The bushes on the hill went up; those in the pit went down.
  int up = 0, down = 0;
  for (const Instance& b : before)
    if (const Instance* now = f.instances.find(b.id))
      up += now->position.y > b.position.y + 0.5f, down += now->position.y < b.position.y - 0.5f;
  EXPECT_GT(up, 2);
  EXPECT_GT(down, 2);
  // Undo puts terrain and instances back as one step each.
  undoScene(f.refs());
  undoScene(f.refs());
  EXPECT_EQ(f.instances.size(), before.size());
  for (const Instance& b : before) EXPECT_EQ(*f.instances.find(b.id), b);
}

TEST(Placement, OneMergedStrokeOfScatterSculptAndEraseUndoesAndRedoesAsOneStep) {
  Fixture f;
  f.world = makeWorld("flat", {96, 64, 96});
  glm::vec3 c = centreOf(*f.world);
  uint64_t ground = f.world->contentHash();
  uint64_t mark = f.undo.mark();
  ScatterParams p;
  p.type = f.type("bush");
  p.centre = c;
  p.radius = 16;
  p.density = 0.3f;
  ASSERT_TRUE(scatter(f.refs(), p));
  BrushStroke hill = *brushPreset("sphere-smooth");
  hill.centre = c + glm::vec3(-4, 0, 0);
  hill.radius = 8;
  ASSERT_TRUE(sculptScene(f.refs(), hill));  // moves bushes: their moves are in this stamp
  ASSERT_TRUE(eraseInstances(f.refs(), {c + glm::vec3(6, 0, 0), 4.0f, std::nullopt}));
  auto after = std::vector<Instance>(f.instances.all().begin(), f.instances.all().end());
  uint64_t sculpted = f.world->contentHash();
  ASSERT_GT(after.size(), 20u);
  size_t bytes = f.undo.bytes();
  f.undo.mergeSince(mark, "stroke");
  EXPECT_EQ(f.undo.bytes(), bytes);
  ASSERT_EQ(f.undo.size(), 1u);
  undoScene(f.refs());
  EXPECT_EQ(f.instances.size(), 0u);
  EXPECT_EQ(f.world->contentHash(), ground);
  redoScene(f.refs());
  EXPECT_EQ(f.world->contentHash(), sculpted);
  ASSERT_EQ(f.instances.size(), after.size());
  for (const Instance& a : after) EXPECT_EQ(*f.instances.find(a.id), a);
}

TEST(Placement, InstancesLeftFloatingOverAVoidAreRemovedInTheSameUndoStep) {
  // A thin rock shelf over a deep void: dig the shelf away under a stag.
  Fixture f;
  Box b{{0, 0, 0}, {64, 64, 64}};
  f.world = std::make_unique<World>(b);
  for (int z = 1; z < 63; ++z)
    for (int x = 1; x < 63; ++x) {
      for (int y = 1; y < 4; ++y) f.world->set({x, y, z}, {kDensitySolid, id(Material::Rock)});
      for (int y = 30; y < 33; ++y)
        f.world->set({x, y, z}, {int8_t(y == 32 ? 8 : kDensitySolid), id(Material::Rock)});
    }
  auto g = probeGround(*f.world, 32.2f, 32.3f, 33.0f, 20.0f, 40.0f);
  ASSERT_TRUE(g);
  auto stag = placeModel(f.refs(), {f.type("stag"), g->point, g->normal, {0, 0, 1}, 1});
  auto far = placeModel(f.refs(), {f.type("stag"), g->point + glm::vec3(20, 0, 0), g->normal, {0, 0, 1}, 2});
  ASSERT_TRUE(stag && far);
  BrushStroke dig = *brushPreset("sphere-full");
  dig.operation = Operation::Subtract;
  dig.centre = g->point;
  dig.radius = 6;
  uint64_t undug = f.world->contentHash();
  const Instance stagBefore = *f.instances.find(stag.value());
  auto r = sculptScene(f.refs(), dig);
  ASSERT_TRUE(r);
  EXPECT_EQ(r.value().removed, 1u);
  EXPECT_FALSE(f.instances.find(stag.value()));
  EXPECT_TRUE(f.instances.find(far.value()));
  uint64_t dug = f.world->contentHash();
  EXPECT_NE(dug, undug);
  undoScene(f.refs());
  ASSERT_TRUE(f.instances.find(stag.value()));
  EXPECT_EQ(f.instances.find(stag.value())->position, stagBefore.position)
      << "the stag stands where it stood";
  EXPECT_EQ(f.world->contentHash(), undug) << "undo restores the voxels bit for bit";
  redoScene(f.refs());
  EXPECT_FALSE(f.instances.find(stag.value()));
  EXPECT_EQ(f.world->contentHash(), dug);
}

TEST(Placement, LeafCutOffIsABernoulliDrawPerCard) {
  int kept = 0, n = 20000;
  for (int card = 1; card <= n; ++card) kept += keepLeafCard(12345u, uint32_t(card), 0.3f);
  EXPECT_NEAR(double(kept) / n, 0.7, 0.02);
  EXPECT_TRUE(keepLeafCard(1, 0, 1.0f));  // card 0 is not a leaf card
  for (int card = 1; card < 100; ++card) {
    EXPECT_TRUE(keepLeafCard(7, uint32_t(card), 0.0f));
    EXPECT_FALSE(keepLeafCard(7, uint32_t(card), 1.0f));
  }
  // Different instances drop different cards.
  int differ = 0;
  for (int card = 1; card <= 200; ++card)
    differ += keepLeafCard(1, uint32_t(card), 0.5f) != keepLeafCard(2, uint32_t(card), 0.5f);
  EXPECT_GT(differ, 60);
  EXPECT_EQ(leafCardHash(42, 7), leafCardHash(42, 7));
}

}  // namespace
}  // namespace oe
