#include "core/scene/kit/MeshBuilder.h"

#include <algorithm>
#include <cstring>
#include <tuple>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitMath.h"

namespace oe::kit {

uint32_t addVertex(ModelPart& part, glm::vec3 position, glm::vec2 uv, glm::vec3 normal, uint32_t card) {
  part.vertices.push_back({position, normal, uv, card});
  return uint32_t(part.vertices.size() - 1);
}

void addTriangle(ModelPart& part, uint32_t a, uint32_t b, uint32_t c) {
  part.indices.insert(part.indices.end(), {a, b, c});
}

std::vector<Loop> tubeLoops(std::span<const TubeRing> rings, int sides, glm::vec3 upHint) {
  size_t n = rings.size();
  std::vector<Loop> loops(n);
  if (n < 2) return loops;
  glm::vec3 lastTangent(0, 0, 1);
  auto tangentAt = [&](size_t i) {
    glm::vec3 d = rings[std::min(i + 1, n - 1)].centre - rings[i > 0 ? i - 1 : 0].centre;
    float l = glm::length(d);
    if (l > 1e-7f) lastTangent = d / l;  // coincident centres keep the previous direction
    return lastTangent;
  };
  glm::vec3 t = tangentAt(0);
  glm::vec3 up = upHint - t * glm::dot(upHint, t);
  up = glm::dot(up, up) > 1e-8f ? glm::normalize(up) : anyPerpendicular(t);
  // Angles once, so every loop uses bit-identical cosines.
  std::vector<float> c(static_cast<size_t>(sides)), s(static_cast<size_t>(sides));
  for (int j = 0; j < sides; ++j)
    c[size_t(j)] = kcos(kTwoPi * float(j) / float(sides)),
    s[size_t(j)] = ksin(kTwoPi * float(j) / float(sides));
  for (size_t i = 0; i < n; ++i) {
    if (i > 0) {
      // Parallel transport: remove from the previous up its component along the new tangent.
      t = tangentAt(i);
      glm::vec3 u2 = up - t * glm::dot(up, t);
      up = glm::dot(u2, u2) > 1e-8f ? glm::normalize(u2) : anyPerpendicular(t);
    }
    glm::vec3 side = glm::cross(up, t);  // (side, up, t) is right-handed, so angles run CCW about t
    const TubeRing& r = rings[i];
    Loop& loop = loops[i];
    loop.resize(size_t(sides));
    for (int j = 0; j < sides; ++j)
      loop[size_t(j)] = r.centre + side * (r.radius * r.squash.x * c[size_t(j)]) +
                        up * (r.radius * r.squash.y * s[size_t(j)]);
  }
  return loops;
}

void appendLoopStrip(ModelPart& part, std::span<const Loop> loops, std::span<const float> v, float uRepeat,
                     uint32_t card) {
  if (loops.size() < 2) return;
  size_t sides = loops[0].size();
  uint32_t base = uint32_t(part.vertices.size());
  for (size_t i = 0; i < loops.size(); ++i)
    for (size_t j = 0; j <= sides; ++j)  // the seam point twice, with u = 0 and u = uRepeat
      addVertex(part, loops[i][j % sides], {uRepeat * float(j) / float(sides), v[i]}, {0, 1, 0}, card);
  uint32_t row = uint32_t(sides + 1);
  for (uint32_t i = 0; i + 1 < loops.size(); ++i)
    for (uint32_t j = 0; j < sides; ++j) {
      uint32_t a = base + i * row + j, b = a + 1, c = a + row, d = c + 1;
      addTriangle(part, a, b, d);
      addTriangle(part, a, d, c);
    }
}

void appendLoopFan(ModelPart& part, const Loop& loop, glm::vec3 apex, bool atEnd, const UvFn& uv,
                   uint32_t card) {
  size_t sides = loop.size();
  for (size_t j = 0; j < sides; ++j) {
    float a0 = float(j) / float(sides), a1 = float(j + 1) / float(sides);
    glm::vec3 p0 = loop[j], p1 = loop[(j + 1) % sides];
    // One apex vertex per triangle, so its uv can follow the slice (no smeared seam).
    uint32_t i0 = addVertex(part, p0, uv(p0, a0), {0, 1, 0}, card);
    uint32_t i1 = addVertex(part, p1, uv(p1, a1), {0, 1, 0}, card);
    uint32_t ia = addVertex(part, apex, uv(apex, 0.5f * (a0 + a1)), {0, 1, 0}, card);
    if (atEnd)
      addTriangle(part, ia, i0, i1);
    else
      addTriangle(part, ia, i1, i0);
  }
}

TubeEnds appendTube(ModelPart& part, std::span<const TubeRing> rings, const TubeOptions& o) {
  TubeEnds ends;
  if (rings.size() < 2) return ends;
  std::vector<Loop> loops = tubeLoops(rings, o.sides, o.upHint);
  std::vector<float> v(rings.size());
  float len = 0.0f;
  for (size_t i = 0; i < rings.size(); ++i) {
    if (i > 0) len += glm::length(rings[i].centre - rings[i - 1].centre);
    v[i] = o.vStart + len * o.vPerMetre;
  }
  appendLoopStrip(part, loops, v, o.uRepeat, o.card);
  auto capUv = [&](float vCap) {
    return [vCap, &o](glm::vec3, float around) { return glm::vec2(o.uRepeat * around, vCap); };
  };
  if (o.capStart) {
    const TubeRing& r = rings.front();
    glm::vec3 t = glm::normalize(rings[1].centre - r.centre);
    float bulge = o.capBulge * r.radius * 0.5f * (r.squash.x + r.squash.y);
    appendLoopFan(part, loops.front(), r.centre - t * bulge, false, capUv(v.front() - bulge * o.vPerMetre),
                  o.card);
  }
  if (o.capEnd) {
    const TubeRing& r = rings.back();
    glm::vec3 t = glm::normalize(r.centre - rings[rings.size() - 2].centre);
    float bulge = o.capBulge * r.radius * 0.5f * (r.squash.x + r.squash.y);
    appendLoopFan(part, loops.back(), r.centre + t * bulge, true, capUv(v.back() + bulge * o.vPerMetre),
                  o.card);
  }
  ends.first = loops.front();
  ends.last = loops.back();
  return ends;
}

void appendCone(ModelPart& part, glm::vec3 base, glm::vec3 tip, float radius, int sides, const UvFn& uv,
                uint32_t card) {
  glm::vec3 axis = glm::normalize(tip - base);
  TubeRing ring{base, radius};
  TubeRing ahead{base + axis * radius, radius};  // only sets the loop's direction
  TubeRing pair[2] = {ring, ahead};
  Loop loop = tubeLoops(pair, sides, anyPerpendicular(axis))[0];
  appendLoopFan(part, loop, tip, true, uv, card);
  appendLoopFan(part, loop, base, false, uv, card);
}

void appendBlob(ModelPart& part, int sides, int rings, const std::function<glm::vec3(glm::vec3)>& shape,
                glm::vec2 uvRepeat, uint32_t card) {
  // rings - 1 latitude loops, from the bottom pole up, each counter-clockwise about +y: the strip
  // then faces outwards, like a tube running upwards.
  std::vector<float> c(static_cast<size_t>(sides)), s(static_cast<size_t>(sides));
  for (int j = 0; j < sides; ++j) {
    float a = kTwoPi * float(j) / float(sides);
    c[size_t(j)] = kcos(a), s[size_t(j)] = ksin(a);
  }
  std::vector<Loop> loops;
  std::vector<float> v;
  for (int i = 1; i < rings; ++i) {
    float lat = -0.5f * kPi + kPi * float(i) / float(rings);
    float cy = ksin(lat), cr = kcos(lat);
    Loop loop(static_cast<size_t>(sides));
    // Going CCW about +y when seen from above means x = cos, z = -sin.
    for (int j = 0; j < sides; ++j) loop[size_t(j)] = shape({cr * c[size_t(j)], cy, -cr * s[size_t(j)]});
    loops.push_back(std::move(loop));
    v.push_back(uvRepeat.y * (1.0f - float(i) / float(rings)));  // v = 0 at the top, like image rows
  }
  appendLoopStrip(part, loops, v, uvRepeat.x, card);
  glm::vec3 bottom = shape({0, -1, 0}), top = shape({0, 1, 0});
  appendLoopFan(
      part, loops.front(), bottom, false,
      [&](glm::vec3, float a) { return glm::vec2(uvRepeat.x * a, uvRepeat.y); }, card);
  appendLoopFan(
      part, loops.back(), top, true, [&](glm::vec3, float a) { return glm::vec2(uvRepeat.x * a, 0.0f); },
      card);
}

void appendBox(ModelPart& part, glm::vec3 centre, glm::vec3 h, glm::vec3 ax, glm::vec3 ay, float uvScale,
               uint32_t card) {
  glm::vec3 az = glm::cross(ax, ay);
  // Corners once, so faces meeting at a corner share its exact position (watertight when welded).
  glm::vec3 corner[8];
  for (int i = 0; i < 8; ++i)
    corner[i] = centre + ax * (h.x * ((i & 1) ? 1.0f : -1.0f)) + ay * (h.y * ((i & 2) ? 1.0f : -1.0f)) +
                az * (h.z * ((i & 4) ? 1.0f : -1.0f));
  // Faces as corner bits, counter-clockwise seen from outside.
  static const int faces[6][4] = {{1, 3, 7, 5}, {0, 4, 6, 2}, {2, 6, 7, 3},
                                  {0, 1, 5, 4}, {4, 5, 7, 6}, {0, 2, 3, 1}};
  glm::vec3 halves[3] = {ax * h.x, ay * h.y, az * h.z};
  for (int f = 0; f < 6; ++f) {
    glm::vec3 n = glm::normalize(halves[f / 2] * (f % 2 == 0 ? 1.0f : -1.0f));
    const int* q = faces[f];
    float la = glm::length(corner[q[1]] - corner[q[0]]) / uvScale,
          lb = glm::length(corner[q[3]] - corner[q[0]]) / uvScale;
    glm::vec2 uv[4] = {{0, lb}, {la, lb}, {la, 0}, {0, 0}};
    uint32_t i0 = uint32_t(part.vertices.size());
    for (int k = 0; k < 4; ++k) addVertex(part, corner[q[k]], uv[k], n, card);
    addTriangle(part, i0, i0 + 1, i0 + 2);
    addTriangle(part, i0, i0 + 2, i0 + 3);
  }
}

void appendCard(ModelPart& part, glm::vec3 centre, glm::vec3 r, glm::vec3 u, glm::vec3 normal, glm::vec4 uv,
                uint32_t card) {
  uint32_t i0 = addVertex(part, centre - r - u, {uv.x, uv.w}, normal, card);
  addVertex(part, centre + r - u, {uv.z, uv.w}, normal, card);
  addVertex(part, centre + r + u, {uv.z, uv.y}, normal, card);
  addVertex(part, centre - r + u, {uv.x, uv.y}, normal, card);
  addTriangle(part, i0, i0 + 1, i0 + 2);
  addTriangle(part, i0, i0 + 2, i0 + 3);
}

void computeSmoothNormals(ModelPart& part, float creaseCos) {
  size_t nv = part.vertices.size(), nf = part.indices.size() / 3;
  std::vector<glm::vec3> face(nf);  // area-weighted (twice the area)
  std::vector<glm::vec3> own(nv, glm::vec3(0.0f));
  for (size_t f = 0; f < nf; ++f) {
    const uint32_t* t = &part.indices[3 * f];
    glm::vec3 a = part.vertices[t[0]].position, b = part.vertices[t[1]].position,
              c = part.vertices[t[2]].position;
    face[f] = glm::cross(b - a, c - a);
    for (int k = 0; k < 3; ++k) own[t[k]] += face[f];
  }
  // Group vertices by exact position: sort indices by the position's bits (deterministic order).
  auto key = [&](uint32_t i) {
    uint32_t k[3];
    std::memcpy(k, &part.vertices[i].position, 12);
    return std::make_tuple(k[0], k[1], k[2]);
  };
  std::vector<uint32_t> order(nv);
  for (uint32_t i = 0; i < nv; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return key(a) < key(b); });
  std::vector<uint32_t> group(nv);
  std::vector<std::vector<uint32_t>> groupFaces;
  for (size_t i = 0; i < nv; ++i) {
    if (i == 0 || key(order[i]) != key(order[i - 1])) groupFaces.emplace_back();
    group[order[i]] = uint32_t(groupFaces.size() - 1);
  }
  for (uint32_t f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) groupFaces[group[part.indices[3 * f + k]]].push_back(f);
  for (uint32_t i = 0; i < nv; ++i) {
    glm::vec3 mine = own[i];
    float ml = glm::length(mine);
    glm::vec3 sum(0.0f);
    if (ml > 0.0f) {
      mine /= ml;
      for (uint32_t f : groupFaces[group[i]]) {
        float fl = glm::length(face[f]);
        if (fl > 0.0f && glm::dot(face[f] / fl, mine) >= creaseCos) sum += face[f];
      }
    }
    float sl = glm::length(sum);
    part.vertices[i].normal = sl > 0.0f ? sum / sl : (ml > 0.0f ? mine : glm::vec3(0, 1, 0));
  }
}

}  // namespace oe::kit
