// SceneSession headless: what it reports to a change sink, picking on the edited surface, and
// the history of strokes, models, undo and redo.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <set>
#include <vector>

#include "core/session/SceneSession.h"

namespace oe {
namespace {

// Records what the session reports, as a renderer would consume it.
struct RecordingSink final : SceneChangeSink {
  std::vector<std::vector<ChunkCoord>> chunkReports;
  std::vector<std::set<uint32_t>> typeReports;
  size_t meshedTriangles = 0;
  void chunksChanged(const World& world, const TerrainMesh& mesh,
                     std::span<const ChunkCoord> chunks) override {
    chunkReports.emplace_back(chunks.begin(), chunks.end());
    for (ChunkCoord c : chunks) meshedTriangles += mesh.mesh(world, c).indices.size() / 3;
  }
  void instancesChanged(const InstanceSet&, ModelLibrary&, const std::set<uint32_t>& types) override {
    typeReports.push_back(types);
  }
};

std::unique_ptr<SceneSession> flatSession() {
  auto s = SceneSession::create("flat", {96, 64, 96}, 1);
  EXPECT_TRUE(s) << s.error();
  return std::move(s.value());
}

BrushStroke addAt(glm::vec3 c, float radius = 6.0f) {
  BrushStroke s = *brushPreset("sphere-full");
  s.centre = c;
  s.radius = radius;
  return s;
}

TEST(SceneSession, TheFirstReportHoldsEveryMeshedChunkAndLaterOnesOnlyWhatChanged) {
  auto s = flatSession();
  RecordingSink sink;
  s->publishChanges(sink);
  ASSERT_EQ(sink.chunkReports.size(), 1u);
  size_t meshed = sink.chunkReports[0].size();
  EXPECT_GT(meshed, 4u);
  EXPECT_GT(sink.meshedTriangles, 0u);
  s->publishChanges(sink);  // nothing changed: nothing reported
  EXPECT_EQ(sink.chunkReports.size(), 1u);
  ASSERT_TRUE(s->sculpt(addAt({0, 16, 0})));
  s->publishChanges(sink);
  ASSERT_EQ(sink.chunkReports.size(), 2u);
  EXPECT_GE(sink.chunkReports[1].size(), 1u);
  EXPECT_LT(sink.chunkReports[1].size(), meshed);
  EXPECT_TRUE(sink.typeReports.empty());  // no models stood there
}

TEST(SceneSession, PlacedModelsAreReportedByType) {
  auto s = flatSession();
  RecordingSink sink;
  s->publishChanges(sink);
  uint32_t stag = *s->catalog().indexOf("stag"), grass = *s->catalog().indexOf("grass");
  ASSERT_TRUE(s->place({stag, {0, 16.5f, 0}}));
  ScatterParams p;
  p.type = grass;
  p.centre = {20, 16.5f, 20};
  p.radius = 6;
  ASSERT_TRUE(s->scatterModels(p));
  s->publishChanges(sink);
  ASSERT_EQ(sink.typeReports.size(), 1u);
  EXPECT_EQ(sink.typeReports[0], (std::set<uint32_t>{stag, grass}));
  ASSERT_TRUE(s->undo());  // the scatter
  s->publishChanges(sink);
  ASSERT_EQ(sink.typeReports.size(), 2u);
  EXPECT_EQ(sink.typeReports[1], std::set<uint32_t>{grass});
}

TEST(SceneSession, PickingSeesTheSurfaceAsEditedBeforeItIsPublished) {
  auto s = flatSession();
  Ray down{{30, 60, 30}, {0, -1, 0}};
  auto before = s->pick(down);
  ASSERT_TRUE(before);
  ASSERT_TRUE(s->sculpt(addAt({30, before->position.y, 30}, 8.0f)));
  auto after = s->pick(down);
  ASSERT_TRUE(after);
  EXPECT_GT(after->position.y, before->position.y + 4.0f);
  // The same chunks edited again after the pick: the sink hears of each once (the pick's remesh
  // and the later one are merged).
  ASSERT_TRUE(s->sculpt(addAt({30, after->position.y, 30}, 8.0f)));
  RecordingSink sink;
  s->publishChanges(sink);
  ASSERT_EQ(sink.chunkReports.size(), 1u);
  std::vector<ChunkCoord> reported = sink.chunkReports[0];
  EXPECT_GE(reported.size(), 1u);
  std::sort(reported.begin(), reported.end());
  EXPECT_EQ(std::adjacent_find(reported.begin(), reported.end()), reported.end()) << "a chunk reported twice";
  // pickAsDrawn sees the published surface and changes nothing.
  auto drawn = s->pickAsDrawn(down);
  ASSERT_TRUE(drawn);
  EXPECT_GT(drawn->position.y, after->position.y);
}

TEST(SceneSession, UndoAndRedoRestoreTerrainAndModelsTogether) {
  auto s = flatSession();
  uint64_t flat = s->world().contentHash();
  uint32_t stag = *s->catalog().indexOf("stag");
  ASSERT_TRUE(s->place({stag, {0, 16.5f, 0}}));
  float standing = s->instances().all().begin()->position.y;
  ASSERT_TRUE(s->sculpt(addAt({0, 14, 0}, 8.0f)));  // the ground rises under the stag
  uint64_t raised = s->world().contentHash();
  ASSERT_NE(raised, flat);
  float lifted = s->instances().all().begin()->position.y;
  EXPECT_GT(lifted, standing + 1.0f);
  EXPECT_TRUE(s->modified());
  ASSERT_TRUE(s->undo());
  EXPECT_EQ(s->world().contentHash(), flat);
  EXPECT_FLOAT_EQ(s->instances().all().begin()->position.y, standing);
  ASSERT_TRUE(s->undo());
  EXPECT_EQ(s->instances().size(), 0u);
  EXPECT_FALSE(s->undo());
  ASSERT_TRUE(s->redo() && s->redo());
  EXPECT_EQ(s->world().contentHash(), raised);
  EXPECT_FLOAT_EQ(s->instances().all().begin()->position.y, lifted);
  EXPECT_FALSE(s->redo());
}

TEST(SceneSession, AStrokeMayBeNamedForItsHistory) {
  auto s = flatSession();
  ASSERT_TRUE(s->sculpt(addAt({0, 16, 0}), "entry 1"));
  ASSERT_TRUE(s->sculpt(addAt({20, 16, 0})));
  EXPECT_EQ(s->undoStack().label(0), "entry 1");
  EXPECT_EQ(s->undoStack().label(1), strokeLabel(Operation::Add));
  EXPECT_FALSE(s->sculpt([] {
    BrushStroke bad = addAt({0, 16, 0});
    bad.radius = -1;
    return bad;
  }()));
  EXPECT_EQ(s->undoStack().size(), 2u);
}

}  // namespace
}  // namespace oe

namespace oe {
namespace {

// A preset scene is stored as its preset plus the edited chunks through every way a session
// writes it: Save As, Save in place after an edit, an undo saved again, and its autosave copy.
TEST(SceneSessionFiles, EveryWayOfSavingKeepsTheEditsOfAGeneratedWorld) {
  std::string dir = ::testing::TempDir() + "oe-session-files-" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  auto s = SceneSession::create("hills", {96, 64, 96}, 3);
  ASSERT_TRUE(s) << s.error();
  SceneSession& session = *s.value();
  ASSERT_TRUE(session.saveAs(dir + "/a.oescene"));
  ASSERT_TRUE(session.sculpt(addAt({10, 30, 10})));
  ASSERT_TRUE(session.save());
  uint64_t edited = session.world().contentHash();
  auto reopened = SceneSession::open(dir + "/a.oescene");
  ASSERT_TRUE(reopened) << reopened.error();
  EXPECT_EQ(reopened.value()->world().contentHash(), edited);
  ASSERT_TRUE(session.sculpt(addAt({-20, 30, 15})));
  uint64_t both = session.world().contentHash();
  ASSERT_TRUE(session.saveCopy(dir + "/copy.oescene"));
  ASSERT_TRUE(session.undo());
  ASSERT_TRUE(session.save());
  auto again = SceneSession::open(dir + "/a.oescene");
  ASSERT_TRUE(again) << again.error();
  EXPECT_EQ(again.value()->world().contentHash(), edited) << "the undone stroke is gone, the first kept";
  auto copy = SceneSession::open(dir + "/copy.oescene");
  ASSERT_TRUE(copy) << copy.error();
  EXPECT_EQ(copy.value()->world().contentHash(), both) << "the copy holds both strokes";
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace oe
