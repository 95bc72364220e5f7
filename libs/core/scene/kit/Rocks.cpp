// Rocks: closed lumpy blobs. A boulder is a rounded ellipsoid with noise and a few flat facets; a
// slab is wide and flat with horizontal strata; a spire is a tall tapering point. Each sits a
// little sunk into the ground (origin at its contact point), as real rocks do.
#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"
#include "core/scene/kit/KitModels.h"
#include "core/scene/kit/KitNoise.h"
#include "core/scene/kit/KitRandom.h"
#include "core/scene/kit/KitTextures.h"
#include "core/scene/kit/MeshBuilder.h"

namespace oe::kit {
namespace {

// Builds the blob, turns it about y and moves it so its lowest point lies `sink` below y = 0.
Model rockModel(const std::function<glm::vec3(glm::vec3)>& shape, int sides, int rings, float yaw,
                float sinkFraction, glm::vec2 uvRepeat) {
  Model m;
  m.textures = {kitTexture(KitTexture::Rock)};
  ModelPart part{"rock", PartKind::Opaque, 0, {}, {}};
  float c = kcos(yaw), s = ksin(yaw);
  appendBlob(
      part, sides, rings,
      [&](glm::vec3 d) {
        glm::vec3 p = shape(d);
        return glm::vec3(c * p.x + s * p.z, p.y, -s * p.x + c * p.z);
      },
      uvRepeat);
  float lo = 1e30f, hi = -1e30f;
  for (const ModelVertex& v : part.vertices) lo = std::min(lo, v.position.y), hi = std::max(hi, v.position.y);
  float dy = -lo - sinkFraction * (hi - lo);
  for (ModelVertex& v : part.vertices) v.position.y += dy;
  computeSmoothNormals(part, 0.2f);  // keep the facets' edges crisp
  m.parts.push_back(std::move(part));
  return m;
}

struct Facet {
  glm::vec3 n;
  float offset;
};

// Shortens the ray from the centre along d to the nearest facet plane (flat cut faces).
float cutByFacets(glm::vec3 d, float r, const std::vector<Facet>& facets) {
  for (const Facet& f : facets) {
    float k = glm::dot(d, f.n);
    if (k > 1e-3f) r = std::min(r, f.offset / k);
  }
  return r;
}

std::vector<Facet> randomFacets(KitRandom& rng, int n, float lo, float hi) {
  std::vector<Facet> facets;
  for (int i = 0; i < n; ++i) {
    float az = rng.range(0.0f, kTwoPi), elev = rng.range(-0.2f, 1.2f), offset = rng.range(lo, hi);
    facets.push_back({direction(az, elev), offset});
  }
  return facets;
}

}  // namespace

Model buildRockBoulder(uint32_t seed) {
  KitRandom rng(seed, 0xB0u);
  float size = rng.range(1.15f, 2.5f);
  float ry = rng.range(0.55f, 0.8f), rz = rng.range(0.7f, 0.95f);
  glm::vec3 radii = 0.5f * size * glm::vec3(1.0f, ry, rz);
  std::vector<Facet> facets = randomFacets(rng, rng.rangeInt(3, 6), 0.78f, 0.92f);
  uint32_t ns = uint32_t(rng.next());
  float ox = rng.range(0.0f, 50.0f), oy = rng.range(0.0f, 50.0f);
  glm::vec3 off(ox, oy, 0.0f);
  auto shape = [=](glm::vec3 d) {
    float r = 1.0f + 0.22f * fbm3(d * 1.5f + off, ns, 4);
    r = cutByFacets(d, r, facets);
    glm::vec3 p = d * r * radii;
    p.y = std::max(p.y, -0.6f * radii.y);  // a flat-ish underside
    return p;
  };
  return rockModel(shape, 32, 20, rng.range(0.0f, kTwoPi), 0.08f, {3.0f, 1.5f});
}

Model buildRockSlab(uint32_t seed) {
  KitRandom rng(seed, 0x51ABu);
  float size = rng.range(1.9f, 3.0f);
  float ry = rng.range(0.28f, 0.4f), rz = rng.range(0.6f, 0.8f);
  glm::vec3 radii = 0.5f * size * glm::vec3(1.0f, ry, rz);
  // Broken sides: near-vertical cuts all round; one cut across the top.
  std::vector<Facet> facets;
  int sides = rng.rangeInt(5, 7);
  float az0 = rng.range(0.0f, kTwoPi);
  for (int i = 0; i < sides; ++i) {
    float az = az0 + kTwoPi * (float(i) + rng.symmetric(0.25f)) / float(sides), elev = rng.symmetric(0.25f);
    float offset = rng.range(0.78f, 0.9f);
    facets.push_back({direction(az, elev), offset});
  }
  float topAz = rng.range(0.0f, kTwoPi), topElev = rng.range(1.2f, 1.5f), topOffset = rng.range(0.75f, 0.85f);
  facets.push_back({direction(topAz, topElev), topOffset});
  uint32_t ns = uint32_t(rng.next());
  float layers = float(rng.rangeInt(3, 5)), phase = rng.uniform(), tilt = rng.symmetric(0.25f);
  auto shape = [=](glm::vec3 d) {
    float r = 1.0f + 0.1f * fbm3(d * 2.2f + glm::vec3(9.0f), ns, 4);
    // Strata: each (slightly tilted) layer leans in towards its top and steps out at the next.
    float f = (d.y + tilt * d.x) * layers + phase;
    f -= std::floor(f);
    r *= 1.0f - 0.14f * f;
    r = cutByFacets(d, r, facets);
    glm::vec3 p = d * r * radii;
    p.y = std::max(p.y, -0.7f * radii.y);  // flat underside
    return p;
  };
  return rockModel(shape, 32, 22, rng.range(0.0f, kTwoPi), 0.12f, {3.0f, 1.0f});
}

Model buildRockSpire(uint32_t seed) {
  KitRandom rng(seed, 0x5919u);
  float height = rng.range(1.8f, 2.8f);
  float rb = height * rng.range(0.22f, 0.28f);
  float leanX = rng.symmetric(0.12f), leanZ = rng.symmetric(0.12f);
  glm::vec2 lean(leanX, leanZ);
  std::vector<glm::vec3> cuts;  // columnar faces: horizontal normals
  int nCuts = rng.rangeInt(4, 6);
  float az0 = rng.range(0.0f, kTwoPi);
  for (int i = 0; i < nCuts; ++i)
    cuts.push_back(direction(az0 + kTwoPi * (float(i) + rng.symmetric(0.3f)) / float(nCuts), 0.0f));
  std::vector<float> cutAt;
  for (int i = 0; i < nCuts; ++i) cutAt.push_back(rng.range(0.72f, 0.88f));
  uint32_t ns = uint32_t(rng.next());
  auto shape = [=](glm::vec3 d) {
    float t = 0.5f * (1.0f + d.y);  // 0 at the bottom pole, 1 at the tip
    float flat = std::sqrt(d.x * d.x + d.z * d.z);
    glm::vec3 dirH = flat > 1e-6f ? glm::vec3(d.x, 0.0f, d.z) / flat : glm::vec3(0.0f);
    float u = 1.0f - std::min(t, 0.93f);           // the very top stays a little blunt
    float taper = u * (0.75f + 0.5f * u) / 1.25f;  // broad base, steepening to a point
    float r = 1.0f + 0.3f * fbm3(glm::vec3(dirH.x * 1.2f, t * 2.5f, dirH.z * 1.2f), ns, 3);
    for (size_t i = 0; i < cuts.size(); ++i) {
      float k = glm::dot(dirH, cuts[i]);
      if (k > 1e-3f) r = std::min(r, cutAt[i] / k);
    }
    r *= rb * taper * std::min(1.0f, flat * 3.0f);
    glm::vec3 p = dirH * r + glm::vec3(0.0f, std::max(t, 0.02f) * height, 0.0f);
    float kink = 0.06f * height * valueNoise3({t * 2.0f, 0.0f, 0.0f}, ns + 1u);
    p.x += (lean.x * t * t) * height + kink * t, p.z += (lean.y * t * t) * height;
    return p;
  };
  return rockModel(shape, 28, 24, rng.range(0.0f, kTwoPi), 0.05f, {2.0f, 2.0f});
}

}  // namespace oe::kit
