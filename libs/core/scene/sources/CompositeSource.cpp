// A model made of other sources' models, each moved, turned and scaled (the thesis's composite of
// trunk, leaf cards and billboard parts). Billboards become their crossed quads here.
#include <cmath>

#include <glm/geometric.hpp>

#include "core/scene/sources/Sources.h"

namespace oe {

Result<Model> CompositeSource::load(const ModelLoadContext& ctx) const {
  Model out;
  out.name = "composite";
  for (const ModelSourceSpec::Part& p : parts_) {
    Result<Model> child = loadModel(p.source, ctx);
    if (!child) return Error{"composite part: " + child.error()};
    Model& m = child.value();
    float yaw = p.yawDegrees * 0.017453292f, c = std::cos(yaw), s = std::sin(yaw);
    auto turn = [&](glm::vec3 v) { return glm::vec3(c * v.x + s * v.z, v.y, -s * v.x + c * v.z); };
    int textureBase = int(out.textures.size());
    uint32_t cardBase = out.leafCards;
    for (Image8& t : m.textures) out.textures.push_back(std::move(t));
    for (ModelPart& part : m.parts) {
      for (ModelVertex& v : part.vertices) {
        v.position = turn(v.position * p.scale) + p.offset;
        v.normal = glm::normalize(turn(v.normal));
        if (v.card) v.card += cardBase;
      }
      part.texture += textureBase;
      out.parts.push_back(std::move(part));
    }
    out.leafCards += m.leafCards;
  }
  out.computeBounds();
  return out;
}

}  // namespace oe
