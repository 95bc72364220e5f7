// "hills": fractal hills and ridges with worm-like caves under the ground.
//
// Version 1 ran the caves through the whole depth of the ground. Version 2 keeps them to a band
// under the surface: they narrow to nothing kCaveDepth below it, and the rock beneath is solid.
// A cave a camera above ground never sees costs generation, meshing and drawing at every level
// that shows caves: in the 8 km horizon view (bench_render) such caves were 0.56 M of 1.84 M
// triangles and about a third of the time to make it.
#include <algorithm>
#include <cmath>

#include "core/util/Noise.h"
#include "core/voxel/generators/ColumnGenerator.h"
#include "core/voxel/generators/Presets.h"
#include "core/voxel/generators/WormCaves.h"

namespace oe {
namespace {

class HillsGenerator final : public ColumnGenerator {
 public:
  HillsGenerator(uint32_t seed, const Box& b, int version) : ColumnGenerator(seed, b), version_(version) {
    base_ = float(b.min.y) + 0.3f * float(b.size().y);
    amp_ = 0.22f * float(b.size().y);
  }

 protected:
  float height(float x, float z) const override {
    float hills = noise::fbm2(x / 90.0f, z / 90.0f, seed_, 5);
    float ridges = noise::ridged2(x / 140.0f, z / 140.0f, seed_ + 77u, 4);
    return base_ + amp_ * (0.8f * hills + 0.6f * ridges - 0.25f);
  }

  MaterialId surfaceMaterial(float x, float z, float h, float slope) const override {
    if (slope > 1.3f) return id(Material::Rock);
    if (h > base_ + 0.9f * amp_) return id(Material::Snow);
    if (slope > 0.7f) return id(Material::Dirt);
    if (h < base_ - 0.25f * amp_) return id(Material::Sand);
    return noise::fbm2(x / 30.0f, z / 30.0f, seed_ + 5u, 2) > 0.25f ? id(Material::DryGrass)
                                                                    : id(Material::Grass);
  }

  bool has3D(const Box& box) const override {
    return box.min.y < int(base_ + amp_) && box.max.y > bounds_.min.y + 3;
  }

  // The tunnels are about 7 voxels wide: levels with 8-voxel cells leave them out.
  int coarsest3DLevel() const override { return 2; }

  float featureDepth() const override { return version_ >= 2 ? kCaveDepth : ColumnGenerator::featureDepth(); }

  void apply3D(IVec3 p, float depth, float& dist, MaterialId& m) const override {
    if (dist < -1.0f || p.y < bounds_.min.y + 4) return;  // air stays air; keep a floor
    float radius = 0.07f;
    if (version_ >= 2) {  // narrowed by the depth straight down, which featureDepth counts too
      if (depth >= kCaveDepth) return;
      radius *= std::min(1.0f, (kCaveDepth - depth) / kCaveTaper);
    }
    carveWormCaves(p, radius, seed_, dist, m);
  }

 private:
  // Depth below the surface (voxels, straight down) where version 2's caves end, and over how
  // much of it above that they narrow.
  static constexpr float kCaveDepth = 40.0f, kCaveTaper = 16.0f;
  float base_, amp_;
  int version_;
};

}  // namespace

std::unique_ptr<Generator> makeHillsGenerator(uint32_t seed, const Box& bounds, int version) {
  return std::make_unique<HillsGenerator>(seed, bounds, version);
}

}  // namespace oe
