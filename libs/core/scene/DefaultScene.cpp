#include "core/scene/DefaultScene.h"

#include <cmath>

#include "core/scene/GroundProbe.h"
#include "core/scene/Placement.h"
#include "core/voxel/generators/Presets.h"

namespace oe {
namespace {

struct Planting {
  const char* type;
  glm::vec3 centre;
  float radius, density;
  float heightMin = -1e9f;  // above the meadow's level only: its trees stand around it
  float slopeMax = -1.0f;
};

}  // namespace

Status furnishDefaultScene(Scene& scene, uint32_t seed) {
  const World& w = *scene.world;
  DefaultLandmarks at = defaultLandmarks(seed, w.bounds());
  float X = float(w.bounds().size().x), rim = at.meadow.y + 1.5f;
  const Planting plantings[] = {
      {"conifer", at.plateau, 0.16f * X, 0.009f, -1e9f, 25.0f},
      {"broadleaf", at.plateau, 0.16f * X, 0.003f, -1e9f, 25.0f},
      {"birch", at.plateau, 0.12f * X, 0.002f, -1e9f, 25.0f},
      {"fallen_log", at.plateau, 0.14f * X, 0.0006f, -1e9f, 15.0f},
      {"broadleaf", at.meadow, at.meadowRadius + 22.0f, 0.004f, rim, 30.0f},
      {"birch", at.meadow, at.meadowRadius + 22.0f, 0.003f, rim, 30.0f},
      {"bush", at.meadow, at.meadowRadius + 16.0f, 0.006f, rim},
      {"grass", at.meadow, 0.8f * at.meadowRadius, 0.45f},
      {"flowers", at.meadow, 0.7f * at.meadowRadius, 0.06f},
      {"bush", at.valley, 0.12f * X, 0.006f},
      {"grass", at.valley, 0.1f * X, 0.08f},
      {"rock_boulder", at.valley, 0.15f * X, 0.0015f},
  };
  UndoStack undo;  // the scene's start is not an edit
  SceneRefs refs{*scene.world, scene.instances, scene.catalog, undo};
  uint32_t n = 0;
  for (const Planting& p : plantings) {
    ScatterParams sp;
    auto type = scene.catalog.indexOf(p.type);
    if (!type) return Error{std::string("the built-in kit has no ") + p.type};
    sp.type = *type;
    sp.centre = p.centre;
    sp.radius = p.radius;
    sp.density = p.density;
    sp.heightMin = p.heightMin;
    sp.slopeMaxDegrees = p.slopeMax;
    sp.seed = seed * 977u + ++n;
    if (auto r = scatter(refs, sp); !r) return Error{r.error()};
  }
  // The stag, a few metres out of the cave, looking into the valley.
  glm::vec3 out = at.caveMouth - 5.0f * glm::vec3(at.caveInward.x, 0.0f, at.caveInward.z);
  auto ground = probeGround(w, out.x, out.z, at.caveMouth.y, at.caveMouth.y - 12.0f, at.caveMouth.y + 12.0f);
  if (!ground) return Error{"no ground in front of the default scene's cave"};
  auto stag = scene.catalog.indexOf("stag");
  if (!stag) return Error{"the built-in kit has no stag"};
  if (auto r = placeModel(refs, {*stag, ground->point, ground->normal, -at.caveInward, 7}); !r)
    return Error{r.error()};
  return {};
}

}  // namespace oe
