#include "core/scene/kit/KitTree.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"

namespace oe::kit {

BranchRings curvedBranch(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, float r0, float r1, int segments) {
  BranchRings rings;
  for (int i = 0; i <= segments; ++i) {
    float t = float(i) / float(segments);
    glm::vec3 p = p0 * ((1 - t) * (1 - t)) + p1 * (2 * t * (1 - t)) + p2 * (t * t);
    rings.push_back({p, lerpf(r0, r1, t)});
  }
  return rings;
}

glm::vec3 branchPoint(const BranchRings& rings, float t, glm::vec3* tangent, float* radius) {
  float f = clamp01(t) * float(rings.size() - 1);
  size_t i = std::min(size_t(f), rings.size() - 2);
  float k = f - float(i);
  if (tangent) *tangent = glm::normalize(rings[i + 1].centre - rings[i].centre);
  if (radius) *radius = lerpf(rings[i].radius, rings[i + 1].radius, k);
  return glm::mix(rings[i].centre, rings[i + 1].centre, k);
}

void appendBranch(ModelPart& bark, const BranchRings& rings, int sides, float vPerMetre, float uRepeat) {
  TubeOptions o;
  o.sides = sides;
  o.vPerMetre = vPerMetre;
  o.uRepeat = uRepeat;
  o.capStart = false;
  o.capEnd = true;
  o.capBulge = 0.5f;
  appendTube(bark, rings, o);
}

void appendLeafCard(ModelPart& leaves, uint32_t card, glm::vec3 base, glm::vec3 growth, glm::vec3 outward,
                    float width, float height, float spin, bool crossed) {
  glm::vec3 up = glm::normalize(growth);
  glm::vec3 out = glm::dot(outward, outward) > 1e-12f ? glm::normalize(outward) : glm::vec3(0, 1, 0);
  glm::vec3 n = out - up * glm::dot(out, up);
  n = glm::dot(n, n) > 1e-6f ? glm::normalize(n) : anyPerpendicular(up);
  n = rotateAround(n, up, spin);
  glm::vec3 centre = base + up * (0.5f * height);
  int quads = crossed ? 2 : 1;
  for (int q = 0; q < quads; ++q) {
    glm::vec3 face = q == 0 ? n : glm::cross(up, n);
    if (glm::dot(face, out) < 0.0f) face = -face;
    glm::vec3 right = glm::cross(up, face);  // cross(right, up) = face: the front looks outwards
    glm::vec3 normal = glm::normalize(face * 0.5f + out);
    appendCard(leaves, centre, right * (0.5f * width), up * (0.5f * height), normal, {0.0f, 0.0f, 1.0f, 1.0f},
               card);
  }
}

glm::vec3 cardGrowth(glm::vec3 branchDir, glm::vec3 out, float turn) {
  glm::vec3 t = branchDir - out * glm::dot(branchDir, out);
  t = glm::dot(t, t) > 1e-4f ? glm::normalize(t) : anyPerpendicular(out);
  t = rotateAround(t, out, turn);
  return glm::normalize(t + out * 0.45f);
}

void fitHeight(Model& model, float height) {
  float top = 0.0f;
  for (const ModelPart& p : model.parts)
    for (const ModelVertex& v : p.vertices) top = std::max(top, v.position.y);
  if (top <= 0.0f) return;
  float s = height / top;
  for (ModelPart& p : model.parts)
    for (ModelVertex& v : p.vertices) v.position *= s;
}

float ellipsoidRadius(glm::vec3 p, glm::vec3 centre, glm::vec3 radii) {
  return glm::length((p - centre) / radii);
}

}  // namespace oe::kit
