// Fallen log: a bark tube lying along x on the ground, gently bent and knobbly, with two broken
// ends (jagged splinters of end-grain wood round a recessed or protruding core) and a couple of
// snapped branch stubs. Closed, so it can be seen from any side.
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

Model buildFallenLog(uint32_t seed) {
  KitRandom rng(seed, 0x106u);
  Model m;
  m.textures = {kitTexture(KitTexture::Bark), kitTexture(KitTexture::Wood)};
  ModelPart bark{"bark", PartKind::Opaque, 0, {}, {}}, ends{"ends", PartKind::Opaque, 1, {}, {}};

  float L = rng.range(4.2f, 5.2f);
  float r0 = rng.range(0.23f, 0.27f);
  uint32_t ns = uint32_t(rng.next());
  const int nRings = 28, sides = 16;
  std::vector<TubeRing> rings;
  for (int i = 0; i < nRings; ++i) {
    float t = float(i) / float(nRings - 1);
    float x = (t - 0.5f) * L;
    float r = r0 * (1.0f + 0.07f * valueNoise3({x * 1.4f, 0.0f, 0.0f}, ns)) * (1.04f - 0.08f * t);
    glm::vec3 c(x, r0, 0.14f * valueNoise3({x * 0.3f, 2.0f, 0.0f}, ns));
    c.y += 0.03f * valueNoise3({x * 0.5f, 4.0f, 0.0f}, ns);
    rings.push_back({c, r, {1.0f, 0.93f}});  // a little flattened by its weight
  }
  std::vector<Loop> loops = tubeLoops(rings, sides, {0, 1, 0});
  std::vector<float> v(loops.size());
  for (size_t i = 0; i < v.size(); ++i) v[i] = (rings[i].centre.x + 0.5f * L) / 1.6f;
  appendLoopStrip(bark, loops, v, 2.0f);

  // Broken ends: bark edge -> splintered band -> inner band -> core, in the end-grain texture.
  for (int e = 0; e < 2; ++e) {
    bool atEnd = e == 1;
    const Loop& outer = atEnd ? loops.back() : loops.front();
    const TubeRing& ring = atEnd ? rings.back() : rings.front();
    glm::vec3 axis = glm::normalize(atEnd ? rings.back().centre - rings[nRings - 2].centre
                                          : rings.front().centre - rings[1].centre);  // outwards
    std::vector<float> jag(static_cast<size_t>(sides));
    for (float& j : jag) j = rng.uniform();
    Loop mid(static_cast<size_t>(sides)), inner(static_cast<size_t>(sides));
    for (int j = 0; j < sides; ++j) {
      // Splinters: smoothed random lengths, a few long ones.
      float a = jag[size_t(j)], b = jag[size_t((j + 1) % sides)], c = jag[size_t((j + sides - 1) % sides)];
      float s = 0.5f * a + 0.25f * (b + c);
      float len = 0.02f + 0.28f * s * s * s;
      glm::vec3 rel = outer[size_t(j)] - ring.centre;
      mid[size_t(j)] = ring.centre + rel * 0.82f + axis * len;
      inner[size_t(j)] = ring.centre + rel * 0.45f + axis * (0.5f * len + rng.range(0.0f, 0.05f));
    }
    glm::vec3 core = ring.centre + axis * rng.range(-0.06f, 0.08f);
    size_t first = ends.vertices.size();
    std::vector<Loop> band =
        atEnd ? std::vector<Loop>{outer, mid, inner} : std::vector<Loop>{inner, mid, outer};
    float vv[3] = {0.0f, 0.5f, 1.0f};
    appendLoopStrip(ends, band, vv, 1.0f);
    appendLoopFan(ends, inner, core, atEnd, [](glm::vec3, float) { return glm::vec2(0.5f); });
    // End grain: planar uv across the section, rings of the texture round the log's axis.
    glm::vec3 side = glm::normalize(glm::cross(glm::vec3(0, 1, 0), axis)), up = glm::cross(axis, side);
    for (size_t k = first; k < ends.vertices.size(); ++k) {
      glm::vec3 rel = ends.vertices[k].position - ring.centre;
      ends.vertices[k].uv =
          glm::vec2(0.5f) + glm::vec2(glm::dot(rel, side), -glm::dot(rel, up)) / (2.1f * ring.radius);
    }
  }

  // Snapped branch stubs, pointing sideways or up, never into the ground.
  int stubs = rng.rangeInt(1, 3);
  for (int i = 0; i < stubs; ++i) {
    float t = rng.range(0.2f, 0.8f);
    const TubeRing& ring = rings[size_t(t * float(nRings - 1))];
    float a = rng.range(0.2f, kPi - 0.2f);
    glm::vec3 d = glm::normalize(glm::vec3(rng.symmetric(0.4f), ksin(a), kcos(a)));
    glm::vec3 base = ring.centre + d * (0.4f * ring.radius);
    glm::vec3 end = ring.centre + d * (ring.radius + rng.range(0.12f, 0.28f));
    float r = rng.range(0.05f, 0.08f);
    // A short, slightly tapering stub with a flat snapped end; its base is hidden in the log.
    TubeRing stub[3] = {{base, r}, {glm::mix(base, end, 0.6f), r * 0.95f}, {end, r * 0.8f}};
    TubeOptions o;
    o.sides = 7, o.capStart = true, o.capEnd = false, o.vPerMetre = 1.0f / 1.6f;
    TubeEnds tubeEnds = appendTube(bark, stub, o);
    glm::vec3 su = anyPerpendicular(d), sv = glm::cross(d, su);
    float rEnd = r * 0.8f;
    appendLoopFan(ends, tubeEnds.last, end, true, [&](glm::vec3 p, float) {
      return glm::vec2(0.5f) + glm::vec2(glm::dot(p - end, su), glm::dot(p - end, sv)) / (2.1f * rEnd);
    });
  }

  computeSmoothNormals(bark);
  computeSmoothNormals(ends, 0.3f);
  m.parts.push_back(std::move(bark));
  m.parts.push_back(std::move(ends));
  // Rest on the ground: the lowest point at y = 0.
  float lo = 1e30f;
  for (const ModelPart& p : m.parts)
    for (const ModelVertex& vx : p.vertices) lo = std::min(lo, vx.position.y);
  for (ModelPart& p : m.parts)
    for (ModelVertex& vx : p.vertices) vx.position.y -= lo;
  return m;
}

}  // namespace oe::kit
