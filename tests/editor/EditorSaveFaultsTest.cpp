// The editor's own saves under fault injection: its autosave (a copy beside the scene) and Save As
// over an existing file, each write and each sync of them failed and stopped in turn. The file
// there keeps what it held, and the document stays modified with its edits (nothing lost).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "FaultyVfs.h"
#include "SceneFingerprint.h"
#include "core/io/SceneFile.h"
#include "core/session/SceneSession.h"

namespace oe::editor {
namespace {

namespace fs = std::filesystem;
using test::FaultyVfs;

std::string onDisk(const std::string& path) {
  auto r = loadScene(path);
  EXPECT_TRUE(r) << r.error();
  return r ? test::sceneFingerprint(r.value()) : "";
}

TEST(EditorSaveFaults, AutosaveAndSaveAsLeaveTheOldFileAndKeepTheEdits) {
  FaultyVfs& vfs = FaultyVfs::install();
  fs::path dir = fs::temp_directory_path() / ("oe-editor-faults-" + std::to_string(getpid()));
  fs::create_directories(dir);
  std::string scene = (dir / "s.oescene").string(), other = (dir / "other.oescene").string();
  auto made = SceneSession::create("flat", {64, 64, 64}, 2);
  ASSERT_TRUE(made) << made.error();
  ASSERT_TRUE(made.value()->saveAs(scene));
  ASSERT_TRUE(made.value()->saveAs(other));  // a file Save As will be asked to replace
  std::string autosave = made.value()->autosaveOf(scene);
  fs::copy_file(scene, autosave);  // an older autosave there
  const std::string old = onDisk(scene);

  auto d = SceneSession::open(scene);
  ASSERT_TRUE(d) << d.error();
  SceneSession& doc = *d.value();
  BrushStroke s = *brushPreset("sphere-full");
  s.centre = {0, 16, 0};
  s.radius = 7;
  ASSERT_TRUE(doc.sculpt(s));
  ASSERT_TRUE(doc.place({*doc.catalog().indexOf("stag"), {10, 17, 10}, {0, 1, 0}, {1, 0, 0}, 3}));
  const std::string edited =
      test::sceneFingerprint(doc.world(), doc.settings(), doc.catalog(), doc.instances());
  ASSERT_NE(edited, old);

  struct Save {
    const char* what;
    std::string target;
    std::function<Status()> run;
  };
  Save saves[] = {{"autosave", autosave, [&] { return doc.saveCopy(autosave); }},
                  {"save as", other, [&] { return doc.writeAs(other); }}};
  for (Save& sv : saves) {
    vfs.reset();
    ASSERT_TRUE(sv.run()) << sv.what;
    const int writes = vfs.writes(), syncs = vfs.syncs();
    ASSERT_GT(writes, 3) << sv.what;
    ASSERT_GE(syncs, 1) << sv.what;
    for (FaultyVfs::Op op : {FaultyVfs::Op::Write, FaultyVfs::Op::Sync})
      for (FaultyVfs::Fault fault :
           {FaultyVfs::Fault::Fail, FaultyVfs::Fault::Stop, FaultyVfs::Fault::PowerLoss})
        for (int n = 1; n <= (op == FaultyVfs::Op::Write ? writes : syncs); ++n) {
          std::string where = std::string(sv.what) + (op == FaultyVfs::Op::Write ? ", write " : ", sync ") +
                              std::to_string(n) +
                              (fault == FaultyVfs::Fault::Fail   ? " failing"
                               : fault == FaultyVfs::Fault::Stop ? " stopping"
                                                                 : " losing power");
          fs::copy_file(scene, sv.target, fs::copy_options::overwrite_existing);
          vfs.arm(op, n, fault);
          Status st = sv.run();
          bool fired = vfs.fired();
          vfs.reset();
          ASSERT_TRUE(fired) << where;
          EXPECT_FALSE(st.ok()) << where;
          EXPECT_EQ(onDisk(sv.target), old) << where;
          EXPECT_TRUE(doc.modified()) << where << ": the edits must stay unsaved";
          EXPECT_EQ(test::sceneFingerprint(doc.world(), doc.settings(), doc.catalog(), doc.instances()),
                    edited);
        }
    ASSERT_TRUE(sv.run()) << sv.what;
    EXPECT_EQ(onDisk(sv.target), edited) << sv.what << " once the disk works again";
  }
  EXPECT_EQ(onDisk(scene), old) << "neither touched the scene file itself";
  fs::remove_all(dir);
}

}  // namespace
}  // namespace oe::editor
