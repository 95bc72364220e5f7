#include "core/scene/DefaultScene.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include <tbb/parallel_for.h>

#include "core/pick/Camera.h"
#include "core/scene/GroundProbe.h"
#include "core/scene/Placement.h"
#include "core/scene/StartCamera.h"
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

// The chunks of the columns within reach of the middle's centre (x, z), every height.
std::vector<ChunkCoord> middleChunks(const World& w, const DefaultLandmarks& at, float reach) {
  glm::vec3 c = 0.5f * (at.meadow + at.plateau);
  const Box& cb = w.chunkBox();
  ChunkCoord lo = chunkOf(IVec3(int(std::floor(c.x - reach)), 0, int(std::floor(c.z - reach))));
  ChunkCoord hi = chunkOf(IVec3(int(std::ceil(c.x + reach)), 0, int(std::ceil(c.z + reach))));
  std::vector<ChunkCoord> out;
  for (int z = std::max(lo.z, cb.min.z); z <= std::min(hi.z, cb.max.z - 1); ++z)
    for (int y = cb.min.y; y < cb.max.y; ++y)
      for (int x = std::max(lo.x, cb.min.x); x <= std::min(hi.x, cb.max.x - 1); ++x) out.push_back({x, y, z});
  return out;
}

CameraBookmark bookmark(const char* name, glm::vec3 eye, glm::vec3 target) {
  Camera c = Camera::lookAt(eye, target, 60.0f, 16.0f / 9.0f);
  return {name, c.position, c.yaw, c.pitch, c.fovYDegrees};
}

// Where the editor begins (the middle as the 256 m scene showed it, with the country beyond), the
// cave mouth from the valley, and the far country from above the plateau.
std::vector<CameraBookmark> defaultBookmarks(const DefaultLandmarks& at) {
  // The start: the overview of the 256 m default world, whose middle this scene keeps.
  Camera::Framing middle = Camera::overviewFraming(presetBounds("default", {256, 128, 256}));
  glm::vec3 startEye = middle.eye, startTarget = middle.target;
  glm::vec3 cave = at.caveMouth + glm::vec3(0, 3, 0), out = -glm::vec3(at.caveInward.x, 0, at.caveInward.z);
  glm::vec3 east = at.plateau + glm::vec3(116, 0, 313);  // south-east of the plateau, looking north-east
  return {bookmark(kStartBookmark, startEye, startTarget), bookmark("F5", startEye, startTarget),
          bookmark("F6", cave + 32.0f * out + glm::vec3(0, 8, 0), cave),
          bookmark("F7", {east.x, 160.0f, east.z}, {east.x + 400, 60.0f, east.z - 1100})};
}

}  // namespace

Result<Scene> makeDefaultScene() {
  Box b = presetBounds("default", kDefaultSceneSize);
  std::string err;
  auto gen = makeGenerator("default", kDefaultSceneSeed, b, &err);
  if (!gen) return Error{err};
  Scene scene(std::make_unique<World>(b), {"default", kDefaultSceneSeed});
  World& w = *scene.world;
  for (size_t i = 0; i < w.chunkCount(); ++i) w.markGenerated(w.chunkAt(i));
  w.setGeneratedBy(gen->origin());
  w.clearUnsaved();
  // The furnishing stands on the middle's ground; afterwards the world holds no voxels again, as a
  // new streamed world does (a session makes them when an edit or a probe needs them).
  DefaultLandmarks at = defaultLandmarks(kDefaultSceneSeed, b);
  std::vector<ChunkCoord> middle = middleChunks(w, at, 0.7f * at.width);
  tbb::parallel_for(size_t(0), middle.size(),
                    [&](size_t i) { generateWorldChunk(b, *gen, middle[i], *w.chunk(middle[i])); });
  Status furnished = furnishDefaultScene(scene, kDefaultSceneSeed);
  for (ChunkCoord c : middle) w.chunk(c)->fill(kAirVoxel);
  if (!furnished) return Error{furnished.error()};
  scene.settings.cameras = defaultBookmarks(at);
  return scene;
}

Status furnishDefaultScene(Scene& scene, uint32_t seed) {
  const World& w = *scene.world;
  DefaultLandmarks at = defaultLandmarks(seed, w.bounds(), scene.settings.generatorVersion);
  float X = at.width, rim = at.meadow.y + 1.5f;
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
