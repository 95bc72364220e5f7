// Red-deer stag, low-poly: a barrel-shaped body (an elliptic tube along z), a neck rising forward,
// a head whose muzzle points +z, ears, a short tail, four jointed legs (front knees bend forward,
// hind hocks backward) standing apart, and tall branched antlers (~0.8 m) with several tines a side. Fur uv is
// set from position: v picks the shade in the fur texture (dark back, pale belly and rump, black
// hooves and nose).
#include <algorithm>
#include <functional>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"
#include "core/scene/kit/KitModels.h"
#include "core/scene/kit/KitRandom.h"
#include "core/scene/kit/KitTextures.h"
#include "core/scene/kit/KitTree.h"
#include "core/scene/kit/MeshBuilder.h"

namespace oe::kit {
namespace {

struct Ring {
  float x, y, z, r, sx, sy;
};

std::vector<TubeRing> ringsOf(std::initializer_list<Ring> in, float mirror = 1.0f) {
  std::vector<TubeRing> out;
  for (const Ring& r : in) out.push_back({{r.x * mirror, r.y, r.z}, r.r, {r.sx, r.sy}});
  return out;
}

// Appends a tube and then gives its new vertices fur uv from their positions.
void furTube(ModelPart& part, const std::vector<TubeRing>& rings, int sides, bool capStart, bool capEnd,
             float bulge, glm::vec3 upHint, const std::function<float(glm::vec3)>& shade) {
  size_t first = part.vertices.size();
  TubeOptions o;
  o.sides = sides, o.capStart = capStart, o.capEnd = capEnd, o.capBulge = bulge, o.upHint = upHint;
  appendTube(part, rings, o);
  for (size_t i = first; i < part.vertices.size(); ++i) {
    glm::vec3 p = part.vertices[i].position;
    part.vertices[i].uv = {0.9f * p.z + 0.6f * p.x + 0.3f * p.y, clamp01(shade(p))};
  }
}

}  // namespace

Model buildStag(uint32_t seed) {
  KitRandom rng(seed, 0x57A6u);
  Model m;
  m.textures = {kitTexture(KitTexture::Fur), kitTexture(KitTexture::Antler)};
  ModelPart body{"body", PartKind::Opaque, 0, {}, {}}, antlers{"antlers", PartKind::Opaque, 1, {}, {}};
  const glm::vec3 up(0, 1, 0), fwd(0, 0, 1);

  // Torso: rump (-z) to chest (+z); withers a little higher than the croup.
  auto bodyShade = [](glm::vec3 p) {
    float v = 0.38f - 1.05f * (p.y - 1.03f);
    if (p.z < -0.7f && p.y < 1.2f)
      v = std::max(v, 0.62f * smooth01((-0.7f - p.z) / 0.1f));  // pale rump patch
    return v;
  };
  furTube(body,
          ringsOf({{0, 1.00f, -0.87f, 1, 0.08f, 0.10f},
                   {0, 1.02f, -0.81f, 1, 0.19f, 0.23f},
                   {0, 1.04f, -0.66f, 1, 0.25f, 0.29f},
                   {0, 1.02f, -0.40f, 1, 0.27f, 0.31f},
                   {0, 1.00f, -0.10f, 1, 0.29f, 0.33f},
                   {0, 1.01f, 0.20f, 1, 0.28f, 0.33f},
                   {0, 1.05f, 0.45f, 1, 0.26f, 0.32f},
                   {0, 1.07f, 0.62f, 1, 0.22f, 0.28f},
                   {0, 1.08f, 0.74f, 1, 0.14f, 0.19f},
                   {0, 1.08f, 0.80f, 1, 0.06f, 0.08f}}),
          16, true, true, 0.5f, up, bodyShade);
  // Neck, rising forward from inside the chest, laterally narrow, dark mane.
  furTube(body,
          ringsOf({{0, 1.10f, 0.46f, 0.24f, 0.8f, 1.0f},
                   {0, 1.28f, 0.63f, 0.19f, 0.75f, 1.0f},
                   {0, 1.45f, 0.76f, 0.15f, 0.75f, 1.0f},
                   {0, 1.60f, 0.85f, 0.12f, 0.8f, 1.0f},
                   {0, 1.70f, 0.90f, 0.10f, 0.85f, 1.0f}}),
          10, false, true, 0.3f, up, [](glm::vec3 p) { return 0.1f + 0.2f * clamp01((1.7f - p.y) / 0.6f); });
  // Head: skull to muzzle along +z, sloping down; the nose is black.
  furTube(body,
          ringsOf({{0, 1.76f, 0.84f, 0.07f, 1, 1},
                   {0, 1.76f, 0.90f, 0.105f, 0.9f, 1.0f},
                   {0, 1.73f, 0.98f, 0.10f, 0.85f, 1.0f},
                   {0, 1.68f, 1.07f, 0.08f, 0.8f, 0.95f},
                   {0, 1.63f, 1.15f, 0.06f, 0.85f, 0.9f},
                   {0, 1.60f, 1.21f, 0.05f, 0.9f, 0.85f}}),
          10, true, true, 0.6f, up,
          [](glm::vec3 p) { return p.z > 1.19f ? 0.96f : 0.3f + 0.3f * clamp01((1.66f - p.y) / 0.1f); });
  auto coneUv = [](float v) {
    return [v](glm::vec3 p, float) { return glm::vec2(0.9f * p.z + 0.6f * p.x, v); };
  };
  for (float sx : {-1.0f, 1.0f}) {  // ears, turned out and back
    appendCone(body, {0.06f * sx, 1.81f, 0.86f}, {0.2f * sx, 1.92f, 0.79f}, 0.036f, 6, coneUv(0.28f));
  }
  appendCone(body, {0.0f, 1.12f, -0.82f}, {0.0f, 0.97f, -0.99f}, 0.055f, 6, coneUv(0.2f));  // tail

  // Legs: top ring hidden in the body; front knees bend forward, hind hocks backward. Sections are
  // narrow side to side (squash.x) and deeper front to back (squash.y, up hint +z).
  auto legShade = [](glm::vec3 p) {
    return p.y < 0.085f ? 0.96f : lerpf(0.4f, 0.86f, smooth01((0.9f - p.y) / 0.7f));
  };
  for (float sx : {-1.0f, 1.0f}) {
    float x = 0.14f, z = 0.5f;
    furTube(body,
            ringsOf({{x, 0.95f, z - 0.02f, 0.12f, 0.65f, 1.0f},
                     {x, 0.72f, z + 0.01f, 0.09f, 0.6f, 1.0f},
                     {x, 0.55f, z + 0.02f, 0.055f, 0.8f, 1.0f},
                     {x, 0.40f, z + 0.03f, 0.048f, 0.8f, 1.0f},
                     {x, 0.30f, z + 0.02f, 0.036f, 0.85f, 1.0f},
                     {x, 0.12f, z + 0.03f, 0.032f, 0.85f, 1.0f},
                     {x, 0.06f, z + 0.05f, 0.036f, 0.9f, 1.0f},
                     {x, 0.0f, z + 0.075f, 0.04f, 0.9f, 1.1f}},
                    sx),
            8, false, true, 0.0f, fwd, legShade);
    float hx = 0.15f, hz = -0.62f;
    furTube(body,
            ringsOf({{hx, 1.0f, hz, 0.15f, 0.6f, 1.1f},
                     {hx, 0.78f, hz + 0.05f, 0.12f, 0.55f, 1.0f},
                     {hx, 0.62f, hz + 0.07f, 0.075f, 0.7f, 1.0f},
                     {hx, 0.48f, hz - 0.05f, 0.05f, 0.8f, 1.0f},
                     {hx, 0.42f, hz - 0.09f, 0.045f, 0.8f, 1.0f},
                     {hx, 0.28f, hz - 0.07f, 0.035f, 0.85f, 1.0f},
                     {hx, 0.12f, hz - 0.04f, 0.032f, 0.85f, 1.0f},
                     {hx, 0.06f, hz - 0.02f, 0.036f, 0.9f, 1.0f},
                     {hx, 0.0f, hz + 0.005f, 0.04f, 0.9f, 1.1f}},
                    sx),
            8, false, true, 0.0f, fwd, legShade);
  }

  // Antlers: a main beam rising from the burr up, out and back for ~0.8 m, its top curving
  // forwards; tines branch forwards and up (brow, bez, trez) and a crown of three points tops it.
  // The texture darkens to the base: v runs from the burr (0) to each tip (1).
  bool bez = rng.chance(0.6f);
  float spread = rng.range(0.92f, 1.05f);
  float rise = rng.range(0.94f, 1.02f);
  for (float sx : {-1.0f, 1.0f}) {
    auto beamRing = [&](float x, float y, float z, float r) {
      return Ring{x * spread, 1.82f + (y - 1.82f) * rise, z, r, 1, 1};
    };
    std::vector<TubeRing> beam = ringsOf({beamRing(0.05f, 1.82f, 0.87f, 0.04f),
                                          beamRing(0.10f, 1.95f, 0.82f, 0.036f),
                                          beamRing(0.16f, 2.09f, 0.73f, 0.032f),
                                          beamRing(0.23f, 2.22f, 0.63f, 0.029f),
                                          beamRing(0.29f, 2.35f, 0.55f, 0.026f),
                                          beamRing(0.33f, 2.45f, 0.51f, 0.023f),
                                          beamRing(0.36f, 2.53f, 0.51f, 0.019f),
                                          beamRing(0.37f, 2.60f, 0.56f, 0.015f)},
                                         sx);
    float beamLen = 0.0f;
    for (size_t i = 1; i < beam.size(); ++i) beamLen += glm::length(beam[i].centre - beam[i - 1].centre);
    TubeOptions o;
    o.sides = 7, o.capEnd = true, o.capBulge = 0.6f, o.vPerMetre = 1.0f / beamLen;
    appendTube(antlers, beam, o);
    struct Tine {
      float at;
      glm::vec3 dir;
      float len;
    };
    std::vector<Tine> tines = {{0.08f, {0.2f, 0.22f, 1.0f}, rng.range(0.3f, 0.36f)},
                               {0.46f, {0.2f, 0.3f, 1.0f}, rng.range(0.24f, 0.29f)},
                               {0.83f, {0.05f, 0.9f, 0.8f}, rng.range(0.15f, 0.19f)},
                               {0.86f, {0.5f, 1.0f, -0.3f}, rng.range(0.13f, 0.16f)},
                               {0.9f, {-0.35f, 1.0f, 0.2f}, rng.range(0.11f, 0.14f)}};
    if (bez) tines.push_back({0.19f, {0.3f, 0.22f, 1.0f}, rng.range(0.22f, 0.27f)});
    for (const Tine& t : tines) {
      float r;
      glm::vec3 start = branchPoint(beam, t.at, nullptr, &r);
      glm::vec3 d = glm::normalize(glm::vec3(t.dir.x * sx, t.dir.y, t.dir.z));
      // Tines sweep upwards towards their tips.
      glm::vec3 end = start + glm::normalize(d + glm::vec3(0, 0.35f, 0)) * t.len;
      BranchRings tine = curvedBranch(start, start + d * (0.5f * t.len), end, r * 0.85f, 0.007f, 4);
      TubeOptions to;
      to.sides = 5, to.capEnd = true, to.capBulge = 0.5f, to.vStart = t.at,
      to.vPerMetre = (1.0f - t.at) / t.len;
      appendTube(antlers, tine, to);
    }
  }

  float scale = rng.range(0.95f, 1.0f);
  for (ModelPart* p : {&body, &antlers})
    for (ModelVertex& v : p->vertices) v.position *= scale;
  computeSmoothNormals(body);
  computeSmoothNormals(antlers);
  m.parts.push_back(std::move(body));
  m.parts.push_back(std::move(antlers));
  return m;
}

}  // namespace oe::kit
