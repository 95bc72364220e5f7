#pragma once
// Pieces shared by the woody plants (trees, bush): curved tapering branches, and leaf cards
// oriented around a crown.
#include <cstdint>
#include <vector>

#include <glm/vec3.hpp>

#include "core/scene/Model.h"
#include "core/scene/kit/MeshBuilder.h"

namespace oe::kit {

using BranchRings = std::vector<TubeRing>;

// segments + 1 rings along the quadratic Bezier p0, p1, p2, radius tapering from r0 to r1.
BranchRings curvedBranch(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, float r0, float r1, int segments);
// Point at parameter t in [0, 1] (by ring index) of a branch, with its tangent and radius.
glm::vec3 branchPoint(const BranchRings& rings, float t, glm::vec3* tangent = nullptr,
                      float* radius = nullptr);

// Appends a branch as a bark tube, its tip capped (its base hides inside the parent).
void appendBranch(ModelPart& bark, const BranchRings& rings, int sides, float vPerMetre,
                  float uRepeat = 1.0f);

// One leaf card k: a quad whose texture grows from `base` along `growth` (texture bottom centre at
// the base), and, if `crossed`, a second quad at right angles through the same centre line. The
// front faces towards `outward` (away from the crown's centre), turned by `spin` about the growth
// axis; normals bend towards `outward` so the crown shades as one rounded mass.
void appendLeafCard(ModelPart& leaves, uint32_t card, glm::vec3 base, glm::vec3 growth, glm::vec3 outward,
                    float width, float height, float spin, bool crossed);

// A card's growth direction near a branch going `branchDir` on a crown whose outward direction is
// `out`: mostly along the crown's surface (so the card faces outwards, not edge-on), tilted out
// a little, turned at random about `out`.
glm::vec3 cardGrowth(glm::vec3 branchDir, glm::vec3 out, float turn);

// Scales every part about the origin so the highest vertex sits at `height`.
void fitHeight(Model& model, float height);
// Where a point lies relative to an axis-aligned ellipsoid: 1 on its surface.
float ellipsoidRadius(glm::vec3 p, glm::vec3 centre, glm::vec3 radii);

}  // namespace oe::kit
