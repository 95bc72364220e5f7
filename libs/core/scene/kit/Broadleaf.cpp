// Broadleaf tree (oak/beech-like): a stout trunk forking into primary limbs that reach a wide,
// rounded crown envelope; secondary branches aim at points spread evenly over that envelope, so
// leaf cards (at their tips and along them, and on small twigs) cover the crown from every side.
#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"
#include "core/scene/kit/KitModels.h"
#include "core/scene/kit/KitNoise.h"
#include "core/scene/kit/KitRandom.h"
#include "core/scene/kit/KitTextures.h"
#include "core/scene/kit/KitTree.h"

namespace oe::kit {

Model buildBroadleaf(uint32_t seed) {
  KitRandom rng(seed, 0xB40ADu);
  Model m;
  m.textures = {kitTexture(KitTexture::Bark), kitTexture(KitTexture::LeafCluster)};
  ModelPart bark{"bark", PartKind::Opaque, 0, {}, {}}, leaves{"leaves", PartKind::Cutout, 1, {}, {}};
  const float barkV = 1.0f / 1.6f;  // a bark texture repeat covers 1.6 m

  float height = rng.range(8.5f, 11.5f);  // final height; the build is scaled to it
  const float H = 10.0f;                  // build scale
  float crownBase = H * rng.range(0.28f, 0.34f);
  float rv = 0.5f * (H - crownBase) - 0.6f;  // leaves reach past the envelope
  glm::vec3 radii(H * rng.range(0.34f, 0.4f), rv, 0.0f);
  radii.z = radii.x * rng.range(0.88f, 1.0f);
  float cx = rng.symmetric(0.25f), cz = rng.symmetric(0.25f);
  glm::vec3 C(cx, crownBase + rv, cz);
  float trunkR = rng.range(0.28f, 0.36f);
  uint32_t nseed = uint32_t(rng.next());

  // Trunk: leans towards the crown centre, wobbles a little, flares at the roots.
  BranchRings trunk;
  float trunkTop = crownBase + 0.95f * rv;
  const int trunkRings = 13;
  for (int i = 0; i < trunkRings; ++i) {
    float t = float(i) / float(trunkRings - 1);
    float y = t * trunkTop;
    glm::vec3 p(C.x * smooth01(t * 1.5f), y, C.z * smooth01(t * 1.5f));
    p.x += 0.18f * t * valueNoise3({y * 0.35f, 0.0f, 0.0f}, nseed);
    p.z += 0.18f * t * valueNoise3({0.0f, y * 0.35f, 3.0f}, nseed);
    float flare = y < 0.9f ? (1.0f - y / 0.9f) * (1.0f - y / 0.9f) : 0.0f;
    trunk.push_back({p, trunkR * (1.0f - 0.72f * t) + trunkR * 0.55f * flare});
  }
  trunk.front().centre.y = 0.0f;
  appendBranch(bark, trunk, 10, barkV, 2.0f);

  // Primary limbs: golden-angle azimuths, flatter low on the trunk, steeper high up.
  int nPrimary = rng.rangeInt(6, 8);
  float az0 = rng.range(0.0f, kTwoPi);
  std::vector<BranchRings> primaries;
  for (int i = 0; i < nPrimary; ++i) {
    float f = (float(i) + 0.5f) / float(nPrimary);
    float tOnTrunk = (lerpf(crownBase * 0.95f, trunkTop * 0.9f, f) + rng.symmetric(0.3f)) / trunkTop;
    float rAt;
    glm::vec3 origin = branchPoint(trunk, tOnTrunk, nullptr, &rAt);
    float az = az0 + 2.39996f * float(i) + rng.symmetric(0.3f);
    float elev = lerpf(-0.05f, 0.95f, f) + rng.symmetric(0.15f);
    glm::vec3 target = C + direction(az, elev) * radii * rng.range(0.78f, 0.9f);
    glm::vec3 out = target - origin;
    glm::vec3 horiz = glm::normalize(glm::vec3(out.x, 0.0f, out.z) + glm::vec3(1e-4f, 0, 0));
    float len = glm::length(out);
    glm::vec3 ctrl = origin + horiz * (0.45f * len) + glm::vec3(0, 0.3f * len, 0);
    primaries.push_back(curvedBranch(origin, ctrl, target, rAt * 0.62f, 0.035f, 7));
    appendBranch(bark, primaries.back(), 6, barkV);
  }

  // A leader continues the trunk up to the crown's top, so the top is not left bare.
  {
    float rAt;
    glm::vec3 origin = branchPoint(trunk, 0.97f, nullptr, &rAt);
    float tx = rng.symmetric(0.3f), tz = rng.symmetric(0.3f);
    glm::vec3 target = C + glm::vec3(tx, 0.8f * radii.y, tz);
    primaries.push_back(curvedBranch(origin, glm::mix(origin, target, 0.5f), target, rAt * 0.8f, 0.03f, 5));
    appendBranch(bark, primaries.back(), 6, barkV);
  }

  // Secondary branches aim at points spread evenly (Fibonacci) over the upper envelope, each
  // growing from the nearest part of a primary limb.
  uint32_t card = 0;
  int nSecondary = rng.rangeInt(42, 48);
  for (int i = 0; i < nSecondary; ++i) {
    float yUnit = lerpf(-0.6f, 0.97f, (float(i) + 0.5f) / float(nSecondary));
    float ring = std::sqrt(1.0f - yUnit * yUnit);
    float az = 2.39996f * float(i) + rng.symmetric(0.25f);
    glm::vec3 dir(ring * kcos(az), yUnit, ring * ksin(az));
    glm::vec3 target = C + dir * radii * rng.range(0.86f, 0.98f);
    // Nearest point on any primary's outer part.
    float best = 1e30f;
    glm::vec3 from(0.0f);
    float fromR = 0.03f;
    for (const BranchRings& p : primaries)
      for (int k = 3; k <= 10; ++k) {
        float r;
        glm::vec3 q = branchPoint(p, float(k) / 10.0f, nullptr, &r);
        float d = glm::length(q - target);
        if (d < best) best = d, from = q, fromR = r;
      }
    if (best < 0.4f) target = from + dir * 0.4f, best = 0.4f;  // keep very short ones a real branch
    glm::vec3 mid = glm::mix(from, target, 0.5f) + (dir * 0.3f + glm::vec3(0, 0.2f, 0)) * (0.3f * best);
    BranchRings sec = curvedBranch(from, mid, target, std::min(fromR * 0.7f, 0.07f), 0.015f, 3);
    appendBranch(bark, sec, 4, barkV);

    auto leafAt = [&](glm::vec3 base, glm::vec3 branchDir) {
      glm::vec3 out = glm::normalize((base - C) / radii);
      glm::vec3 growth = cardGrowth(branchDir, out, rng.symmetric(0.9f));
      float size = rng.range(1.35f, 1.85f), aspect = rng.range(0.9f, 1.1f), spin = rng.symmetric(0.5f);
      appendLeafCard(leaves, ++card, base - growth * (0.15f * size), growth, out, size, size * aspect, spin,
                     true);
    };
    glm::vec3 tan;
    glm::vec3 tip = branchPoint(sec, 1.0f, &tan);
    leafAt(tip - tan * 0.2f, tan);
    for (float s : {0.45f, 0.7f}) {
      glm::vec3 t2;
      glm::vec3 q = branchPoint(sec, s, &t2);
      leafAt(q, rotateAround(t2, anyPerpendicular(t2), rng.symmetric(1.0f)));
    }
    // Two thin twigs off each secondary, each with a card at its tip and one midway.
    for (int k = 0; k < 2; ++k) {
      glm::vec3 t3;
      glm::vec3 q = branchPoint(sec, rng.range(0.35f, 0.8f), &t3);
      glm::vec3 d = glm::normalize(
          rotateAround(t3, anyPerpendicular(t3), rng.range(0.6f, 1.0f) * (k ? 1.0f : -1.0f)) + dir * 0.5f);
      glm::vec3 end = q + d * rng.range(0.5f, 0.9f);
      if (ellipsoidRadius(end, C, radii) > 1.02f)
        end = C + (end - C) * (1.02f / ellipsoidRadius(end, C, radii));
      BranchRings twig =
          curvedBranch(q, glm::mix(q, end, 0.5f) + glm::vec3(0, 0.08f, 0), end, 0.014f, 0.007f, 2);
      appendBranch(bark, twig, 3, barkV);
      leafAt(end - d * 0.15f, d);
      leafAt(glm::mix(q, end, 0.5f), rotateAround(d, t3, rng.symmetric(1.2f)));
    }
  }
  // The primaries' own tips.
  for (const BranchRings& p : primaries)
    for (float s : {0.8f, 1.0f}) {
      glm::vec3 t;
      glm::vec3 q = branchPoint(p, s, &t);
      glm::vec3 out = glm::normalize((q - C) / radii);
      float size = rng.range(1.4f, 1.8f), turn = rng.symmetric(0.9f), spin = rng.symmetric(0.5f);
      appendLeafCard(leaves, ++card, q, cardGrowth(t, out, turn), out, size, size, spin, true);
    }

  // A cap of cards over the leader's tip: Fibonacci points thin out at the top of the envelope.
  const BranchRings& leader = primaries.back();
  for (int k = 0; k < 10; ++k) {
    float az = kTwoPi * (float(k) + rng.uniform()) / 10.0f, elev = rng.range(1.05f, 1.55f);
    glm::vec3 dir = direction(az, elev);
    glm::vec3 base = glm::mix(branchPoint(leader, 0.8f), C + dir * radii * 0.9f, 0.7f);
    glm::vec3 out = glm::normalize((base - C) / radii);
    float size = rng.range(1.4f, 1.8f), turn = rng.symmetric(0.9f), spin = rng.symmetric(0.5f);
    glm::vec3 growth = cardGrowth(dir, out, turn);
    appendLeafCard(leaves, ++card, base - growth * (0.5f * size), growth, out, size, size, spin,
                   true);  // centred
  }

  computeSmoothNormals(bark);
  m.parts.push_back(std::move(bark));
  m.parts.push_back(std::move(leaves));
  fitHeight(m, height);
  return m;
}

}  // namespace oe::kit
