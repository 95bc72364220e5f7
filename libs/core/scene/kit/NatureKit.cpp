#include "core/scene/kit/NatureKit.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

#include "core/scene/kit/KitModels.h"

namespace oe {
namespace {

struct Generator {
  const char* name;
  Model (*build)(uint32_t seed);
};

constexpr Generator kGenerators[] = {
    {"broadleaf", kit::buildBroadleaf},
    {"conifer", kit::buildConifer},
    {"birch", kit::buildBirch},
    {"bush", kit::buildBush},
    {"grass", kit::buildGrass},
    {"flowers", kit::buildFlowers},
    {"rock_boulder", kit::buildRockBoulder},
    {"rock_slab", kit::buildRockSlab},
    {"rock_spire", kit::buildRockSpire},
    {"fallen_log", kit::buildFallenLog},
    {"stag", kit::buildStag},
};

// What every model gets: its name, unit normals (a last guard: builders already normalise), the
// highest card index, bounds.
void finish(Model& m, const char* name) {
  m.name = name;
  m.leafCards = 0;
  for (ModelPart& p : m.parts)
    for (ModelVertex& v : p.vertices) {
      float len = glm::length(v.normal);
      v.normal = len > 1e-6f && std::isfinite(len) ? v.normal / len : glm::vec3(0, 1, 0);
      m.leafCards = std::max(m.leafCards, v.card);
    }
  m.computeBounds();
}

}  // namespace

const std::vector<std::string>& natureKitGenerators() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const Generator& g : kGenerators) n.push_back(g.name);
    return n;
  }();
  return names;
}

std::optional<Model> buildNatureModel(const std::string& generator, uint32_t seed) {
  for (const Generator& g : kGenerators)
    if (generator == g.name) {
      Model m = g.build(seed);
      finish(m, g.name);
      return m;
    }
  return std::nullopt;
}

}  // namespace oe
