// Sessions of worlds too large to generate whole: made as edits need them, drawn and picked in
// levels of detail, saved as their edits.
#include <gtest/gtest.h>
#include <tbb/task_arena.h>
#include <unistd.h>

#include <filesystem>
#include <vector>

#include "core/session/SceneSession.h"

namespace oe {
namespace {

struct LevelsSink final : SceneChangeSink {
  size_t added = 0, removed = 0, chunkReports = 0;
  std::vector<LodNode> lastAdded;
  void chunksChanged(const World&, const TerrainMesh&, std::span<const ChunkCoord>) override {
    ++chunkReports;
  }
  void instancesChanged(const InstanceSet&, ModelLibrary&, const std::set<uint32_t>&) override {}
  void levelsChanged(const LodTerrain&, const LodTerrain::Update& u) override {
    added += u.added.size();
    removed += u.removed.size();
    lastAdded = u.added;
  }
};

// 8 km by 8 km: 2^33 voxels, far past what may be generated whole.
std::unique_ptr<SceneSession> largeHills() {
  auto s = SceneSession::create("hills", {8192, 128, 8192}, 5);
  EXPECT_TRUE(s) << s.error();
  return s ? std::move(s.value()) : nullptr;
}

Ray down(float x, float z) {
  return {{x, 127.0f, z}, {0.0f, -1.0f, 0.0f}};
}

TEST(StreamedSession, ALargeWorldIsMadeOnlyWhereItIsNeeded) {
  auto s = largeHills();
  ASSERT_TRUE(s);
  ASSERT_TRUE(s->streamed());
  EXPECT_EQ(s->world().stats().denseChunks, 0u) << "nothing is generated when it is created";
  LevelsSink sink;
  s->stream({{0.0f, 110.0f, 0.0f}, {}, std::numeric_limits<double>::infinity()}, sink);
  EXPECT_GT(sink.added, 100u);
  EXPECT_EQ(s->streamedTerrain()->pending(), 0u);
  EXPECT_EQ(s->world().stats().denseChunks, 0u) << "drawing reads the generator, not the world";
}

TEST(StreamedSession, PicksOnCoarseLevelsAreMovedOntoTheFullDetailSurface) {
  auto s = largeHills();
  ASSERT_TRUE(s);
  LevelsSink sink;
  glm::vec3 eye(0.0f, 110.0f, 0.0f);
  s->stream({eye, {}, std::numeric_limits<double>::infinity()}, sink);
  // Near the eye the drawn level is full detail; the field's own crossing agrees with it.
  auto near = s->pickAsDrawn(down(10.0f, 12.0f));
  ASSERT_TRUE(near);
  EXPECT_EQ(near->level, 0);
  // 3 km away only a coarse level is drawn: the pick lands on the full-detail surface.
  glm::vec3 far(3000.0f, 0.0f, 200.0f);
  auto coarse = s->pickAsDrawn(down(far.x, far.z));
  ASSERT_TRUE(coarse);
  EXPECT_GT(coarse->level, 2);
  auto fine = s->pick(down(far.x, far.z));
  ASSERT_TRUE(fine);
  EXPECT_EQ(fine->level, 0);
  EXPECT_LT(std::abs(fine->position.y - coarse->position.y), float(2 << coarse->level));
  // The voxels just above are air and those just below solid.
  IVec3 p(glm::floor(fine->position));
  EXPECT_FALSE(s->world().get(p + IVec3(0, 2, 0)).solid());
  EXPECT_TRUE(s->world().get(p - IVec3(0, 2, 0)).solid());
  EXPECT_GT(fine->normal.y, 0.3f);
}

TEST(StreamedSession, AnEditFarAwayIsDrawnAtItsLevelSavedAsItsChunksAndReopened) {
  auto s = largeHills();
  ASSERT_TRUE(s);
  LevelsSink sink;
  glm::vec3 eye(0.0f, 110.0f, 0.0f);
  s->stream({eye, {}, std::numeric_limits<double>::infinity()}, sink);
  glm::vec3 far(2500.0f, 0.0f, -1500.0f);
  auto before = s->pick(down(far.x, far.z));
  ASSERT_TRUE(before);
  BrushStroke add;
  add.centre = before->position;
  add.radius = 12.0f;
  ASSERT_TRUE(s->sculpt(add));
  size_t edited = s->world().editedChunkCount();
  EXPECT_GT(edited, 0u);
  EXPECT_LT(edited, 64u);
  // The levels' meshes over the edit are remade in the next slice, and show the mound.
  s->publishChanges(sink);
  sink.lastAdded.clear();
  s->stream({eye, {}, std::numeric_limits<double>::infinity()}, sink);
  bool remade = false;
  for (const LodNode& n : sink.lastAdded)
    remade |= far.x >= float(n.minX()) && far.x < float(n.minX() + n.width()) && far.z >= float(n.minZ()) &&
              far.z < float(n.minZ() + n.width());
  EXPECT_TRUE(remade);
  // A mound 200 m away, drawn at a level of 2-voxel cells, shows there (one 2.9 km away is
  // smaller than its level's cells, which sample the edits at points).
  glm::vec3 mid(180.0f, 0.0f, -120.0f);
  auto flat = s->pick(down(mid.x, mid.z));
  ASSERT_TRUE(flat);
  add.centre = flat->position;
  ASSERT_TRUE(s->sculpt(add));
  s->stream({eye, {}, std::numeric_limits<double>::infinity()}, sink);
  auto mound = s->pickAsDrawn(down(mid.x, mid.z));
  ASSERT_TRUE(mound);
  EXPECT_GT(mound->level, 0);
  auto full = s->pick(down(mid.x, mid.z));
  ASSERT_TRUE(full);
  EXPECT_GT(full->position.y, flat->position.y + 2.0f);
  EXPECT_NEAR(mound->position.y, full->position.y, 1.0f);
  edited = s->world().editedChunkCount();

  // Saved, the file holds the edited chunks and the generator; reopened, the edit is there.
  namespace fs = std::filesystem;
  std::string dir = ::testing::TempDir() + "oe-streamed-" + std::to_string(::getpid());
  fs::create_directories(dir);
  std::string path = dir + "/large.oescene";
  ASSERT_TRUE(s->saveAs(path));
  EXPECT_LT(fs::file_size(path), 2u << 20);
  auto again = SceneSession::open(path);
  ASSERT_TRUE(again) << again.error();
  ASSERT_TRUE(again.value()->streamed());
  EXPECT_EQ(again.value()->world().editedChunkCount(), edited);
  auto hit = again.value()->pick(down(far.x, far.z));
  ASSERT_TRUE(hit);
  EXPECT_NEAR(hit->position.y, s->pick(down(far.x, far.z))->position.y, 1e-3f);
  // Undo in the first session gives the ground back.
  ASSERT_TRUE(s->undo());
  ASSERT_TRUE(s->undo());
  auto undone = s->pick(down(far.x, far.z));
  ASSERT_TRUE(undone);
  EXPECT_NEAR(undone->position.y, before->position.y, 1e-3f);
  fs::remove_all(dir);
}

// Edits remake only the meshes whose samples they reach: afterwards every level's meshes are those
// a terrain made afresh from the edited world has, near the camera and far, at node corners and
// across chunk borders, the first edit of a chunk and later ones, undo too.
TEST(StreamedSession, EditedLevelsAreThoseMadeAfresh) {
  auto s = largeHills();
  ASSERT_TRUE(s);
  // Not simplified: an edit leaves the rows it remakes whole, which a fresh terrain simplifies.
  LodSettings whole;
  whole.simplifyLevel0 = whole.simplifyCells = 0.0f;
  s->setLodSettings(whole);
  LevelsSink sink;
  glm::vec3 eye(10.0f, 110.0f, 10.0f);
  const double all = std::numeric_limits<double>::infinity();
  s->stream({eye, {}, all}, sink);
  BrushStroke stroke = *brushPreset("sphere-smooth");
  stroke.radius = 8.0f;
  const float places[][2] = {{12, 14},   {31, 33},   {64, 64},  {40, 70},  {31, 33},
                             {-96, 128}, {300, -20}, {700, 90}, {1600, 0}, {64, 64}};
  int strokes = 0;
  for (auto [x, z] : places) {
    auto hit = s->pick(down(x, z));
    ASSERT_TRUE(hit);
    stroke.centre = hit->position;
    const Operation ops[] = {Operation::Add, Operation::Subtract, Operation::Paint, Operation::Smooth};
    stroke.operation = ops[strokes % 4];
    stroke.material = 2;
    ASSERT_TRUE(s->sculpt(stroke));
    s->publishChanges(sink);
    if (strokes % 2 == 0) {
      s->stream({eye, {}, all}, sink);
    } else {  // as the editor streams: on a worker, the next stroke perhaps while it works
      StreamView bg{eye, {}, 0.0};
      bg.background = true;
      s->stream(bg, sink);
      if (strokes % 4 == 1)
        while (!s->streamedTerrain()->complete()) s->stream(bg, sink);
    }
    ++strokes;
  }
  // Two small strokes at opposite corners of one chunk, at coarse levels: the chunk's edited part
  // grows to their union, beyond either stroke's own box.
  stroke.radius = 2.0f;
  stroke.operation = Operation::Add;
  for (int dx : {160, 288, 544})
    for (auto [x, z] : {std::pair{28.0f, 38.0f}, std::pair{6.0f, 60.0f}}) {
      auto hit = s->pick(down(float(dx) + x, z));
      ASSERT_TRUE(hit);
      stroke.centre = hit->position;
      ASSERT_TRUE(s->sculpt(stroke));
      s->publishChanges(sink);
      s->stream({eye, {}, all}, sink);
    }
  ASSERT_TRUE(s->undo());
  s->publishChanges(sink);
  s->stream({eye, {}, all}, sink);
  const StreamedTerrain& st = *s->streamedTerrain();
  EXPECT_EQ(st.levels().staleCount(), 0u);
  LevelSource source(&st.generator(), s->world().bounds(), &s->world());
  LodTerrain fresh(source, st.levels().settings());
  fresh.update(eye);
  ASSERT_EQ(fresh.meshes().size(), st.levels().meshes().size());
  size_t differing = 0;
  for (const auto& [n, want] : fresh.meshes()) {
    const ChunkMesh& got = st.levels().meshes().at(n);
    bool same = got.indices == want.indices && got.vertices.size() == want.vertices.size();
    for (size_t i = 0; same && i < got.vertices.size(); ++i)
      same = got.vertices[i].position == want.vertices[i].position &&
             got.vertices[i].material == want.vertices[i].material;
    differing += !same;
  }
  EXPECT_EQ(differing, 0u);
}

TEST(StreamedTerrain, ResidentChunksStayWithinTheirBudgetAndComeBackTheSame) {
  Box b = presetBounds("hills", {8192, 128, 8192});
  auto gen = makeGenerator("hills", 5, b, nullptr);
  World world(b);
  for (size_t i = 0; i < world.chunkCount(); ++i) world.markGenerated(world.chunkAt(i));
  const size_t budgetChunks = 256;
  StreamedTerrain t(world, *gen, budgetChunks * 2 * size_t(kChunkVoxels));
  Box first{{100, 0, 100}, {110, 128, 110}};
  std::vector<int8_t> want(size_t(first.volume()));
  t.makeResident(first);
  world.readDensities(first, want.data());
  ChunkCoord c = chunkOf(first.min);
  EXPECT_TRUE(t.isResident(c));
  for (int k = 0; k < 40; ++k) {  // columns far apart: 4 chunks each
    IVec3 lo(-4000 + 150 * k, 0, 3000);
    t.makeResident({lo, lo + IVec3(64, 128, 64)});
    EXPECT_LE(t.residentCount(), budgetChunks);
  }
  EXPECT_FALSE(t.isResident(c)) << "the oldest went";
  EXPECT_LE(world.stats().denseChunks, budgetChunks);
  t.makeResident(first);
  std::vector<int8_t> got(want.size());
  world.readDensities(first, got.data());
  EXPECT_EQ(got, want);
  // An edited chunk is never evicted.
  world.set(first.min + IVec3(1), Voxel{kDensitySolid, 1});
  for (int k = 0; k < 40; ++k) {
    IVec3 lo(-4000 + 150 * k, 0, -3000);
    t.makeResident({lo, lo + IVec3(64, 128, 64)});
  }
  EXPECT_EQ(world.get(first.min + IVec3(1)).density, kDensitySolid);
  EXPECT_FALSE(world.chunk(c)->isUniform()) << "its other voxels are kept too";
}

void slicedStreaming() {
  auto s = largeHills();
  ASSERT_TRUE(s);
  LevelsSink sink;
  glm::vec3 eye(0.0f, 110.0f, 0.0f);
  s->stream({eye, {}, 0.0}, sink);  // one batch
  ASSERT_GT(sink.added, 0u);
  EXPECT_GT(s->streamedTerrain()->pending(), 0u);
  for (const LodNode& n : sink.lastAdded) EXPECT_LE(n.level, 1) << "the first nodes made are the nearest";
  int slices = 1;
  while (s->streamedTerrain()->pending() > 0 && slices < 2000) s->stream({eye, {}, 0.0}, sink), ++slices;
  EXPECT_EQ(s->streamedTerrain()->pending(), 0u);
  EXPECT_GT(slices, 10);
}

TEST(StreamedSession, SlicedStreamingShowsTheNearestGroundFirst) {
  tbb::task_arena two(2);  // batches of one node per thread: as many threads as this VM has
  two.execute([] { slicedStreaming(); });
}

}  // namespace
}  // namespace oe
