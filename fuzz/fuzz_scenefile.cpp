// The native scene loader (SQLite) on arbitrary file contents: an error, or a scene that
// round-trips: saved again in full and reloaded, it is the same scene. The load of the stored
// chunks only (WorldLoad::EditedOnly) runs on every input too.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "SceneFingerprint.h"
#include "core/io/SceneFile.h"
#include "core/util/Files.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/oe-fuzz-scene-" + std::to_string(getpid()) + ".oescene";
  static const std::string copy = "/tmp/oe-fuzz-scene-" + std::to_string(getpid()) + "-copy.oescene";
  std::remove(path.c_str());
  std::remove((path + "-journal").c_str());
  if (!oe::writeFileAtomic(path, data, size).ok()) return 0;
  // The load for levels of detail (stored chunks only) must not crash either, and agrees with the
  // whole load on which chunks are edited.
  auto edited = oe::loadScene(path, nullptr, oe::WorldLoad::EditedOnly);
  auto r = oe::loadScene(path);
  if (!r.ok()) return 0;
  if (!edited.ok() || edited->world->editedChunkCount() != r->world->editedChunkCount()) std::abort();
  if (!oe::saveScene(copy, r.value(), oe::SaveMode::Full).ok()) std::abort();
  auto back = oe::loadScene(copy);
  std::remove(copy.c_str());
  if (!back.ok()) std::abort();  // what we wrote must read back
  if (oe::test::sceneFingerprint(back.value()) != oe::test::sceneFingerprint(r.value())) std::abort();
  return 0;
}
