// Grass tufts and flowers: drawn as one camera-facing billboard per instance; the parts hold the
// same texture on crossed quads (star of three) for exporters and close-up views.
#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"
#include "core/scene/kit/KitModels.h"
#include "core/scene/kit/KitRandom.h"
#include "core/scene/kit/KitTextures.h"
#include "core/scene/kit/MeshBuilder.h"

namespace oe::kit {
namespace {

Model crossedBillboard(KitTexture texture, const char* partName, float width, float height, float turn) {
  Model m;
  m.textures = {kitTexture(texture)};
  m.billboard = Billboard{{width, height}, 0};
  ModelPart part{partName, PartKind::Cutout, 0, {}, {}};
  for (int q = 0; q < 3; ++q) {
    float a = turn + kPi * float(q) / 3.0f;
    glm::vec3 right(kcos(a), 0.0f, ksin(a));
    glm::vec3 face = glm::cross(right, glm::vec3(0, 1, 0));
    // Normals mostly up: a tuft is lit like the ground it stands on, from either side.
    glm::vec3 normal = glm::normalize(glm::vec3(0, 1, 0) + face * 0.35f);
    appendCard(part, {0.0f, 0.5f * height, 0.0f}, right * (0.5f * width), {0.0f, 0.5f * height, 0.0f}, normal,
               {0, 0, 1, 1}, 0);
  }
  m.parts.push_back(std::move(part));
  return m;
}

}  // namespace

Model buildGrass(uint32_t seed) {
  KitRandom rng(seed, 0x96A55u);
  float h = rng.range(0.5f, 0.8f);
  float width = h * rng.range(1.0f, 1.2f), turn = rng.range(0.0f, kPi);
  return crossedBillboard(KitTexture::GrassBlades, "blades", width, h, turn);
}

Model buildFlowers(uint32_t seed) {
  KitRandom rng(seed, 0xF10Eu);
  float h = rng.range(0.4f, 0.6f);
  float width = h * rng.range(0.9f, 1.1f), turn = rng.range(0.0f, kPi);
  return crossedBillboard(KitTexture::Flowers, "flowers", width, h, turn);
}

}  // namespace oe::kit
