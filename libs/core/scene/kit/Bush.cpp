// Bush: a few short stems fanning out from the root and many small leaf cards filling a squat
// dome; the cards carry indices so a type's leaf cut-off can thin it like a tree's crown.
#include <algorithm>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"
#include "core/scene/kit/KitModels.h"
#include "core/scene/kit/KitRandom.h"
#include "core/scene/kit/KitTextures.h"
#include "core/scene/kit/KitTree.h"

namespace oe::kit {

Model buildBush(uint32_t seed) {
  KitRandom rng(seed, 0xB05Bu);
  Model m;
  m.textures = {kitTexture(KitTexture::Bark), kitTexture(KitTexture::LeafCluster)};
  ModelPart stems{"stems", PartKind::Opaque, 0, {}, {}}, leaves{"leaves", PartKind::Cutout, 1, {}, {}};
  const float barkV = 1.0f / 0.8f;

  float height = rng.range(1.05f, 1.7f);
  const float h = 1.4f;
  float rx = h * rng.range(0.55f, 0.68f), rz = h * rng.range(0.5f, 0.62f);
  glm::vec3 radii(rx, 0.42f * h, rz);
  glm::vec3 C(0.0f, 0.5f * h, 0.0f);

  int nStems = rng.rangeInt(6, 8);
  float az0 = rng.range(0.0f, kTwoPi);
  for (int i = 0; i < nStems; ++i) {
    float az = az0 + kTwoPi * (float(i) + rng.symmetric(0.3f)) / float(nStems);
    glm::vec3 base(0.06f * kcos(az), 0.0f, 0.06f * ksin(az));
    float elev = rng.range(0.25f, 1.2f), reach = rng.range(0.7f, 0.85f);
    glm::vec3 tip = C + direction(az, elev) * radii * reach;
    glm::vec3 ctrl = glm::mix(base, tip, 0.5f) - glm::vec3(0, 0.15f * h, 0);  // spreads low, then rises
    BranchRings stem = curvedBranch(base, ctrl, tip, 0.03f, 0.008f, 4);
    appendBranch(stems, stem, 4, barkV);
    for (int k = 0; k < 2; ++k) {
      glm::vec3 t;
      glm::vec3 q = branchPoint(stem, rng.range(0.4f, 0.8f), &t);
      glm::vec3 d =
          glm::normalize(rotateAround(t, anyPerpendicular(t), rng.symmetric(1.0f)) + glm::vec3(0, 0.3f, 0));
      glm::vec3 e = q + d * rng.range(0.25f, 0.45f);
      appendBranch(stems, curvedBranch(q, glm::mix(q, e, 0.5f), e, 0.01f, 0.005f, 2), 3, barkV);
    }
  }

  // Leaf cards over a shell of the dome, evenly spread (Fibonacci), facing outwards.
  int nCards = rng.rangeInt(110, 130);
  uint32_t card = 0;
  for (int i = 0; i < nCards; ++i) {
    float yUnit = lerpf(-0.75f, 0.98f, (float(i) + 0.5f) / float(nCards));
    float ring = std::sqrt(1.0f - yUnit * yUnit);
    float az = 2.39996f * float(i) + rng.symmetric(0.2f);
    glm::vec3 dir(ring * kcos(az), yUnit, ring * ksin(az));
    glm::vec3 p = C + dir * radii * rng.range(0.55f, 0.95f);
    p.y = std::max(p.y, 0.25f * h);  // no cards buried in the ground
    glm::vec3 out = glm::normalize((p - C) / radii);
    glm::vec3 growth = cardGrowth(glm::vec3(0, 1, 0), out, rng.range(0.0f, kTwoPi));
    if (growth.y < -0.2f)
      growth = glm::normalize(glm::vec3(growth.x, -0.2f, growth.z));  // keep cards off the ground
    float size = rng.range(0.42f, 0.62f);
    appendLeafCard(leaves, ++card, p - growth * (0.3f * size), growth, out, size, size, rng.symmetric(0.5f),
                   true);
  }

  // Lift any card that dips into the ground (vertices of one card are consecutive).
  for (size_t i = 0; i < leaves.vertices.size();) {
    size_t j = i;
    float lo = 1e30f;
    while (j < leaves.vertices.size() && leaves.vertices[j].card == leaves.vertices[i].card)
      lo = std::min(lo, leaves.vertices[j++].position.y);
    for (size_t k = i; k < j; ++k) leaves.vertices[k].position.y += std::max(0.0f, 0.02f - lo);
    i = j;
  }

  computeSmoothNormals(stems);
  m.parts.push_back(std::move(stems));
  m.parts.push_back(std::move(leaves));
  fitHeight(m, height);
  return m;
}

}  // namespace oe::kit
