// "flat": a level grass plain a quarter of the way up the world.
#include "core/voxel/generators/ColumnGenerator.h"
#include "core/voxel/generators/Presets.h"

namespace oe {
namespace {

class FlatGenerator final : public ColumnGenerator {
 public:
  using ColumnGenerator::ColumnGenerator;

 protected:
  float height(float, float) const override {
    return float(bounds_.min.y) + 0.25f * float(bounds_.size().y) + 0.5f;
  }
  MaterialId surfaceMaterial(float, float, float, float) const override { return id(Material::Grass); }
};

}  // namespace

std::unique_ptr<Generator> makeFlatGenerator(uint32_t seed, const Box& bounds) {
  return std::make_unique<FlatGenerator>(seed, bounds);
}

}  // namespace oe
