#include "editor/EditorApp.h"

#include <vulkan/vulkan.h>  // before GLFW, which then declares glfwCreateWindowSurface
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <set>

#include <glm/geometric.hpp>

#include "GltfTerrainMaterials.h"
#include "core/image/Png.h"
#include "core/io/GltfExport.h"
#include "core/io/Heightmap.h"
#include "core/io/SceneFile.h"
#include "core/pick/TerrainPick.h"
#include "core/voxel/Materials.h"
#include "editor/BackgroundTask.h"
#include "editor/EditorDocument.h"
#include "editor/EditorGui.h"
#include "editor/FlyCamera.h"
#include "editor/ImGuiLayer.h"
#include "editor/InputScript.h"
#include "editor/Settings.h"
#include "render/Renderer.h"
#include "render/scene/TerrainTextures.h"
#include "render/vk/GpuResources.h"
#include "render/vk/SwapchainTarget.h"
#include "render/vk/VulkanContext.h"

namespace oe::editor {
namespace {

Camera overviewCamera(const World& w) {
  glm::vec3 lo(w.bounds().min), hi(w.bounds().max), size = hi - lo, c = 0.5f * (lo + hi);
  return Camera::lookAt({c.x - 0.42f * size.x, lo.y + 0.95f * size.y, c.z + 0.62f * size.z},
                        {c.x + 0.05f * size.x, lo.y + 0.22f * size.y, c.z - 0.05f * size.z}, 60.0f,
                        16.0f / 9.0f);
}

// Everything the running editor holds; the GLFW callbacks and the input script reach it through
// the window's user pointer.
struct App {
  EditorOptions options;
  Settings settings;
  GLFWwindow* window = nullptr;
  std::unique_ptr<vk::VulkanContext> ctx;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  std::unique_ptr<render::SwapchainTarget> target;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<ImGuiLayer> gui;
  std::unique_ptr<EditorDocument> doc;
  std::unique_ptr<FlyCamera> camera;
  GuiState state;
  FlyInput fly;
  bool looking = false, painting = false, orbiting = false;
  glm::vec3 orbitPivot{0.0f};
  glm::vec2 cursor{0.0f}, lastCursor{0.0f};
  std::vector<Image8> materialPictures;  // the terrain materials' textures, made once
  std::unique_ptr<BackgroundTask> task;  // the long operation running, if any
  int taskFrames = 0;                    // frames drawn while it ran
  bool quitAfterTask = false;
  bool discardOnQuit = false;  // the user chose to drop the unsaved changes
  std::optional<TerrainHit> hover;
  std::optional<glm::vec3> lastStamp;
  uint64_t strokeStart = 0;    // the history's mark when the button went down
  std::string screenshotPath;  // captured at the end of the next frame
  vk::Buffer screenshotBuffer;
  VkExtent2D screenshotExtent{0, 0};
  double frameMs = 0.0;
  std::chrono::steady_clock::time_point lastAutosave = std::chrono::steady_clock::now();
  bool editedSinceAutosave = false;

  // Writes a copy beside the scene every settings.autosaveSeconds while there are unsaved edits.
  void autosave() {
    if (task || settings.autosaveSeconds <= 0 || !editedSinceAutosave || !doc->modified()) return;
    auto now = std::chrono::steady_clock::now();
    if (std::chrono::duration<double>(now - lastAutosave).count() < settings.autosaveSeconds) return;
    lastAutosave = now;
    std::string path = doc->autosavePath(std::filesystem::path(Settings::path()).parent_path().string());
    std::error_code ec;
    std::filesystem::create_directories(std::filesystem::path(path).parent_path(), ec);
    Status s = doc->saveCopy(path);
    state.status = s ? "autosaved " + path : "autosave failed: " + s.error();
    if (s) editedSinceAutosave = false;
  }

  // F5..F8 go to a camera bookmark; Ctrl+F5..F8 store the current view in it.
  void bookmark(int slot, bool store) {
    std::string name = "F" + std::to_string(5 + slot);
    const auto& cams = doc->settings().cameras;
    auto it = std::find_if(cams.begin(), cams.end(), [&](const CameraBookmark& b) { return b.name == name; });
    const Camera& c = camera->camera();
    if (store) {
      if (refuseWhileBusy()) return;  // a save may be reading the settings
      auto& list = doc->editSettings().cameras;
      CameraBookmark b{name, c.position, c.yaw, c.pitch, c.fovYDegrees};
      auto at =
          std::find_if(list.begin(), list.end(), [&](const CameraBookmark& x) { return x.name == name; });
      if (at != list.end())
        *at = b;
      else
        list.push_back(b);
      editedSinceAutosave = true;
      state.status = "camera bookmark " + name + " stored";
    } else if (it != cams.end()) {
      Camera& cam = camera->camera();
      cam.position = it->position, cam.yaw = it->yaw, cam.pitch = it->pitch,
      cam.fovYDegrees = it->fovYDegrees;
    } else {
      state.status = "no bookmark " + name + " (Ctrl+" + name + " stores one)";
    }
  }

  glm::vec2 framebufferScale() const {
    int ww, wh, fw, fh;
    glfwGetWindowSize(window, &ww, &wh);
    glfwGetFramebufferSize(window, &fw, &fh);
    return {ww > 0 ? float(fw) / float(ww) : 1.0f, wh > 0 ? float(fh) / float(wh) : 1.0f};
  }

  bool guiWantsMouse() const { return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse; }
  bool guiWantsKeys() const { return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard; }

  // The palettes' pictures in the GUI's texture: the terrain materials' textures always, the
  // model types' thumbnails (rendered offscreen) once the model palette is first shown.
  void refreshPaletteImages(bool models) {
    std::vector<Image8> images = materialPictures;
    size_t materials = images.size();
    if (models)
      for (uint32_t t = 0; t < doc->catalog().size(); ++t)
        images.push_back(renderer->modelThumbnail(doc->library(), t, 64));
    std::vector<AtlasImage> where = gui->setImages(images);
    state.materialImages.assign(where.begin(), where.begin() + long(materials));
    state.modelImages.assign(where.begin() + long(materials), where.end());
    state.modelImagesOf = models ? doc.get() : nullptr;
    state.wantModelImages = false;
  }

  void setDocument(std::unique_ptr<EditorDocument> d) {
    renderer->clearChunks();
    renderer->clearModels();
    doc = std::move(d);
    state.modelImagesOf = nullptr;  // the new document gets its own thumbnails
    camera = std::make_unique<FlyCamera>(overviewCamera(doc->world()));
    camera->speed = settings.cameraSpeed;
    state.status = doc->path().empty() ? "new scene" : "opened " + doc->path();
    if (!doc->path().empty()) settings.addRecent(doc->path());
    // A crash left edits in the autosave: offer them (a recovered document is modified already).
    if (!doc->path().empty() && !doc->modified() && EditorDocument::hasNewerAutosave(doc->path())) {
      state.recoverOffer = EditorDocument::autosaveOf(doc->path());
      state.recoverScene = doc->path();
      std::printf("offering to recover %s\n", state.recoverOffer.c_str());
      std::fflush(stdout);
    }
    syncScene(true);
  }

  // Uploads what edits changed: remeshed chunks and the instances of changed types.
  void syncScene(bool allInstances = false) {
    auto changed = doc->remesh();
    if (!changed.empty()) renderer->updateChunks(doc->world(), doc->mesh(), changed);
    std::set<uint32_t> types = doc->instances().takeChangedTypes();
    if (allInstances)
      for (const Instance& i : doc->instances().all()) types.insert(i.type);
    if (!types.empty()) {
      renderer->updateInstances(doc->instances(), doc->library(), types);
      for (uint32_t t : types)
        if (!doc->library().model(t)) state.status = "model not drawn: " + doc->library().error(t);
    }
  }

  void pickUnderCursor() {
    hover.reset();
    VkExtent2D e = target->extent();
    if (e.width == 0 || e.height == 0) return;
    glm::vec2 s = framebufferScale();
    Camera cam = camera->camera();
    cam.aspect = float(e.width) / float(e.height);
    Ray ray = cam.rayThroughPixel(cursor.x * s.x, cursor.y * s.y, int(e.width), int(e.height));
    hover = pickTerrain(doc->world(), doc->mesh(), ray);
  }

  // One stamp of the tool in hand at the hover point (clicks, and along a drag).
  void applyTool(bool invert) {
    if (!hover || refuseWhileBusy()) return;
    ToolSettings& t = state.tool;
    glm::vec3 p = hover->position;
    std::string err;
    switch (t.mode) {
      case Mode::Sculpt:
      case Mode::Paint: {
        const BrushPreset& brush = toolBrush(t);
        BrushStroke s = presetStroke(brush);
        s.centre = p;
        s.radius = toolRadius(t);
        s.strength = t.strength;
        s.falloff = t.falloff;
        s.material = t.material;
        if (t.mode == Mode::Paint)
          s.operation = Operation::Paint;
        else if (brush.sculptChoosesOperation)
          s.operation = t.sculptOperation;
        if (invert && s.operation == Operation::Add)
          s.operation = Operation::Subtract;
        else if (invert && s.operation == Operation::Subtract)
          s.operation = Operation::Add;
        if (s.operation == Operation::Flatten) s.planeNormal = hover->normal;
        auto r = doc->sculpt(s);
        if (!r) err = r.error();
        break;
      }
      case Mode::Place: {
        if (invert) {
          auto r = doc->erase({p, t.radius, t.modelType});
          if (!r) err = r.error();
        } else if (t.scatter) {
          ScatterParams sp;
          sp.type = t.modelType;
          sp.centre = p;
          sp.radius = t.radius;
          sp.density = t.scatterDensity;
          sp.seed = uint32_t(doc->undoStack().size() * 7919u + 1u);
          auto r = doc->scatterModels(sp);
          if (!r) err = r.error();
        } else {
          PlaceParams pp{t.modelType, p, hover->normal, glm::normalize(p - camera->camera().position),
                         uint32_t(doc->instances().nextId())};
          auto r = doc->place(pp);
          if (!r) err = r.error();
        }
        break;
      }
      case Mode::Erase: {
        auto r = doc->erase({p, t.radius, std::nullopt});
        if (!r) err = r.error();
        break;
      }
    }
    if (!err.empty()) state.status = err;
    editedSinceAutosave = true;
    lastStamp = p;
    syncScene();
  }

  // While a long operation runs the scene must not change: edits wait (the camera still moves).
  bool refuseWhileBusy() {
    if (!task) return false;
    state.status = "busy: " + task->title() + " (wait for it to finish)";
    return true;
  }

  // Runs `work` on a worker thread; its result is taken on the main thread once it is done.
  void startTask(std::string title, BackgroundTask::Work work, bool cancellable = false) {
    if (refuseWhileBusy()) return;
    if (painting) doc->endStroke();  // a drag cut short by, say, Ctrl+S is still one undo step
    painting = false;
    taskFrames = 0;
    task = std::make_unique<BackgroundTask>(std::move(title), std::move(work), cancellable);
  }

  // Called every frame: takes a finished task's result.
  void pollTask() {
    if (!task) return;
    if (!task->done()) {
      ++taskFrames;
      return;
    }
    std::unique_ptr<BackgroundTask> t = std::move(task);
    t->finish([&](const std::string& e) { state.status = e; });
    std::printf("task \"%s\" finished in %.2f s, %d frames drawn meanwhile: %s\n", t->title().c_str(),
                t->seconds(), taskFrames, state.status.c_str());
    std::fflush(stdout);
    if (quitAfterTask) {
      quitAfterTask = false;
      if (!doc->modified()) glfwSetWindowShouldClose(window, GLFW_TRUE);
    }
  }

  // Input handlers: GLFW callbacks and InputScript both call these.
  void onKey(int key, int action, int mods) {
    const KeyBindings& kb = settings.keys;
    bool down = action != GLFW_RELEASE;
    // Held keys move the camera; with Ctrl they are shortcuts instead (Ctrl+S saves).
    bool move = down && !(mods & GLFW_MOD_CONTROL);
    bool* held[] = {&fly.forward, &fly.back, &fly.left, &fly.right, &fly.down, &fly.up};
    for (int a = 0; a < 6; ++a)
      if (kb.holds(Action(a), key)) *held[a] = move;
    if (kb.holds(Action::Faster, key)) fly.fast = down;
    if (action != GLFW_PRESS) return;
    if (key >= GLFW_KEY_F5 && key <= GLFW_KEY_F8) {
      bookmark(key - GLFW_KEY_F5, mods & GLFW_MOD_CONTROL);
      return;
    }
    auto cmd = kb.command(key, mods);
    if (!cmd) return;
    switch (*cmd) {
      case Action::Undo:
        undo();
        break;
      case Action::Redo:
        redo();
        break;
      case Action::Save:
        save();
        break;
      case Action::Quit:  // asks first if there are unsaved changes
        glfwSetWindowShouldClose(window, GLFW_TRUE);
        break;
      case Action::ModeSculpt:
      case Action::ModePaint:
      case Action::ModePlace:
      case Action::ModeErase:
        state.tool.mode = Mode(int(*cmd) - int(Action::ModeSculpt));
        break;
      case Action::Frame:
        if (hover) camera->frame(hover->position, std::max(15.0f, 4.0f * state.tool.radius));
        break;
      case Action::ToggleScatter:
        state.tool.scatter = !state.tool.scatter;
        break;
      case Action::Next:
      case Action::Previous:
        cycle(*cmd == Action::Next ? 1 : -1);
        break;
      default:
        break;
    }
  }

  // M / N: the next / previous model (Place), material (Paint) or brush (Sculpt).
  void cycle(int d) {
    ToolSettings& t = state.tool;
    if (t.mode == Mode::Place)
      t.modelType =
          uint32_t((int(t.modelType) + d + int(doc->catalog().size())) % int(doc->catalog().size()));
    else if (t.mode == Mode::Paint)
      t.material = MaterialId((t.material + d + kMaterialCount) % kMaterialCount);
    else
      t.brush = (t.brush + d + int(brushPresets().size())) % int(brushPresets().size());
  }

  void onMouseButton(int button, int action, int mods) {
    if (button == GLFW_MOUSE_BUTTON_RIGHT) looking = action == GLFW_PRESS;
    // Orbit: middle button, or Alt + left button, around the point under the cursor.
    bool orbitButton =
        button == GLFW_MOUSE_BUTTON_MIDDLE || (button == GLFW_MOUSE_BUTTON_LEFT && (mods & GLFW_MOD_ALT));
    if (action == GLFW_PRESS && orbitButton) {
      pickUnderCursor();
      const Camera& c = camera->camera();
      orbitPivot = hover ? hover->position : c.position + c.forward() * 30.0f;
      orbiting = true;
      return;
    }
    if (action == GLFW_RELEASE && orbiting &&
        (button == GLFW_MOUSE_BUTTON_MIDDLE || button == GLFW_MOUSE_BUTTON_LEFT))
      orbiting = false;
    if (button != GLFW_MOUSE_BUTTON_LEFT) return;
    if (action == GLFW_PRESS) {
      if (refuseWhileBusy()) return;
      pickUnderCursor();
      painting = true;
      lastStamp.reset();
      strokeStart = doc->undoStack().mark();
      doc->beginStroke();
      applyTool(mods & GLFW_MOD_SHIFT);
    } else if (painting) {
      painting = false;
      doc->endStroke();  // the whole drag is one undo step
      if (doc->undoStack().mark() != strokeStart) logHistory("");
    }
  }

  void onCursor(double x, double y, int mods) {
    glm::vec2 now{float(x), float(y)};
    if (looking) camera->look(now.x - cursor.x, now.y - cursor.y);
    if (orbiting) camera->orbit(orbitPivot, now.x - cursor.x, now.y - cursor.y);
    cursor = now;
    pickUnderCursor();
    // Dragging: stamps spaced by a fraction of the radius along the stroke (single placements
    // need a click each).
    bool stamps = state.tool.mode != Mode::Place || state.tool.scatter || (mods & GLFW_MOD_SHIFT);
    if (painting && stamps && hover && lastStamp &&
        glm::length(hover->position - *lastStamp) >= state.tool.spacingFraction * state.tool.radius)
      applyTool(mods & GLFW_MOD_SHIFT);
  }

  void onScroll(double dy, int mods) {
    float k = dy > 0 ? 1.1f : 1.0f / 1.1f;
    if (mods & GLFW_MOD_CONTROL)
      state.tool.strength = std::clamp(state.tool.strength * k, 0.02f, 1.0f);
    else
      state.tool.radius = std::clamp(state.tool.radius * k, kMinBrushRadius, kMaxBrushRadius);
  }

  void undo() {
    if (refuseWhileBusy()) return;
    editedSinceAutosave = true;
    if (doc->undo()) state.status = "undone", logHistory("undone ", 0);
    syncScene();
  }
  void redo() {
    if (refuseWhileBusy()) return;
    editedSinceAutosave = true;
    if (doc->redo()) state.status = "redone", logHistory("redone ", -1);
    syncScene();
  }
  // One line on stdout per History entry made, undone or redone (for the terminal and for tests
  // that drive the window): the newest step, or with `offset` 0 the one just undone.
  void logHistory(const char* what, int offset = -1) {
    const UndoStack& u = doc->undoStack();
    size_t at = u.undoCount() + size_t(offset + 1);
    if (at == 0 || at > u.size()) return;
    std::printf("history: %s%s\n", what, u.label(at - 1).c_str());
    std::fflush(stdout);
  }
  void save() {
    if (doc->path().empty()) {
      state.openSaveAs = true;
      return;
    }
    std::string path = doc->path();
    startTask("Saving " + std::filesystem::path(path).filename().string(), [this, path](Progress& p) {
      Status s = doc->save(&p);
      return [this, s, path] {
        state.status = s ? "saved " + path : s.error();
        if (s) settings.addRecent(path);
      };
    });
  }

  void saveAs(const std::string& path) {
    startTask("Saving " + std::filesystem::path(path).filename().string(), [this, path](Progress& p) {
      Status s = doc->writeAs(path, &p);
      return [this, s, path] {
        state.status = s ? "saved " + path : s.error();
        if (!s) return;
        doc->adoptPath(path);  // here, not on the worker: the window reads the path every frame
        settings.addRecent(path);
      };
    });
  }

  // Opening and creating build the new document off the main thread; the current one stays
  // until the new one is ready (and stays for good if it fails).
  void adoptWhenDone(Result<std::unique_ptr<EditorDocument>>& r, BackgroundTask::Finish& out) {
    auto shared = std::make_shared<Result<std::unique_ptr<EditorDocument>>>(std::move(r));
    out = [this, shared] {
      if (!*shared)
        state.status = shared->error() == kCancelled ? "cancelled: the scene is as it was" : shared->error();
      else
        setDocument(std::move(shared->value()));
    };
  }

  void open(const std::string& path) {
    startTask(
        "Opening " + std::filesystem::path(path).filename().string(),
        [this, path](Progress& p) {
          auto r = EditorDocument::open(path, &p);
          BackgroundTask::Finish f;
          adoptWhenDone(r, f);
          return f;
        },
        true);
  }

  // An autosave's edits become the document of `scenePath`, unsaved until the user saves.
  void recover(const std::string& autosave, const std::string& scenePath) {
    startTask(
        "Recovering " + std::filesystem::path(autosave).filename().string(),
        [this, autosave, scenePath](Progress& p) {
          auto r = EditorDocument::recover(autosave, scenePath, &p);
          BackgroundTask::Finish f;
          adoptWhenDone(r, f);
          return f;
        },
        true);
  }

  void newScene(const std::string& preset, IVec3 size, uint32_t seed) {
    startTask(
        "Generating a " + preset + " world",
        [this, preset, size, seed](Progress& p) {
          auto r = EditorDocument::create(preset, size, seed, &p);
          BackgroundTask::Finish f;
          adoptWhenDone(r, f);
          return f;
        },
        true);
  }

  void exportGltf(const std::string& path) {
    startTask(
        "Exporting " + std::filesystem::path(path).filename().string(),
        [this, path](Progress& p) {
          GltfOptions o;
          o.binary = std::filesystem::path(path).extension() != ".gltf";
          addTerrainMaterials(o);
          o.instances = &doc->instances();
          o.library = &doc->library();
          o.progress = &p;
          auto skipped = std::make_shared<std::vector<std::string>>();
          o.skippedTypes = skipped.get();
          Status s = oe::exportGltf(path, doc->world(), doc->mesh(), o);
          return [this, s, path, skipped] {
            if (!s)
              state.status = s.error() == kCancelled ? "export cancelled: nothing written" : s.error();
            else
              state.status = skipped->empty() ? "exported " + path
                                              : "exported " + path + " without " +
                                                    std::to_string(skipped->size()) + " model types";
          };
        },
        true);
  }

  // A user's model becomes a type of the scene's catalog, selected for placing.
  void importModel(const std::string& path) {
    if (refuseWhileBusy()) return;
    auto r = doc->importModel(path);
    if (!r) {
      state.status = r.error();
      return;
    }
    state.tool.mode = Mode::Place;
    state.tool.modelType = r.value();
    state.modelImagesOf = nullptr;  // a thumbnail for it too
    state.status = "imported " + doc->catalog()[r.value()].name;
  }

  // A heightmap PNG becomes a new scene saved beside it (NAME.oescene, or NAME-2.oescene and so on
  // where that exists: an import never replaces a scene), then opened.
  void importHeightmap(const std::string& path) {
    startTask(
        "Importing " + std::filesystem::path(path).filename().string(),
        [this, path](Progress& p) {
          BackgroundTask::Finish f;
          auto hf = readHeightmapPng(path);
          if (!hf) return BackgroundTask::Finish([this, e = hf.error()] { state.status = e; });
          auto w = worldFromHeightmap(hf.value(), 64.0f, 1.0f);
          if (!w) return BackgroundTask::Finish([this, e = w.error()] { state.status = e; });
          namespace fs = std::filesystem;
          std::string out = fs::path(path).replace_extension(".oescene").string();
          std::error_code ec;
          for (int k = 2; fs::exists(out, ec); ++k)
            out = (fs::path(path).parent_path() /
                   (fs::path(path).stem().string() + "-" + std::to_string(k) + ".oescene"))
                      .string();
          Status s = saveScene(out, w.value(), SaveMode::Full, &p);
          if (!s) return BackgroundTask::Finish([this, e = s.error()] { state.status = e; });
          auto r = EditorDocument::open(out, &p);
          adoptWhenDone(r, f);
          return f;
        },
        true);
  }

  void requestScreenshot(const std::string& path) { screenshotPath = path; }

  // After the GUI: copy the frame into a host buffer if a screenshot was asked for.
  void recordScreenshot(VkCommandBuffer cmd, const render::TargetImage& ti, VkExtent2D e) {
    if (screenshotPath.empty()) return;
    vk::destroyBuffer(*ctx, screenshotBuffer);
    screenshotBuffer =
        vk::createBuffer(*ctx, VkDeviceSize(e.width) * e.height * 4, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true);
    screenshotExtent = e;
    vk::transition(cmd, ti.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL,
                   VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
    VkBufferImageCopy r{};
    r.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    r.imageExtent = {e.width, e.height, 1};
    vkCmdCopyImageToBuffer(cmd, ti.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, screenshotBuffer.buffer, 1,
                           &r);
    vk::transition(cmd, ti.image, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL);
  }

  void writeScreenshot() {
    if (screenshotPath.empty() || !screenshotBuffer.mapped) return;
    renderer->waitIdle();
    Image8 im{int(screenshotExtent.width), int(screenshotExtent.height), 4, {}};
    const auto* p = static_cast<const uint8_t*>(screenshotBuffer.mapped);
    im.pixels.assign(p, p + size_t(im.width) * size_t(im.height) * 4);
    VkFormat f = target->format();
    if (f == VK_FORMAT_B8G8R8A8_SRGB || f == VK_FORMAT_B8G8R8A8_UNORM)
      for (size_t i = 0; i < im.pixels.size(); i += 4) std::swap(im.pixels[i], im.pixels[i + 2]);
    for (size_t i = 3; i < im.pixels.size(); i += 4) im.pixels[i] = 255;
    Status s = writePng(screenshotPath, im);
    std::printf("%s %s\n",
                s ? "screenshot" : "screenshot failed:", s ? screenshotPath.c_str() : s.error().c_str());
    screenshotPath.clear();
  }
};

App* appOf(GLFWwindow* w) {
  return static_cast<App*>(glfwGetWindowUserPointer(w));
}
int modsNow(GLFWwindow* w) {
  int m = 0;
  if (glfwGetKey(w, GLFW_KEY_LEFT_SHIFT) == GLFW_PRESS || glfwGetKey(w, GLFW_KEY_RIGHT_SHIFT) == GLFW_PRESS)
    m |= GLFW_MOD_SHIFT;
  if (glfwGetKey(w, GLFW_KEY_LEFT_CONTROL) == GLFW_PRESS ||
      glfwGetKey(w, GLFW_KEY_RIGHT_CONTROL) == GLFW_PRESS)
    m |= GLFW_MOD_CONTROL;
  return m;
}

}  // namespace

int runEditor(const EditorOptions& options) {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland)) {
    std::fprintf(
        stderr,
        "outdoor-editor: no display (DISPLAY is not set). The editor needs a window; without one use the "
        "headless commands: render (screenshots), apply (edit scripts), new, info, export, ... "
        "(outdoor-editor --help). Under a virtual display: xvfb-run outdoor-editor\n");
    return 2;
  }
  if (!glfwInit()) {
    std::fprintf(stderr,
                 "outdoor-editor: cannot open a window on display %s; use the headless commands "
                 "(outdoor-editor --help)\n",
                 display ? display : wayland);
    return 2;
  }
  App app;
  app.options = options;
  app.settings = Settings::load();
  for (const std::string& p : app.settings.problems)
    std::fprintf(stderr, "outdoor-editor: settings: %s\n", p.c_str());
  if (!app.settings.problems.empty()) app.state.status = "settings: " + app.settings.problems.front();
  int w = options.width > 0 ? options.width : app.settings.windowWidth;
  int h = options.height > 0 ? options.height : app.settings.windowHeight;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the window keeps its size in points
  app.window = glfwCreateWindow(w, h, "Outdoor Editor", nullptr, nullptr);
  if (!app.window) {
    std::fprintf(stderr, "outdoor-editor: cannot create a window\n");
    glfwTerminate();
    return 2;
  }
  glfwSetWindowUserPointer(app.window, &app);
  int code = 0;
  try {
    uint32_t n = 0;
    const char** exts = glfwGetRequiredInstanceExtensions(&n);
    if (!exts) throw std::runtime_error("GLFW found no Vulkan loader");
    vk::ContextOptions co;
    co.validation = options.validation || std::getenv("OE_VK_VALIDATION") != nullptr;
    co.swapchain = true;
    co.instanceExtensions.assign(exts, exts + n);
    auto ctx = vk::VulkanContext::create(co);
    if (!ctx) throw std::runtime_error(ctx.error());
    app.ctx = std::move(ctx.value());
    if (glfwCreateWindowSurface(app.ctx->instance(), app.window, nullptr, &app.surface) != VK_SUCCESS)
      throw std::runtime_error("cannot create a Vulkan surface for the window");
    int fw, fh;
    glfwGetFramebufferSize(app.window, &fw, &fh);
    VkFormat format = render::SwapchainTarget::chooseFormat(*app.ctx, app.surface);
    app.renderer =
        std::make_unique<render::Renderer>(*app.ctx, render::RendererOptions::forDevice(*app.ctx, format));
    app.target = std::make_unique<render::SwapchainTarget>(*app.ctx, app.surface,
                                                           VkExtent2D{uint32_t(fw), uint32_t(fh)}, true);
    // Our callbacks first: the GUI backend chains to them, and they skip what the GUI consumes.
    glfwSetKeyCallback(app.window, [](GLFWwindow* win, int key, int, int action, int mods) {
      if (!appOf(win)->guiWantsKeys()) appOf(win)->onKey(key, action, mods);
    });
    glfwSetMouseButtonCallback(app.window, [](GLFWwindow* win, int button, int action, int mods) {
      App& a = *appOf(win);
      if (!a.guiWantsMouse() || action == GLFW_RELEASE) a.onMouseButton(button, action, mods);
    });
    glfwSetCursorPosCallback(
        app.window, [](GLFWwindow* win, double x, double y) { appOf(win)->onCursor(x, y, modsNow(win)); });
    glfwSetScrollCallback(app.window, [](GLFWwindow* win, double, double dy) {
      if (!appOf(win)->guiWantsMouse()) appOf(win)->onScroll(dy, modsNow(win));
    });
    app.gui = std::make_unique<ImGuiLayer>(*app.ctx, app.window, format, 3);
    float xs = 1.0f, ys = 1.0f;
    glfwGetWindowContentScale(app.window, &xs, &ys);
    ImGui::GetIO().FontGlobalScale = std::max(1.0f, xs);
    {
      render::TextureArray tex = render::makeTerrainTextures(64);
      app.state.swatches = render::meanAlbedo(tex);
      for (int m = 0; m < tex.layers && m < kMaterialCount; ++m) {
        Image8 im = render::layerImage(tex, m);
        for (size_t i = 3; i < im.pixels.size(); i += 4) im.pixels[i] = 255;  // alpha holds blend heights
        app.materialPictures.push_back(std::move(im));
      }
    }

    auto doc = options.scene.empty() ? EditorDocument::create("default", {256, 128, 256}, 1)
                                     : EditorDocument::open(options.scene);
    if (!doc) throw std::runtime_error(doc.error());
    app.setDocument(std::move(doc.value()));
    app.refreshPaletteImages(false);
    if (!app.settings.problems.empty()) app.state.status = "settings: " + app.settings.problems.front();
    if (!options.camera.empty()) {
      float v[6];
      if (std::sscanf(options.camera.c_str(), "%f,%f,%f:%f,%f,%f", &v[0], &v[1], &v[2], &v[3], &v[4],
                      &v[5]) != 6)
        throw std::runtime_error("--camera must be EX,EY,EZ:TX,TY,TZ");
      app.camera->camera() = Camera::lookAt({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, 60.0f, 16.0f / 9.0f);
    }
    std::unique_ptr<InputScript> script;
    if (!options.script.empty()) {
      auto s = InputScript::load(options.script);
      if (!s) throw std::runtime_error(s.error());
      script = std::make_unique<InputScript>(std::move(s.value()));
    }

    GuiActions actions;
    actions.undo = [&] { app.undo(); };
    actions.redo = [&] { app.redo(); };
    actions.save = [&] { app.save(); };
    actions.saveAs = [&](const std::string& p) { app.saveAs(p); };
    actions.saveAndQuit = [&] {
      if (app.doc->path().empty()) {  // Save As first; quitting is then up to the user
        app.state.openSaveAs = true;
        app.state.status = "choose where to save the scene, then quit";
        return;
      }
      app.save();
      app.quitAfterTask = app.task != nullptr;  // only if the save started
    };
    actions.discardAndQuit = [&] {
      app.discardOnQuit = true;
      glfwSetWindowShouldClose(app.window, GLFW_TRUE);
    };
    actions.open = [&](const std::string& p) { app.open(p); };
    actions.newScene = [&](const std::string& preset, IVec3 size, uint32_t seed) {
      app.newScene(preset, size, seed);
    };
    actions.exportGltf = [&](const std::string& p) { app.exportGltf(p); };
    actions.recover = [&](const std::string& autosave, const std::string& scene) {
      app.recover(autosave, scene);
    };
    actions.importHeightmap = [&](const std::string& p) { app.importHeightmap(p); };
    actions.importModel = [&](const std::string& p) { app.importModel(p); };
    actions.cancelTask = [&] {
      if (app.task) app.task->cancel();
    };
    actions.quit = [&] { glfwSetWindowShouldClose(app.window, GLFW_TRUE); };

    ScriptHandlers handlers;
    handlers.key = [&](int key, int action, int mods) { app.onKey(key, action, mods); };
    handlers.button = [&](int b, int action, int mods) { app.onMouseButton(b, action, mods); };
    handlers.cursor = [&](double x, double y, int mods) { app.onCursor(x, y, mods); };
    handlers.scroll = [&](double dy, int mods) { app.onScroll(dy, mods); };
    handlers.screenshot = [&](const std::string& p) { app.requestScreenshot(p); };
    handlers.quit = [&] { glfwSetWindowShouldClose(app.window, GLFW_TRUE); };
    handlers.busy = [&] { return app.task != nullptr; };
    handlers.menu = [&](const ScriptMenu& m) {
      if (m.item == "new")
        app.newScene(m.preset, m.size, m.seed);
      else if (m.item == "open")
        app.open(m.path);
      else if (m.item == "save")
        app.save();
      else if (m.item == "saveAs")
        app.saveAs(m.path);
      else if (m.item == "export")
        app.exportGltf(m.path);
      else if (m.item == "importHeightmap")
        app.importHeightmap(m.path);
      else if (m.item == "importModel")
        app.importModel(m.path);
      else if (m.item == "cancelTask" && app.task)
        app.task->cancel();
    };

    auto last = std::chrono::steady_clock::now();
    bool closing = false;
    while (true) {
      glfwPollEvents();
      if (glfwWindowShouldClose(app.window) && !closing) {
        closing = true;
        if (app.doc->modified() && !script && !app.discardOnQuit) {
          glfwSetWindowShouldClose(app.window, GLFW_FALSE);  // ask first
          app.state.confirmQuit = true;
          closing = false;
        }
      }
      if (closing) break;
      app.pollTask();
      if (script) script->step(handlers);
      auto now = std::chrono::steady_clock::now();
      float dt = std::chrono::duration<float>(now - last).count();
      app.frameMs = 1000.0 * dt;
      last = now;
      if (!app.guiWantsKeys()) app.camera->update(app.fly, script ? 1.0f / 30.0f : dt);

      // Thumbnails are rendered between frames, the first time the model palette asks.
      if (app.state.wantModelImages && !app.task) app.refreshPaletteImages(true);
      app.gui->newFrame();
      GuiFrame frame{*app.doc,     app.camera->camera(), app.hover, app.frameMs, app.renderer->lastFrame(),
                     app.settings, app.task.get()};
      drawGui(app.state, frame, actions);

      app.autosave();
      render::FrameParams fp;
      fp.camera = app.camera->camera();
      fp.sunAzimuthDegrees = app.doc->settings().sunAzimuthDegrees;
      fp.sunElevationDegrees = app.doc->settings().sunElevationDegrees;
      if (app.hover && !app.guiWantsMouse()) {
        fp.brush = glm::vec4(app.hover->position, toolRadius(app.state.tool));
      }
      auto overlay = [&](VkCommandBuffer cmd, const render::TargetImage& ti, VkExtent2D e) {
        app.gui->record(cmd, ti.view, e);
        app.recordScreenshot(cmd, ti, e);
      };
      glfwGetFramebufferSize(app.window, &fw, &fh);
      if (fw == 0 || fh == 0) {
        ImGui::EndFrame();
        glfwWaitEventsTimeout(0.05);
        continue;
      }
      bool ok = (uint32_t(fw) == app.target->extent().width && uint32_t(fh) == app.target->extent().height) &&
                app.renderer->render(fp, *app.target, overlay);
      if (!ok) {
        ImGui::EndFrame();
        app.renderer->waitIdle();
        app.gui->forgetFramebuffers();
        app.target->recreate({uint32_t(fw), uint32_t(fh)});
        continue;
      }
      app.writeScreenshot();
      if (script && script->finished() && app.screenshotPath.empty())
        glfwSetWindowShouldClose(app.window, GLFW_TRUE);
    }
    app.task.reset();  // waits for a long operation still running
    app.renderer->waitIdle();
    int ww, wh;
    glfwGetWindowSize(app.window, &ww, &wh);
    if (!script) app.settings.windowWidth = ww, app.settings.windowHeight = wh;
    app.settings.save();
    vk::destroyBuffer(*app.ctx, app.screenshotBuffer);
    app.gui.reset();
    app.target.reset();
    app.renderer.reset();
    vkDestroySurfaceKHR(app.ctx->instance(), app.surface, nullptr);
    size_t messages = vk::destroyContext(app.ctx)->count();  // leaked objects are reported now
    if (co.validation && messages > 0) {
      std::fprintf(stderr, "outdoor-editor: error: %zu Vulkan validation messages\n", messages);
      code = 3;
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "outdoor-editor: error: %s\n", e.what());
    code = 1;
  }
  glfwDestroyWindow(app.window);
  glfwTerminate();
  return code;
}

}  // namespace oe::editor
