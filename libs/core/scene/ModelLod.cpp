#include "core/scene/ModelLod.h"

#include <meshoptimizer.h>

#include <cmath>
#include <map>

namespace oe {

Model simplifiedModel(const Model& m, float keepCards, float triangleRatio) {
  Model out = m;
  out.name = m.name + " (simplified)";
  float grow = std::sqrt(1.0f / std::max(keepCards, 0.05f));  // same total card area
  for (ModelPart& p : out.parts) {
    if (p.kind == PartKind::Opaque && p.indices.size() > 300) {
      std::vector<uint32_t> idx(p.indices.size());
      size_t target = size_t(double(p.indices.size() / 3) * triangleRatio) * 3;
      size_t n = meshopt_simplify(idx.data(), p.indices.data(), p.indices.size(), &p.vertices[0].position.x,
                                  p.vertices.size(), sizeof(ModelVertex), target, 0.02f,
                                  meshopt_SimplifyLockBorder, nullptr);
      if (n >= 3) {
        idx.resize(n);
        p.indices = std::move(idx);
      }
      continue;
    }
    if (p.kind != PartKind::Cutout) continue;
    // Cards: drop those the fixed draw rejects, grow the others about their centres.
    std::map<uint32_t, std::pair<glm::vec3, int>> centres;
    for (const ModelVertex& v : p.vertices)
      if (v.card) centres[v.card].first += v.position, centres[v.card].second++;
    std::vector<uint32_t> kept;
    for (size_t t = 0; t + 2 < p.indices.size(); t += 3) {
      uint32_t card = p.vertices[p.indices[t]].card;
      if (card && !keepLeafCard(0x5EEDu, card, 1.0f - keepCards)) continue;
      kept.insert(kept.end(), p.indices.begin() + long(t), p.indices.begin() + long(t) + 3);
    }
    for (ModelVertex& v : p.vertices) {
      if (!v.card) continue;
      glm::vec3 c = centres[v.card].first / float(centres[v.card].second);
      v.position = c + (v.position - c) * grow;
    }
    p.indices = std::move(kept);
  }
  out.computeBounds();
  return out;
}

}  // namespace oe
