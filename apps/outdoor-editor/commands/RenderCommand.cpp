// outdoor-editor render [SCENE] --out shot.png [--size WxH] [--camera EX,EY,EZ:TX,TY,TZ] [--fov DEG]
//                       [--sun AZ,EL] [--brush X,Y,Z,R] [--no-shadows] [--raster pipeline|compute|auto]
//                       [--samples N] [--fast] [--lod] [--validation]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <set>

#include "commands/Command.h"
#include "commands/Parse.h"
#include "commands/SceneLoading.h"
#include "core/image/Png.h"
#include "core/mesh/LodTerrain.h"
#include "core/mesh/MarchingCubes.h"
#include "core/pick/Frustum.h"
#include "core/scene/DefaultScene.h"
#include "core/scene/StartCamera.h"
#include "core/voxel/generators/Generator.h"
#include "render/RasterChoice.h"
#include "render/Renderer.h"
#include "render/vk/OffscreenTarget.h"
#include "render/vk/VulkanContext.h"

namespace oe::cli {

namespace {

void printRasterChoice(const render::RasterTiming& t) {
  std::printf("raster: auto chose %s (pipeline %.2f ms, compute %.2f ms)\n", render::rasterPathName(t.faster),
              t.pipelineMs, t.computeMs);
}

struct RenderOpts {
  std::string scene, out, size = "1280x720", camera, sun, brush, bookmark;
  float fov = 60.0f;
  int samples = 2;
  bool noShadows = false, validation = false, fast = false, lod = false;
  bool fovGiven = false;  // --fov was given: it overrides a bookmark's
  std::string raster = "pipeline";
};
// The scene named (or the built-in default scene) with its models' library.
Scene sceneFor(const RenderOpts& o) {
  // Levels of detail read only the edited chunks and generate the rest themselves.
  if (!o.scene.empty()) return loadSceneOrThrow(o.scene, o.lod ? WorldLoad::EditedOnly : WorldLoad::Whole);
  auto scene = makeDefaultScene();
  if (!scene) throw UserError(scene.error());
  return std::move(scene.value());
}

// The camera: --camera, else the scene's bookmark named, else where its view starts.
Camera cameraFor(const RenderOpts& o, const Scene& scene, float aspect) {
  Camera cam = startCamera(scene, o.fov, aspect);
  cam.aspect = aspect;
  if (!o.camera.empty()) {
    auto v = parseFloats(o.camera, 6, "--camera", ",:");
    glm::vec3 eye(v[0], v[1], v[2]), target(v[3], v[4], v[5]);
    if (glm::length(target - eye) < 1e-3f) throw UserError("--camera eye and target must differ");
    cam = Camera::lookAt(eye, target, o.fov, aspect);
  }
  if (!o.bookmark.empty()) {
    auto it = std::find_if(scene.settings.cameras.begin(), scene.settings.cameras.end(),
                           [&](const CameraBookmark& b) { return b.name == o.bookmark; });
    if (it == scene.settings.cameras.end())
      throw UserError("the scene has no camera bookmark named '" + o.bookmark + "'");
    cam.position = it->position, cam.yaw = it->yaw, cam.pitch = it->pitch, cam.fovYDegrees = it->fovYDegrees;
  }
  if (o.fovGiven) cam.fovYDegrees = o.fov;
  return cam;
}

render::FrameParams frameParamsFor(const RenderOpts& o, const Scene& scene, float aspect) {
  std::vector<float> sun;
  if (!o.sun.empty()) {
    sun = parseFloats(o.sun, 2, "--sun");
    if (sun[1] < -90 || sun[1] > 90) throw UserError("--sun elevation must be between -90 and 90 degrees");
  }
  render::FrameParams fp;
  fp.camera = cameraFor(o, scene, aspect);
  if (o.lod) {  // see the whole world: the far plane beyond its far corner, fog to match
    glm::vec3 size(scene.world->bounds().size());
    fp.camera.farPlane = std::max(fp.camera.farPlane, 1.5f * glm::length(size));
    fp.camera.nearPlane = std::max(fp.camera.nearPlane, fp.camera.farPlane / 20000.0f);
  }
  fp.sunAzimuthDegrees = sun.empty() ? scene.settings.sunAzimuthDegrees : sun[0];
  fp.sunElevationDegrees = sun.empty() ? scene.settings.sunElevationDegrees : sun[1];
  fp.shadows = !o.noShadows;
  if (!o.brush.empty()) {
    auto b = parseFloats(o.brush, 4, "--brush");
    if (b[3] <= 0) throw UserError("--brush radius must be positive");
    fp.brush = glm::vec4(b[0], b[1], b[2], b[3]);
  }
  return fp;
}

// A still image is not frame-rate bound: full quality unless --fast asks for the device's
// interactive settings (which on CPU devices drop MSAA and most texture samples).
render::RendererOptions rendererOptionsFor(const RenderOpts& o, const vk::VulkanContext& ctx) {
  render::RendererOptions ro = o.fast ? render::RendererOptions::forDevice(ctx) : render::RendererOptions{};
  if (!o.fast) ro.detailDistance = 60.0f, ro.impostorDistance = 160.0f, ro.grassDistance = 120.0f;
  if (o.raster == "compute" && !ctx.computeRasterSupported())
    throw UserError(
        "this Vulkan device cannot run the compute rasteriser (it needs buffer device addresses and "
        "subgroup arithmetic)");
  ro.raster = o.raster == "compute" ? render::RasterPath::Compute : render::RasterPath::Pipeline;
  ro.computeScale = uint32_t(o.samples);
  // Speed only, not the picture: the device's measured compute tuning.
  ro.computeSmallLimit = render::RendererOptions::forDevice(ctx).computeSmallLimit;
  return ro;
}

// The terrain for the renderer: every chunk of the world at full detail, or with --lod, levels of
// detail chosen for the camera at rest (its generator's ground, the world's edited chunks).
struct TerrainForRender {
  std::unique_ptr<Generator> generator;
  std::unique_ptr<LevelSource> source;
  std::unique_ptr<LodTerrain> lod;
  std::unique_ptr<TerrainMesh> mesh;

  TerrainForRender(const RenderOpts& o, Scene& scene, const render::FrameParams& fp, render::Renderer& r) {
    World& world = *scene.world;
    if (!o.lod) {
      mesh = std::make_unique<TerrainMesh>(world);
      auto changed = mesh->update(world, MarchingCubes());
      r.updateChunks(world, *mesh, changed);
      return;
    }
    generator = generatorForLevels(scene);
    source = std::make_unique<LevelSource>(generator.get(), world.bounds(), &world);
    // One still picture: the detail a camera at rest gets in the editor, at once.
    LodSettings still;
    still.fullDetailDistance = std::max(still.fullDetailDistance, still.restFullDetailDistance);
    lod = std::make_unique<LodTerrain>(*source, still);
    Frustum view(fp.camera.viewProjection());  // one picture: nothing behind the camera is made
    r.updateLodNodes(*lod, lod->update(fp.camera.position, [&](glm::vec3 lo, glm::vec3 hi) {
      return view.intersectsBox(lo, hi);
    }));
  }
};

// Draws the frame into a PNG and says what it drew.
void renderPng(const RenderOpts& o, const vk::VulkanContext& ctx, Scene& scene, const render::FrameParams& fp,
               VkExtent2D extent) {
  ModelLibrary library(scene.catalog, {std::filesystem::path(o.scene).parent_path()});
  render::Renderer renderer(ctx, rendererOptionsFor(o, ctx));
  render::OffscreenTarget target(ctx, extent);
  TerrainForRender terrain(o, scene, fp, renderer);
  std::set<uint32_t> types;
  for (const Instance& i : scene.instances.all()) types.insert(i.type);
  renderer.updateInstances(scene.instances, library, types);
  for (uint32_t t : types)
    if (!library.model(t))
      std::fprintf(stderr, "outdoor-editor: warning: %s (its models are not drawn)\n",
                   library.error(t).c_str());
  if (o.raster == "auto") printRasterChoice(render::chooseRasterPath(renderer, fp, target));
  renderer.redrawNextFrame();  // drawn and timed, also after the raster paths' timing drew the same
  auto t0 = std::chrono::steady_clock::now();
  renderer.render(fp, target);
  Image8 im = target.readPixels();
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  Status s = writePng(o.out, im);
  if (!s) throw UserError(s.error());
  const render::FrameStats& st = renderer.lastFrame();
  std::printf(
      "wrote %s: %dx%d on %s, %zu chunks drawn (%zu culled), %zu triangles, %zu models + %zu impostors + "
      "%zu billboards in %zu draws, %.0f ms\n",
      o.out.c_str(), im.width, im.height, ctx.deviceName().c_str(), st.chunksDrawn, st.chunksCulled,
      st.trianglesDrawn, st.instancesDrawn, st.impostorsDrawn, st.billboardsDrawn, st.modelDrawCalls, ms);
}

int runRender(const RenderOpts& given) {
  RenderOpts o = given;
  if (o.scene.empty()) o.lod = true;  // the default scene is streamed: too large to draw whole
  auto size = parseFloats(o.size, 2, "--size", "x");
  if (size[0] < 1 || size[1] < 1 || size[0] > 8192 || size[1] > 8192 || size[0] != std::floor(size[0]) ||
      size[1] != std::floor(size[1]))
    throw UserError("--size must be WxH with whole numbers from 1 to 8192 (got '" + o.size + "')");
  if (!(o.fov > 1.0f && o.fov < 179.0f)) throw UserError("--fov must be between 1 and 179 degrees");
  Scene scene = sceneFor(o);
  render::FrameParams fp = frameParamsFor(o, scene, size[0] / size[1]);
  bool validation = o.validation || std::getenv("OE_VK_VALIDATION") != nullptr;
  vk::ContextOptions co;
  co.validation = validation;
  auto ctx = vk::VulkanContext::create(co);
  if (!ctx) throw UserError(ctx.error());
  renderPng(o, *ctx.value(), scene, fp, {uint32_t(size[0]), uint32_t(size[1])});
  size_t messages = vk::destroyContext(ctx.value())->count();  // leaked objects are reported now
  if (validation && messages > 0) {
    std::fprintf(stderr, "outdoor-editor: error: %zu Vulkan validation messages\n", messages);
    return 3;
  }
  return 0;
}

}  // namespace

Runner addRenderCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "render", "Render a scene (the default scene when none is given) to a PNG, without a display");

  auto o = std::make_shared<RenderOpts>();
  cmd->add_option("SCENE", o->scene, "Scene file (.oevox); omitted: the built-in default scene");
  cmd->add_option("--out", o->out, "PNG file to write")->required();
  cmd->add_option("--size", o->size, "Image size WxH")->capture_default_str();
  cmd->add_option(
      "--camera", o->camera,
      "Eye and target EX,EY,EZ:TX,TY,TZ (default: the scene's 'start' bookmark, else an overview)");
  auto* fov =
      cmd->add_option("--fov", o->fov, "Vertical field of view, degrees (default: the bookmark's, else 60)");
  cmd->add_option("--sun", o->sun,
                  "Sun azimuth and elevation AZ,EL in degrees (azimuth 0 = north, 90 = east; default: the "
                  "scene's, 135,40 for a new one)");
  cmd->add_option("--bookmark", o->bookmark, "Render from the scene's camera bookmark with this name");
  cmd->add_option("--brush", o->brush, "Draw the brush ring at X,Y,Z with radius R");
  cmd->add_flag("--no-shadows", o->noShadows, "Turn sun shadows off");
  cmd->add_option("--raster", o->raster,
                  "Draw through the graphics 'pipeline' (4x MSAA) or the 'compute' rasteriser (2x2 "
                  "supersampled), or time both on this view and use the faster ('auto')")
      ->capture_default_str()
      ->check(CLI::IsMember({"pipeline", "compute", "auto"}));
  cmd->add_option(
         "--samples", o->samples,
         "With --raster compute: samples a pixel along each axis, 1 to 4 (1: edges smoothed instead)")
      ->capture_default_str()
      ->check(CLI::Range(1, 4));
  cmd->add_flag(
      "--fast", o->fast,
      "Use the interactive settings of this device instead of full quality (4x MSAA, full tri-planar)");
  cmd->add_flag("--lod", o->lod,
                "Draw the terrain as levels of detail chosen for the camera (coarser with distance, as for "
                "a world kilometres across) instead of every chunk at full detail");
  cmd->add_flag("--validation", o->validation,
                "Enable the Vulkan validation layer; any message fails the command (exit 3)");
  return [o, fov]() {
    o->fovGiven = fov->count() > 0;
    return runRender(*o);
  };
}

}  // namespace oe::cli
