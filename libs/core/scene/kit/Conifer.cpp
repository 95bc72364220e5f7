// Conifer (spruce/fir-like): a straight tapering trunk with whorls of branches that droop more the
// lower they are, their length following a narrow cone. Needle-spray cards lie along each branch:
// one roughly flat (sprays spread out sideways), one crossing it upright, for volume from the side;
// flat sprays of secondary twigs spread out from it to alternate sides, and a curtain of hanging
// branchlets faces outwards below it, so the crown reads as a dense cone of drooping tiers.
#include <algorithm>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"
#include "core/scene/kit/KitModels.h"
#include "core/scene/kit/KitRandom.h"
#include "core/scene/kit/KitTextures.h"
#include "core/scene/kit/KitTree.h"

namespace oe::kit {

Model buildConifer(uint32_t seed) {
  KitRandom rng(seed, 0xC0F1Eu);
  Model m;
  m.textures = {kitTexture(KitTexture::Bark), kitTexture(KitTexture::NeedleSpray)};
  ModelPart bark{"bark", PartKind::Opaque, 0, {}, {}}, needles{"needles", PartKind::Cutout, 1, {}, {}};
  const float barkV = 1.0f / 1.4f;

  float H = rng.range(10.4f, 13.6f);
  float trunkR = H * rng.range(0.018f, 0.023f);
  BranchRings trunk;
  const int trunkRings = 14;
  float leanX = rng.symmetric(0.12f), leanZ = rng.symmetric(0.12f);
  for (int i = 0; i < trunkRings; ++i) {
    float t = float(i) / float(trunkRings - 1);
    float flare = t < 0.06f ? (1.0f - t / 0.06f) : 0.0f;
    trunk.push_back({{leanX * t * t, t * (H - 0.25f), leanZ * t * t},
                     trunkR * (1.0f - 0.93f * t) + 0.4f * trunkR * flare});
  }
  appendBranch(bark, trunk, 8, barkV, 2.0f);

  float yBase = rng.range(1.3f, 2.2f);
  float rBase = H * rng.range(0.16f, 0.2f);
  uint32_t card = 0;
  // A spray card along a branch at point q with tangent t (its base at q), flat and upright, the
  // front facing outwards / up.
  auto spray = [&](glm::vec3 q, glm::vec3 t, glm::vec3 outward, float len, float width, bool upright) {
    glm::vec3 side = glm::cross(glm::vec3(0, 1, 0), t);
    side = glm::dot(side, side) > 1e-6f ? glm::normalize(side) : anyPerpendicular(t);
    glm::vec3 flatUp = rotateAround(side, t, rng.symmetric(0.35f));
    glm::vec3 uprightUp = glm::normalize(glm::cross(t, flatUp));
    ++card;
    for (int k = 0; k < (upright ? 2 : 1); ++k) {
      glm::vec3 u = k == 0 ? flatUp : uprightUp;
      glm::vec3 face = glm::cross(t, u);
      if (glm::dot(face, outward) < 0.0f) u = -u, face = -face;  // front faces outwards / up
      glm::vec3 normal = glm::normalize(face * 0.25f + outward);
      appendCard(needles, q + t * (0.5f * len), t * (0.5f * len), u * (0.5f * width), normal, {0, 0, 1, 1},
                 card);
    }
  };
  // A branchlet hanging from the branch at q like a curtain (spruce's pendulous side shoots): the
  // texture's twig runs down from q, the card facing `outward` (radially away from the trunk).
  auto curtain = [&](glm::vec3 q, glm::vec3 outward, glm::vec3 across, float len, float width) {
    glm::vec3 down = glm::normalize(glm::vec3(0, -1, 0) + outward * (0.35f + rng.range(0.0f, 0.25f)));
    glm::vec3 side = glm::normalize(across - down * glm::dot(across, down));
    glm::vec3 face = glm::cross(down, side);
    if (glm::dot(face, outward) < 0.0f) side = -side, face = -face;
    glm::vec3 normal = glm::normalize(face * 0.25f + outward + glm::vec3(0, 0.3f, 0));
    appendCard(needles, q + down * (0.45f * len), down * (0.5f * len), side * (0.5f * width), normal,
               {0, 0, 1, 1}, ++card);
  };
  float y = yBase;
  float phase = rng.range(0.0f, kTwoPi);
  while (y < H - 0.9f) {
    float f = (y - yBase) / (H - yBase);
    float crownR = rBase * (1.0f - f) * (1.1f - 0.1f * (1.0f - f)) + 0.2f;
    int n = f < 0.7f ? rng.rangeInt(5, 6) : rng.rangeInt(4, 5);
    float droop = lerpf(0.6f, 0.15f, f) + rng.symmetric(0.05f);
    glm::vec3 trunkAt = branchPoint(trunk, y / (H - 0.25f));
    float trunkRAt = trunkR * (1.0f - 0.93f * y / H);
    for (int k = 0; k < n; ++k) {
      float az = phase + kTwoPi * (float(k) + rng.symmetric(0.2f)) / float(n);
      glm::vec3 dirH(kcos(az), 0.0f, ksin(az));
      glm::vec3 sideH(-dirH.z, 0.0f, dirH.x);
      float L = crownR * rng.range(0.85f, 1.05f);
      float sag = std::min(droop, (y - 0.6f) / L);  // low branches must not reach into the ground
      BranchRings br;
      const int segs = 2;
      for (int i = 0; i <= segs; ++i) {
        float s = float(i) / float(segs);
        float rise = L * (0.3f * s - (0.3f + sag) * s * s);
        br.push_back(
            {trunkAt + dirH * (L * s) + glm::vec3(0, rise, 0), lerpf(0.4f * trunkRAt + 0.012f, 0.008f, s)});
      }
      appendBranch(bark, br, 3, barkV);
      glm::vec3 out = glm::normalize(dirH + glm::vec3(0, 0.5f, 0));
      int cards = std::clamp(int(L / 0.55f) + 1, 2, 4);
      float len = std::clamp(L / float(cards) * 1.7f, 0.55f, 1.3f);
      for (int c = 0; c < cards; ++c) {
        float s0 = (float(c) + 0.1f) / float(cards);
        glm::vec3 t;
        glm::vec3 q = branchPoint(br, s0, &t);
        // Along the branch: a wide spray, flat and upright.
        spray(q, t, out, len, 0.95f * len, true);
        // Secondary twigs to alternate sides, spreading out and drooping, flat.
        float sd = (c + k) % 2 == 0 ? 1.0f : -1.0f;
        glm::vec3 twigDir = glm::normalize(t + sideH * (sd * rng.range(0.8f, 1.2f)) - glm::vec3(0, 0.35f, 0));
        spray(q + t * (0.3f * len), twigDir, out, 0.8f * len, 0.8f * len, false);
        // And hanging below it, a curtain of branchlets.
        curtain(q + t * (0.5f * len), dirH, sideH, 0.75f * len, 0.9f * len);
      }
    }
    // Short shoots close to the trunk between the branches hide it in the upper crown.
    if (f > 0.2f)
      for (int k = 0; k < 3; ++k) {
        float az = phase + kTwoPi * (float(k) + 0.5f) / 3.0f;
        glm::vec3 dirH(kcos(az), 0.0f, ksin(az));
        curtain(trunkAt + dirH * 0.12f + glm::vec3(0, 0.2f, 0), dirH, glm::vec3(-dirH.z, 0.0f, dirH.x), 0.7f,
                0.8f);
      }
    phase += 0.7f + rng.symmetric(0.3f);
    y += rng.range(0.42f, 0.52f);
  }
  // The leader: upright sprays around the top of the trunk.
  glm::vec3 top = trunk.back().centre;
  for (int k = 0; k < 3; ++k) {
    glm::vec3 side = direction(phase + kTwoPi * float(k) / 3.0f, 0.0f);
    glm::vec3 t = glm::normalize(glm::vec3(0, 1, 0) + side * 0.15f);
    spray(top - glm::vec3(0, 0.95f, 0), t, side, 1.05f, 0.8f, true);
  }

  computeSmoothNormals(bark);
  m.parts.push_back(std::move(bark));
  m.parts.push_back(std::move(needles));
  return m;
}

}  // namespace oe::kit
