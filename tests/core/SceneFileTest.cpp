#include <gtest/gtest.h>
#include <signal.h>
#include <sqlite3.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "TerrainSculpt.h"
#include "core/io/SceneFile.h"
#include "core/scene/InstanceRotation.h"
#include "core/scene/Placement.h"
#include "core/util/Files.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {
using test::sculpt;

namespace fs = std::filesystem;

class SceneFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("oe-scene-" + std::to_string(getpid()) + "-" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
    Box b = presetBounds("default", {128, 64, 128});
    scene_ = Scene(std::make_unique<World>(b), {"default", 7});
    world_ = scene_.world.get();
    std::string err;
    generateWorld(*world_, *makeGenerator("default", 7, b, &err));
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string path(const char* n) const { return (dir_ / n).string(); }
  fs::path dir_;
  Scene scene_;
  World* world_ = nullptr;  // scene_'s
};

TEST_F(SceneFileTest, RoundTripIsBitExactAndClearsUnsaved) {
  EXPECT_FALSE(world_->unsavedChunks().empty());
  ASSERT_TRUE(saveScene(path("a.oescene"), scene_, SaveMode::Full).ok());
  EXPECT_TRUE(world_->unsavedChunks().empty());
  auto r = loadScene(path("a.oescene"));
  ASSERT_TRUE(r.ok()) << r.error();
  EXPECT_EQ(r->world->contentHash(), world_->contentHash());
  EXPECT_EQ(r->settings.generator, "default");
  EXPECT_EQ(r->settings.seed, 7u);
  EXPECT_TRUE(r->world->unsavedChunks().empty());
  auto any = loadAnyScene(path("a.oescene"));
  ASSERT_TRUE(any.ok());
  ASSERT_TRUE(saveVoxelFile(path("b.oevox"), scene_).ok());
  auto legacy = loadAnyScene(path("b.oevox"));  // the terrain-only format is read too
  ASSERT_TRUE(legacy.ok()) << legacy.error();
  EXPECT_EQ(legacy->world->contentHash(), world_->contentHash());
}

TEST_F(SceneFileTest, SavingAfterAnEditWritesOnlyTheChangedChunks) {
  size_t all = 0, changed = 0;
  ASSERT_TRUE(saveScene(path("a.oescene"), scene_, SaveMode::Full, nullptr, &all).ok());
  auto r = loadScene(path("a.oescene"));
  ASSERT_TRUE(r.ok());
  World& w = *r->world;
  UndoStack undo;
  BrushStroke s = *brushPreset("sphere-smooth");
  s.centre = {5, 40, 5};
  s.radius = 6;
  ASSERT_TRUE(sculpt(w, undo, s).ok());
  size_t unsaved = w.unsavedChunks().size();
  EXPECT_GE(unsaved, 1u);
  EXPECT_LE(unsaved, 8u);
  ASSERT_TRUE(saveScene(path("a.oescene"), r.value(), SaveMode::ChangedChunks, nullptr, &changed).ok());
  EXPECT_EQ(changed, unsaved);
  EXPECT_EQ(all, 0u);  // a world as its preset made it is stored as the preset
  EXPECT_LT(changed, w.chunkCount() / 4);
  auto again = loadScene(path("a.oescene"));
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->world->contentHash(), w.contentHash());
  EXPECT_NE(w.contentHash(), world_->contentHash());
}

TEST_F(SceneFileTest, ASaveKilledAtAnyMomentLeavesTheOldOrTheNewScene) {
  ASSERT_TRUE(saveScene(path("a.oescene"), scene_, SaveMode::Full).ok());
  uint64_t before = world_->contentHash();
  // The edit every child makes and then saves in place, touching most chunks.
  auto edit = [&](World& w) {
    UndoStack undo;
    for (int i = 0; i < 40; ++i) {
      BrushStroke s = *brushPreset("sphere-full");
      s.centre = {float(i * 6 - 120), 30, float((i * 37) % 120 - 60)};
      s.radius = 10;
      (void)sculpt(w, undo, s);
    }
  };
  World edited = *loadScene(path("a.oescene"))->world;
  edit(edited);
  uint64_t after = edited.contentHash();
  int sawOld = 0, sawNew = 0;
  // The child tells us (through a pipe) the moment it starts saving; we kill it at a growing delay
  // after that. The last round (-1) kills it only once it has reported the save finished, since
  // how long a save takes depends on the build (sanitisers make it several times slower).
  for (int delayUs : {0, 30, 100, 300, 600, 1000, 2000, 4000, 8000, 16000, 100000, -1}) {
    int fds[2];
    ASSERT_EQ(pipe(fds), 0);
    pid_t pid = fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      close(fds[0]);
      auto r = loadScene(path("a.oescene"));
      if (!r.ok()) _exit(3);
      edit(*r->world);
      char go = 1;
      if (write(fds[1], &go, 1) != 1) _exit(5);
      if (!saveScene(path("a.oescene"), r.value(), SaveMode::ChangedChunks).ok()) _exit(4);
      char done = 2;
      if (write(fds[1], &done, 1) != 1) _exit(5);
      pause();  // wait for the kill
      _exit(0);
    }
    close(fds[1]);
    char go = 0;
    ASSERT_EQ(read(fds[0], &go, 1), 1);
    if (delayUs >= 0) {
      usleep(useconds_t(delayUs));
    } else {
      char done = 0;
      ASSERT_EQ(read(fds[0], &done, 1), 1) << "the save in the child failed";
    }
    close(fds[0]);
    kill(pid, SIGKILL);
    int status = 0;
    waitpid(pid, &status, 0);
    auto r = loadScene(path("a.oescene"));
    ASSERT_TRUE(r.ok()) << "after a kill at " << delayUs << " us: " << r.error();
    uint64_t h = r->world->contentHash();
    EXPECT_TRUE(h == before || h == after) << "a half-written scene after a kill at " << delayUs << " us";
    sawOld += h == before;
    sawNew += h == after;
    if (h == after) {  // put the old scene back for the next round
      ASSERT_TRUE(saveScene(path("a.oescene"), scene_, SaveMode::Full).ok());
    }
  }
  EXPECT_GT(sawOld, 0);  // killed before the commit
  EXPECT_GT(sawNew, 0);  // killed after it
}

TEST_F(SceneFileTest, ForeignNewerTruncatedAndDamagedFilesAreRefused) {
  // An SQLite database that is not ours.
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path("other.db").c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "CREATE TABLE t(x); INSERT INTO t VALUES(1);", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  auto r = loadAnyScene(path("other.db"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("not an Outdoor Editor scene"), std::string::npos) << r.error();
  // A newer format version.
  ASSERT_TRUE(saveScene(path("new.oescene"), scene_, SaveMode::Full).ok());
  ASSERT_EQ(sqlite3_open(path("new.oescene").c_str(), &db), SQLITE_OK);
  sqlite3_exec(db, "PRAGMA user_version = 9", nullptr, nullptr, nullptr);
  sqlite3_close(db);
  r = loadScene(path("new.oescene"));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().find("newer"), std::string::npos) << r.error();
  // Truncations and flipped bytes: an error, or (for bytes SQLite never reads) the same world;
  // never a different world or a crash.
  ASSERT_TRUE(saveScene(path("good.oescene"), scene_, SaveMode::Full).ok());
  auto bytes = readFileBytes(path("good.oescene"));
  ASSERT_TRUE(bytes.ok());
  uint64_t h = world_->contentHash();
  auto check = [&](const std::vector<uint8_t>& data, const std::string& what) {
    std::string p = path("bad.oescene");
    fs::remove(p);
    ASSERT_TRUE(writeFileAtomic(p, data.data(), data.size()).ok());
    auto res = loadAnyScene(p);
    if (res.ok())
      EXPECT_EQ(res->world->contentHash(), h) << what;
    else
      EXPECT_FALSE(res.error().empty());
  };
  for (size_t n : {size_t(0), size_t(10), size_t(100), size_t(4096), bytes->size() / 2, bytes->size() - 1}) {
    std::vector<uint8_t> cut(bytes->begin(), bytes->begin() + long(n));
    check(cut, "cut at " + std::to_string(n));
  }
  for (size_t i = 0; i < bytes->size(); i += bytes->size() / 97 + 1) {
    std::vector<uint8_t> bad = bytes.value();
    bad[i] ^= 0xA5;
    check(bad, "flip at " + std::to_string(i));
  }
  EXPECT_FALSE(loadScene(path("missing.oescene")).ok());
}

TEST_F(SceneFileTest, InstancesAndUserTypesRoundTrip) {
  Catalog& catalog = scene_.catalog;
  ASSERT_TRUE(catalog.addJson(
      R"({"types": [{"name": "tall oak", "source": {"procedural": "broadleaf", "seed": 4}, "scale": 1.5}]})"));
  InstanceSet& set = scene_.instances;
  UndoStack undo;
  SceneRefs refs{*world_, set, catalog, undo};
  glm::vec3 c = 0.5f * (glm::vec3(world_->bounds().min) + glm::vec3(world_->bounds().max));
  ScatterParams p;
  p.type = *catalog.indexOf("grass");
  p.centre = c;
  p.radius = 20;
  p.density = 0.3f;
  ASSERT_TRUE(scatter(refs, p));
  p.type = *catalog.indexOf("tall oak");
  p.density = 0.02f;
  p.spacing = 5;
  ASSERT_TRUE(scatter(refs, p));
  ASSERT_TRUE(placeModel(refs, {*catalog.indexOf("stag"), c, {0.3f, 1, 0}, {1, 0, 0}, 3}));
  ASSERT_GT(set.size(), 50u);
  ASSERT_TRUE(saveScene(path("m.oescene"), scene_, SaveMode::Full).ok());
  auto back = loadScene(path("m.oescene"));
  ASSERT_TRUE(back) << back.error();
  ASSERT_TRUE(back.value().catalog.find("tall oak"));
  EXPECT_EQ(back.value().catalog.find("tall oak")->baseScale, 1.5f);
  ASSERT_EQ(back.value().instances.size(), set.size());
  for (const Instance& i : set.all()) {
    const Instance* j = back.value().instances.find(i.id);
    ASSERT_TRUE(j);
    EXPECT_EQ(back.value().catalog[j->type].name, catalog[i.type].name);
    EXPECT_NEAR(glm::length(j->position - i.position), 0.0f, 1e-4f);
    EXPECT_GT(std::fabs(glm::dot(j->rotation, i.rotation)), 0.99999f);
    EXPECT_FLOAT_EQ(j->scale, i.scale);
    EXPECT_EQ(j->seed, i.seed);
  }
  // In place: erase some and save only what changed; the file follows.
  ASSERT_TRUE(eraseInstances(refs, {c, 6.0f, std::nullopt}));
  ASSERT_TRUE(saveScene(path("m.oescene"), scene_, SaveMode::ChangedChunks).ok());
  EXPECT_EQ(loadScene(path("m.oescene")).value().instances.size(), set.size());
  // A terrain-only format refuses to drop the models.
  EXPECT_FALSE(saveAnyScene(path("m.oevox"), scene_, SaveMode::Full));
  EXPECT_FALSE(fs::exists(path("m.oevox")));
}

TEST_F(SceneFileTest, DamagedInstanceRowsAreRefused) {
  InstanceSet& set = scene_.instances;
  Instance i;
  i.position = {10, 20, 30};
  i.type = 2;
  set.add(i);
  ASSERT_TRUE(saveScene(path("d.oescene"), scene_, SaveMode::Full).ok());
  const char* damage[] = {
      "UPDATE instances SET type = 'palm'", "UPDATE instances SET x = 1e30",
      "UPDATE instances SET scale = -1",    "UPDATE instances SET yaw = 'abc'",
      "UPDATE instances SET id = 0",        "UPDATE meta SET value = '{\"types\": 5}' WHERE key = 'catalog'"};
  for (const char* sql : damage) {
    fs::copy_file(path("d.oescene"), path("e.oescene"), fs::copy_options::overwrite_existing);
    sqlite3* db = nullptr;
    ASSERT_EQ(sqlite3_open(path("e.oescene").c_str(), &db), SQLITE_OK);
    ASSERT_EQ(sqlite3_exec(db, sql, nullptr, nullptr, nullptr), SQLITE_OK) << sql;
    sqlite3_close(db);
    auto r = loadScene(path("e.oescene"));
    EXPECT_FALSE(r) << sql;
    if (!r) {
      EXPECT_NE(r.error().find("not a valid .oescene"), std::string::npos) << r.error();
    }
  }
}

TEST(InstanceRotation, EulerRoundTrip) {
  for (int k = 0; k < 500; ++k) {
    glm::vec3 d(float(k * 37 % 360) - 180.0f, float(k * 53 % 180) - 90.0f, float(k * 71 % 360) - 180.0f);
    glm::quat q = instanceRotation(d);
    glm::quat back = instanceRotation(instanceEuler(q));
    EXPECT_GT(std::fabs(glm::dot(q, back)), 0.99999f) << k;
  }
}

}  // namespace
}  // namespace oe
