// Heightmap import on arbitrary bytes: PNG decoding, then (for small images) the terrain build.
#include <cstddef>
#include <cstdint>

#include "core/image/Png.h"
#include "core/io/Heightmap.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  auto g = oe::decodePngGray(data, size);
  if (!g.ok() || g->width < 2 || g->height < 2 || g->width > 64 || g->height > 64) return 0;
  oe::HeightField f{g->width, g->height, std::vector<float>(g->pixels.size())};
  for (size_t i = 0; i < f.values.size(); ++i) f.values[i] = float(g->pixels[i]) / 65535.0f;
  auto w = oe::worldFromHeightmap(f, 20.0f, 1.0f);
  if (w.ok()) (void)w->world->contentHash();
  return 0;
}
