#include "core/io/Heightmap.h"

#include <algorithm>
#include <cmath>

#include "core/image/Png.h"
#include "core/util/Files.h"

namespace oe {

Result<HeightField> readHeightmapPng(const std::string& path) {
  auto g = readPngGray(path);
  if (!g) return Error{g.error()};
  if (g->width < 2 || g->height < 2)
    return Error{"'" + path + "' is too small for a heightmap (2 x 2 pixels at least)"};
  HeightField f{g->width, g->height, std::vector<float>(g->pixels.size())};
  for (size_t i = 0; i < f.values.size(); ++i) f.values[i] = float(g->pixels[i]) / 65535.0f;
  return f;
}

Result<HeightField> readHeightmapRaw16(const std::string& path, int w, int h) {
  if (w < 2 || h < 2 || w > 16384 || h > 16384)
    return Error{"--raw-size must be WxH with 2..16384 on each side"};
  auto bytes = readFileBytes(path, uint64_t(1) << 30);
  if (!bytes) return Error{bytes.error()};
  size_t want = size_t(w) * size_t(h) * 2;
  if (bytes.value().size() != want)
    return Error{"'" + path + "' has " + std::to_string(bytes.value().size()) + " bytes; a " +
                 std::to_string(w) + "x" + std::to_string(h) + " RAW16 heightmap has " +
                 std::to_string(want)};
  HeightField f{w, h, std::vector<float>(size_t(w) * size_t(h))};
  for (size_t i = 0; i < f.values.size(); ++i)
    f.values[i] = float(uint16_t(bytes.value()[2 * i] | (bytes.value()[2 * i + 1] << 8))) / 65535.0f;
  return f;
}

Result<Scene> worldFromHeightmap(const HeightField& f, float height, float cell) {
  if (!std::isfinite(height) || height < 1.0f || height > 4000.0f)
    return Error{"--height must be between 1 and 4000 voxels"};
  if (!std::isfinite(cell) || cell < 0.125f || cell > 64.0f)
    return Error{"--cell must be between 0.125 and 64 voxels"};
  Box b = heightmapBounds(f, cell, height);
  if (b.empty())
    return Error{"the heightmap makes a world larger than 2^30 voxels; use a smaller --cell or --height"};
  auto source = std::make_shared<const HeightSource>(HeightSource{f, cell, height});
  auto world = std::make_unique<World>(b);
  generateWorld(*world, *makeHeightmapGenerator(*source, b));
  SceneSettings settings{"heightmap", 0};
  settings.heightmap = std::move(source);
  return Scene{std::move(world), std::move(settings)};
}

Status exportHeightmap(const World& w, const std::string& path, const std::string& splatPath) {
  const Box& b = w.bounds();
  IVec3 n = b.size();
  Gray16 h{n.x, n.z, 16, std::vector<uint16_t>(size_t(n.x) * size_t(n.z))};
  Image8 splat{n.x, n.z, 1, std::vector<uint8_t>(size_t(n.x) * size_t(n.z))};
  std::vector<int8_t> column(size_t(n.y));
  std::vector<Voxel> col(size_t(n.y));
  for (int z = 0; z < n.z; ++z)
    for (int x = 0; x < n.x; ++x) {
      w.readVoxels({{b.min.x + x, b.min.y, b.min.z + z}, {b.min.x + x + 1, b.max.y, b.min.z + z + 1}},
                   col.data());
      float top = 0.0f;
      MaterialId m = 0;
      for (int y = n.y - 1; y >= 0; --y)
        if (col[size_t(y)].solid()) {
          float a = col[size_t(y)].density,
                above = y + 1 < n.y ? col[size_t(y) + 1].density : float(kDensityAir);
          top = float(y) + (a - 0.5f) / (a - above);  // where the mesher puts the surface
          m = col[size_t(y)].material;
          break;
        }
      size_t i = size_t(z) * size_t(n.x) + size_t(x);
      h.pixels[i] = uint16_t(std::lround(std::clamp(top / float(n.y), 0.0f, 1.0f) * 65535.0f));
      splat.pixels[i] = m;
    }
  Status s = writePngGray16(path, h);
  if (!s || splatPath.empty()) return s;
  return writePng(splatPath, splat);
}

}  // namespace oe
