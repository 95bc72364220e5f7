#include "core/voxel/generators/HeightmapGenerator.h"

#include <algorithm>
#include <cmath>

#include "core/voxel/generators/ColumnGenerator.h"

namespace oe {
namespace {

class HeightmapGenerator final : public ColumnGenerator {
 public:
  HeightmapGenerator(const HeightField& f, float cell, float height, const Box& b)
      : ColumnGenerator(0, b), f_(f), cell_(cell), height_(height) {}

 protected:
  float height(float x, float z) const override {
    float u = (x - float(bounds_.min.x + 1)) / cell_, v = (z - float(bounds_.min.z + 1)) / cell_;
    u = std::clamp(u, 0.0f, float(f_.width - 1));
    v = std::clamp(v, 0.0f, float(f_.height - 1));
    int i = std::min(int(u), f_.width - 2 < 0 ? 0 : f_.width - 2),
        j = std::min(int(v), f_.height - 2 < 0 ? 0 : f_.height - 2);
    float fu = f_.width > 1 ? u - float(i) : 0.0f, fv = f_.height > 1 ? v - float(j) : 0.0f;
    auto at = [&](int a, int b) {
      return f_
          .values[size_t(std::min(b, f_.height - 1)) * size_t(f_.width) + size_t(std::min(a, f_.width - 1))];
    };
    float h = (at(i, j) * (1 - fu) + at(i + 1, j) * fu) * (1 - fv) +
              (at(i, j + 1) * (1 - fu) + at(i + 1, j + 1) * fu) * fv;
    return float(bounds_.min.y + 2) + h * height_;  // the floor face stays air; keep one solid layer
  }

  MaterialId surfaceMaterial(float, float, float h, float slope) const override {
    float rel = (h - float(bounds_.min.y + 2)) / std::max(height_, 1.0f);
    if (slope > 1.2f) return id(Material::Rock);
    if (rel > 0.85f) return id(Material::Snow);
    if (slope > 0.6f) return id(Material::Dirt);
    if (rel < 0.12f) return id(Material::Sand);
    return id(Material::Grass);
  }

 private:
  const HeightField& f_;
  float cell_, height_;
};

int roundUp(double v) {
  return int(std::ceil(v / kChunkEdge)) * kChunkEdge;
}

}  // namespace

Box heightmapBounds(const HeightField& f, float cell, float height) {
  double x = double(f.width - 1) * cell + 3, z = double(f.height - 1) * cell + 3, y = double(height) + 12;
  if (x > 16384 || z > 16384 || y > 4096) return {};
  IVec3 size(roundUp(x), std::max(64, roundUp(y)), roundUp(z));
  Box b = presetBounds("heightmap", size);
  if (*validateWholeWorld(b)) return {};  // an import generates the world whole
  return b;
}

std::unique_ptr<Generator> makeHeightmapGenerator(const HeightField& f, float cell, float height,
                                                  const Box& b) {
  return std::make_unique<HeightmapGenerator>(f, cell, height, b);
}

std::unique_ptr<Generator> makeHeightmapGenerator(const HeightSource& s, const Box& b) {
  auto g = makeHeightmapGenerator(s.field, s.cellVoxels, s.heightVoxels, b);
  g->setOrigin({"heightmap", 0, kGeneratorVersion});
  return g;
}

}  // namespace oe
