// The scene JSON importer on arbitrary text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "core/io/SceneJson.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto r = oe::sceneFromJson(std::string(reinterpret_cast<const char*>(data), size));
  if (r.ok()) (void)r->world->contentHash();
  return 0;
}
