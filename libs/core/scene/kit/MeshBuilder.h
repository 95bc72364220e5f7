#pragma once
// Mesh-building helpers for the procedural nature kit: tubes along polylines, cones, lumpy blobs,
// boxes and leaf cards, appended to a ModelPart. Every triangle is counter-clockwise seen from
// outside; closed shapes (capped tubes, cones, blobs, boxes) are watertight once vertices are
// welded by position (seams only duplicate vertices for their uv).
#include <cstdint>
#include <functional>
#include <span>
#include <vector>

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>
#include <glm/vec4.hpp>

#include "core/scene/Model.h"

namespace oe::kit {

using Loop = std::vector<glm::vec3>;  // a closed ring of points, without the seam repeat
// uv of a point of a fan or cap; `around` is its place on the loop, 0..1.
using UvFn = std::function<glm::vec2(glm::vec3 position, float around)>;

uint32_t addVertex(ModelPart& part, glm::vec3 position, glm::vec2 uv, glm::vec3 normal = {0, 1, 0},
                   uint32_t card = 0);
void addTriangle(ModelPart& part, uint32_t a, uint32_t b, uint32_t c);

struct TubeRing {
  glm::vec3 centre{0.0f};
  float radius = 0.1f;
  glm::vec2 squash{1.0f, 1.0f};  // scale across (side, up) for elliptic sections
};

struct TubeOptions {
  int sides = 8;
  float vPerMetre = 1.0f;  // 1 / the length one texture repeat covers
  float vStart = 0.0f;
  float uRepeat = 1.0f;  // texture repeats around the tube
  bool capStart = false, capEnd = true;
  float capBulge = 0.0f;      // cap centre pushed out by this times the mean radius (rounded ends)
  glm::vec3 upHint{0, 1, 0};  // the section's "up" follows this, projected (for squash)
  uint32_t card = 0;
};

// Loops around each ring, oriented counter-clockwise about the path direction, with frames
// carried along by parallel transport so the tube does not twist.
std::vector<Loop> tubeLoops(std::span<const TubeRing> rings, int sides, glm::vec3 upHint);
// The side surface between consecutive loops (same point count); u wraps around, v per loop.
void appendLoopStrip(ModelPart& part, std::span<const Loop> loops, std::span<const float> v, float uRepeat,
                     uint32_t card = 0);
// Triangles from a loop to an apex. `atEnd`: the apex lies ahead of the loop's direction (an end
// cap or a cone tip); otherwise behind (a start cap).
void appendLoopFan(ModelPart& part, const Loop& loop, glm::vec3 apex, bool atEnd, const UvFn& uv,
                   uint32_t card = 0);

struct TubeEnds {
  Loop first, last;
};
TubeEnds appendTube(ModelPart& part, std::span<const TubeRing> rings, const TubeOptions& options);

// A closed cone: side from the base loop to the tip, and a flat base.
void appendCone(ModelPart& part, glm::vec3 base, glm::vec3 tip, float radius, int sides, const UvFn& uv,
                uint32_t card = 0);

// A closed latitude-longitude sphere, poles on +-y, whose point in unit direction d is shape(d)
// (an ellipsoid, a lumpy rock). u wraps around y (uvRepeat.x times), v runs pole to pole.
void appendBlob(ModelPart& part, int sides, int rings, const std::function<glm::vec3(glm::vec3)>& shape,
                glm::vec2 uvRepeat, uint32_t card = 0);

// A closed box along the given (unit, orthogonal, right-handed) axes; uv is metres / uvScale.
void appendBox(ModelPart& part, glm::vec3 centre, glm::vec3 halfExtents, glm::vec3 axisX, glm::vec3 axisY,
               float uvScale, uint32_t card = 0);

// One leaf card: a quad centred at `centre` spanning +-halfRight and +-halfUp, front face (CCW)
// towards cross(halfRight, halfUp). The texture's top row (v = uvRect.y) lies at +halfUp. Cutout
// parts are drawn double-sided, so one quad is enough. Every vertex carries `card`.
void appendCard(ModelPart& part, glm::vec3 centre, glm::vec3 halfRight, glm::vec3 halfUp, glm::vec3 normal,
                glm::vec4 uvRect, uint32_t card);

// Area-weighted smooth normals. Vertices at the same position (uv seams, caps) share the normals of
// the faces around that position whose normal lies within the crease angle of their own faces',
// so seams vanish but cap edges stay sharp.
void computeSmoothNormals(ModelPart& part, float creaseCos = 0.5f);

}  // namespace oe::kit
