// The scene JSON importer on arbitrary text: an error, or a scene that round-trips. What decodes
// encodes to JSON that decodes to the same scene, and encoding that again gives the same text.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "SceneFingerprint.h"
#include "core/io/SceneJson.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto r = oe::sceneFromJson(std::string(reinterpret_cast<const char*>(data), size));
  if (!r.ok()) return 0;
  std::string once = oe::sceneToJson(r.value());
  auto back = oe::sceneFromJson(once);
  if (!back.ok()) std::abort();  // what we wrote must read back
  if (oe::test::sceneFingerprint(back.value()) != oe::test::sceneFingerprint(r.value())) std::abort();
  if (oe::sceneToJson(back.value()) != once) std::abort();
  return 0;
}
