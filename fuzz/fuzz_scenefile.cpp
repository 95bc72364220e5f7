// The native scene loader (SQLite) on arbitrary file contents: an error or a world.
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

#include "core/io/SceneFile.h"
#include "core/util/Files.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const std::string path = "/tmp/oe-fuzz-scene-" + std::to_string(getpid()) + ".oescene";
  std::remove(path.c_str());
  std::remove((path + "-journal").c_str());
  if (!oe::writeFileAtomic(path, data, size).ok()) return 0;
  auto r = oe::loadScene(path);
  if (r.ok()) (void)r->world->contentHash();
  return 0;
}
