// Birch: a slender white trunk with a slight sway, thin ascending limbs whose tips arch over, and
// hanging twigs; fewer, smaller, lighter cards than the broadleaf, so the crown stays airy.
#include <algorithm>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"
#include "core/scene/kit/KitModels.h"
#include "core/scene/kit/KitNoise.h"
#include "core/scene/kit/KitRandom.h"
#include "core/scene/kit/KitTextures.h"
#include "core/scene/kit/KitTree.h"

namespace oe::kit {

Model buildBirch(uint32_t seed) {
  KitRandom rng(seed, 0xB1C4u);
  Model m;
  m.textures = {kitTexture(KitTexture::BirchBark), kitTexture(KitTexture::BirchLeaves)};
  ModelPart bark{"bark", PartKind::Opaque, 0, {}, {}}, leaves{"leaves", PartKind::Cutout, 1, {}, {}};
  const float barkV = 1.0f / 1.2f;

  float height = rng.range(9.2f, 11.6f);
  const float H = 10.0f;
  float crownBase = H * rng.range(0.25f, 0.31f);
  float rv = 0.5f * (H - crownBase) - 0.3f;
  float rx = H * rng.range(0.18f, 0.22f), rz = H * rng.range(0.18f, 0.22f);
  glm::vec3 radii(rx, rv, rz);
  glm::vec3 C(0.0f, crownBase + rv, 0.0f);
  float trunkR = rng.range(0.13f, 0.17f);
  uint32_t nseed = uint32_t(rng.next());

  BranchRings trunk;
  float trunkTop = H * 0.9f;
  const int trunkRings = 14;
  for (int i = 0; i < trunkRings; ++i) {
    float t = float(i) / float(trunkRings - 1);
    float y = t * trunkTop;
    glm::vec3 p(0.35f * t * valueNoise3({y * 0.25f, 1.0f, 0.0f}, nseed), y,
                0.35f * t * valueNoise3({0.0f, y * 0.25f, 5.0f}, nseed));
    float flare = y < 0.5f ? (1.0f - y / 0.5f) : 0.0f;
    trunk.push_back({p, trunkR * (1.0f - 0.85f * t) + 0.35f * trunkR * flare});
  }
  appendBranch(bark, trunk, 8, barkV);

  uint32_t card = 0;
  auto leafAt = [&](glm::vec3 base, glm::vec3 branchDir) {
    glm::vec3 out = glm::normalize((base - C) / radii);
    glm::vec3 growth = cardGrowth(branchDir, out, rng.symmetric(0.8f));
    float size = rng.range(0.9f, 1.2f), spin = rng.symmetric(0.6f);
    bool crossed = rng.chance(0.6f);
    appendLeafCard(leaves, ++card, base - growth * (0.15f * size), growth, out, size, size, spin, crossed);
  };

  int nPrimary = rng.rangeInt(14, 16);
  float az0 = rng.range(0.0f, kTwoPi);
  for (int i = 0; i < nPrimary; ++i) {
    float f = (float(i) + 0.5f) / float(nPrimary);
    float tOnTrunk = lerpf(crownBase, trunkTop * 0.93f, f) / trunkTop;
    float rAt;
    glm::vec3 origin = branchPoint(trunk, tOnTrunk, nullptr, &rAt);
    float az = az0 + 2.39996f * float(i) + rng.symmetric(0.25f);
    glm::vec3 dir = direction(az, rng.range(0.75f, 1.1f));
    // Reach the envelope along dir, then arch: the tip hangs below the straight line.
    float len = 0.0f;
    while (len < 6.0f && ellipsoidRadius(origin + dir * (len + 0.2f), C, radii) < 0.92f) len += 0.2f;
    len = std::max(len, 0.8f) * rng.range(0.85f, 1.0f);
    glm::vec3 ctrl = origin + dir * (0.7f * len);
    glm::vec3 end =
        origin + dir * len - glm::vec3(0, 0.28f * len, 0) + glm::vec3(dir.x, 0, dir.z) * (0.08f * len);
    BranchRings br = curvedBranch(origin, ctrl, end, std::min(rAt * 0.5f, 0.05f), 0.012f, 5);
    appendBranch(bark, br, 5, barkV);
    glm::vec3 t;
    glm::vec3 tip = branchPoint(br, 1.0f, &t);
    leafAt(tip - t * 0.1f, t);
    for (float s : {0.4f, 0.55f, 0.7f, 0.85f}) {
      glm::vec3 t2;
      glm::vec3 q = branchPoint(br, s, &t2);
      leafAt(q, rotateAround(t2, anyPerpendicular(t2), rng.symmetric(1.2f)));
    }
    // Two side shoots spreading up and out from the limb, leafy along their length.
    for (float s : {0.45f, 0.7f}) {
      glm::vec3 t4;
      glm::vec3 q = branchPoint(br, s, &t4);
      glm::vec3 sideDir = glm::normalize(glm::cross(t4, glm::vec3(0, 1, 0)) + glm::vec3(1e-4f, 0, 0));
      float sd = rng.chance(0.5f) ? 1.0f : -1.0f;
      glm::vec3 d = glm::normalize(t4 + sideDir * (0.9f * sd) + glm::vec3(0, 0.35f, 0));
      float sl = std::max(0.35f * len, 0.5f);
      BranchRings sh = curvedBranch(q, q + d * (0.5f * sl), q + d * sl - glm::vec3(0, 0.12f * sl, 0), 0.015f,
                                    0.006f, 2);
      appendBranch(bark, sh, 3, barkV);
      glm::vec3 t5;
      glm::vec3 e = branchPoint(sh, 1.0f, &t5);
      leafAt(e - t5 * 0.1f, t5);
      leafAt(branchPoint(sh, 0.5f), d);
    }
    // Hanging twigs from the outer part of each limb, leafy down their length.
    int nTwigs = rng.rangeInt(6, 7);
    for (int k = 0; k < nTwigs; ++k) {
      glm::vec3 t3;
      glm::vec3 q = branchPoint(br, rng.range(0.3f, 0.92f), &t3);
      glm::vec3 outH = glm::normalize(glm::vec3(q.x - C.x, 0.0f, q.z - C.z) + glm::vec3(1e-4f, 0, 0));
      float jx = rng.symmetric(0.4f), jz = rng.symmetric(0.4f);
      glm::vec3 d = glm::normalize(t3 * 0.4f + outH * 0.5f + glm::vec3(jx, -0.75f, jz));
      float tl = rng.range(0.6f, 1.2f);
      glm::vec3 twigEnd = q + d * tl;
      BranchRings tw = curvedBranch(q, q + (t3 * 0.6f + d * 0.4f) * (0.5f * tl), twigEnd, 0.012f, 0.005f, 2);
      appendBranch(bark, tw, 3, barkV);
      leafAt(twigEnd - d * 0.1f, d);
      leafAt(glm::mix(q, twigEnd, 0.55f), glm::normalize(d + outH * 0.5f));
      leafAt(glm::mix(q, twigEnd, 0.2f), glm::normalize(t3 + outH * 0.5f));
    }
  }

  computeSmoothNormals(bark);
  m.parts.push_back(std::move(bark));
  m.parts.push_back(std::move(leaves));
  fitHeight(m, height);
  return m;
}

}  // namespace oe::kit
