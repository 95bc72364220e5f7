// Crash safety of the scene file, proven by fault injection: every write and every sync of a real
// save of a scene with models is made to fail, to stop dead as a kill there would, and to cut the
// power (the journal's unsynced writes lost), one at a time. After each, the file on disk opens with exactly
// the scene it held before, and the scene in memory still saves in full afterwards (nothing edited is lost).
// Covers the in-place save (Ctrl+S), the full save over an existing file (Save As, a first save) and the copy
// (the editor's autosave).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "FaultyVfs.h"
#include "SceneFingerprint.h"
#include "TerrainSculpt.h"
#include "core/io/SceneFile.h"
#include "core/scene/Placement.h"
#include "core/scene/Resnap.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {
using test::sculpt;

namespace fs = std::filesystem;
using test::FaultyVfs;

std::string fingerprint(const Scene& c) {
  return test::sceneFingerprint(c);
}

class SaveFaultInjection : public ::testing::TestWithParam<SaveMode> {
 protected:
  void SetUp() override {
    vfs_ = &FaultyVfs::install();
    dir_ = fs::temp_directory_path() /
           ("oe-faults-" + std::to_string(getpid()) + "-" + std::to_string(int(GetParam())));
    fs::create_directories(dir_);
    // The scene as saved before: terrain, a user model type and models standing on it.
    Box b = presetBounds("default", {64, 64, 64});
    Scene c{std::make_unique<World>(b), SceneSettings{"default", 3}};
    std::string err;
    generateWorld(*c.world, *makeGenerator("default", 3, b, &err));
    ASSERT_TRUE(c.catalog.addJson(
        R"({"types": [{"name": "old oak", "source": {"procedural": "broadleaf", "seed": 2}}]})"));
    UndoStack undo;
    SceneRefs refs{*c.world, c.instances, c.catalog, undo};
    ScatterParams p;
    p.type = *c.catalog.indexOf("grass");
    p.centre = {0, 30, 0};
    p.radius = 20;
    p.density = 0.2f;
    ASSERT_TRUE(scatter(refs, p));
    ASSERT_TRUE(placeModel(refs, {*c.catalog.indexOf("old oak"), {5, 30, 5}, {0, 1, 0}, {1, 0, 0}, 4}));
    ASSERT_GT(c.instances.size(), 20u);
    ASSERT_TRUE(saveScene(base(), c, SaveMode::Full));
    auto back = loadScene(base());
    ASSERT_TRUE(back) << back.error();
    old_ = fingerprint(back.value());
  }
  void TearDown() override {
    vfs_->reset();
    fs::remove_all(dir_);
  }
  std::string base() const { return (dir_ / "base.oescene").string(); }
  std::string target() const { return (dir_ / "target.oescene").string(); }

  // The scene reopened and edited: a sculpt, a placed stag, erased grass, a new type, the sun.
  Scene edited() {
    auto r = loadScene(base());
    EXPECT_TRUE(r) << r.error();
    Scene c = std::move(r.value());
    UndoStack undo;
    SceneRefs refs{*c.world, c.instances, c.catalog, undo};
    BrushStroke s = *brushPreset("sphere-full");
    s.centre = {-10, 30, -10};
    s.radius = 9;
    EXPECT_TRUE(sculptScene(refs, s, "sculpt"));
    EXPECT_TRUE(
        c.catalog.addJson(R"({"types": [{"name": "new pine", "source": {"procedural": "conifer"}}]})"));
    EXPECT_TRUE(placeModel(refs, {*c.catalog.indexOf("stag"), {12, 30, -12}, {0, 1, 0}, {1, 0, 0}, 9}));
    auto erased = eraseInstances(refs, {{0, 30, 0}, 6.0f, std::nullopt});
    EXPECT_TRUE(erased && erased.value() > 0) << "the erase should take some grass";
    c.settings.sunAzimuthDegrees = 77;
    return c;
  }
  Status save(Scene& c) { return saveScene(target(), c, GetParam()); }
  std::string onDisk() {
    auto r = loadScene(target());
    EXPECT_TRUE(r) << r.error();
    return r ? fingerprint(r.value()) : "";
  }

  FaultyVfs* vfs_ = nullptr;
  fs::path dir_;
  std::string old_;
};

TEST_P(SaveFaultInjection, EveryWriteAndSyncFailingOrStoppingLeavesTheOldSceneAndLosesNothing) {
  // A clean save first, counting its writes and syncs.
  fs::copy_file(base(), target(), fs::copy_options::overwrite_existing);
  Scene clean = edited();
  std::string wanted = fingerprint(clean);
  ASSERT_NE(wanted, old_);
  vfs_->reset();
  ASSERT_TRUE(save(clean));
  const int writes = vfs_->writes(), syncs = vfs_->syncs();
  ASSERT_EQ(onDisk(), wanted);
  ASSERT_GT(writes, 5);
  ASSERT_GE(syncs, 2) << "a commit that never syncs cannot be crash-safe";

  int cases = 0;
  for (FaultyVfs::Op op : {FaultyVfs::Op::Write, FaultyVfs::Op::Sync})
    for (FaultyVfs::Fault fault :
         {FaultyVfs::Fault::Fail, FaultyVfs::Fault::Stop, FaultyVfs::Fault::PowerLoss})
      for (int n = 1; n <= (op == FaultyVfs::Op::Write ? writes : syncs); ++n) {
        std::string where = std::string(fault == FaultyVfs::Fault::Fail   ? "failing"
                                        : fault == FaultyVfs::Fault::Stop ? "stopping at"
                                                                          : "power lost at") +
                            (op == FaultyVfs::Op::Write ? " write " : " sync ") + std::to_string(n);
        fs::copy_file(base(), target(), fs::copy_options::overwrite_existing);
        Scene c = edited();
        vfs_->arm(op, n, fault);
        Status st = save(c);
        bool fired = vfs_->fired();
        vfs_->reset();
        ASSERT_TRUE(fired) << where << ": the save no longer makes that many";
        EXPECT_FALSE(st.ok()) << where << ": the save reported success";
        EXPECT_EQ(onDisk(), old_) << where << ": the file no longer holds the scene saved before";
        // Nothing edited was lost: the same scene, saved again, lands whole.
        EXPECT_EQ(fingerprint(c), wanted) << where;
        ASSERT_TRUE(save(c)) << where;
        EXPECT_EQ(onDisk(), wanted) << where << ": the save after the failed one lost edits";
        ++cases;
      }
  EXPECT_EQ(cases, 3 * (writes + syncs));
  std::printf("%d writes and %d syncs, each failed, stopped and cut by a power loss: %d cases\n", writes,
              syncs, cases);
}

INSTANTIATE_TEST_SUITE_P(Modes, SaveFaultInjection,
                         ::testing::Values(SaveMode::ChangedChunks, SaveMode::Full, SaveMode::Copy),
                         [](const ::testing::TestParamInfo<SaveMode>& p) {
                           return p.param == SaveMode::ChangedChunks ? std::string("InPlace")
                                  : p.param == SaveMode::Full        ? std::string("SaveAsOverAFile")
                                                                     : std::string("AutosaveCopy");
                         });

}  // namespace
}  // namespace oe
