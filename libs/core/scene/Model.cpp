#include "core/scene/Model.h"

#include <glm/common.hpp>

namespace oe {

size_t Model::triangleCount() const {
  size_t n = 0;
  for (const ModelPart& p : parts) n += p.indices.size() / 3;
  return n;
}

void Model::computeBounds() {
  glm::vec3 lo(1e30f), hi(-1e30f);
  for (const ModelPart& p : parts)
    for (const ModelVertex& v : p.vertices) lo = glm::min(lo, v.position), hi = glm::max(hi, v.position);
  if (billboard) {
    lo = glm::min(lo, glm::vec3(-0.5f * billboard->size.x, 0.0f, -0.5f * billboard->size.x));
    hi = glm::max(hi, glm::vec3(0.5f * billboard->size.x, billboard->size.y, 0.5f * billboard->size.x));
  }
  if (lo.x > hi.x) lo = hi = glm::vec3(0.0f);
  boundsMin = lo, boundsMax = hi;
}

uint32_t leafCardHash(uint32_t seed, uint32_t card) {
  // PCG-style integer hash (Jarzynski & Olano 2020); 32-bit operations only, so GLSL matches.
  uint32_t h = seed ^ (card * 0x9E3779B9u);
  h = h * 747796405u + 2891336453u;
  h = ((h >> ((h >> 28u) + 4u)) ^ h) * 277803737u;
  return (h >> 22u) ^ h;
}

bool keepLeafCard(uint32_t seed, uint32_t card, float cutoff) {
  if (card == 0) return true;
  float u = float(leafCardHash(seed, card) >> 8) * (1.0f / 16777216.0f);  // [0, 1)
  return u >= cutoff;
}

}  // namespace oe
