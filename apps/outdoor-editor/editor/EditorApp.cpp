#include "editor/EditorApp.h"

#include <vulkan/vulkan.h>  // before GLFW, which then declares glfwCreateWindowSurface
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>

#include "GltfTerrainMaterials.h"
#include "editor/Editor.h"
#include "editor/EditorGui.h"
#include "editor/EditorInput.h"
#include "editor/EditorUi.h"
#include "editor/GlfwInput.h"
#include "editor/ImGuiLayer.h"
#include "editor/InputScript.h"
#include "editor/PaletteImages.h"
#include "editor/RasterSelect.h"
#include "editor/RendererView.h"
#include "editor/Screenshot.h"
#include "render/Renderer.h"
#include "render/vk/SwapchainTarget.h"
#include "render/vk/VulkanContext.h"

namespace oe::editor {
namespace {

using Clock = std::chrono::steady_clock;

// The Vulkan context and the renderer the window draws with.
vk::ContextOptions contextOptionsFor(const EditorOptions& options) {
  uint32_t n = 0;
  const char** exts = glfwGetRequiredInstanceExtensions(&n);
  if (!exts) throw std::runtime_error("GLFW found no Vulkan loader");
  vk::ContextOptions co;
  co.validation = options.validation || std::getenv("OE_VK_VALIDATION") != nullptr;
  co.swapchain = true;
  co.instanceExtensions.assign(exts, exts + n);
  return co;
}

render::RendererOptions rendererOptionsFor(const vk::VulkanContext& ctx, VkFormat format) {
  return render::RendererOptions::forDevice(ctx, format);
}

bool haveDisplay() {
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((display && *display) || (wayland && *wayland)) return true;
  std::fprintf(
      stderr,
      "outdoor-editor: no display (DISPLAY is not set). The editor needs a window; without one use the "
      "headless commands: render (screenshots), apply (edit scripts), new, info, export, ... "
      "(outdoor-editor --help). Under a virtual display: xvfb-run outdoor-editor\n");
  return false;
}

std::unique_ptr<Document> firstDocument(const EditorOptions& options) {
  auto doc = options.scene.empty() ? Document::builtInDefault() : Document::open(options.scene);
  if (!doc) throw std::runtime_error(doc.error());
  return std::move(doc.value());
}

// --camera EX,EY,EZ:TX,TY,TZ
Camera cameraOption(const std::string& text) {
  float v[6];
  if (std::sscanf(text.c_str(), "%f,%f,%f:%f,%f,%f", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5]) != 6)
    throw std::runtime_error("--camera must be EX,EY,EZ:TX,TY,TZ");
  return Camera::lookAt({v[0], v[1], v[2]}, {v[3], v[4], v[5]}, 60.0f, 16.0f / 9.0f);
}

// The commands' questions become the GUI's dialogs; quitting closes the window.
class WindowUi final : public EditorUi {
 public:
  WindowUi(GLFWwindow* window, GuiState& state) : window_(window), state_(state) {}
  void askForFile(FileQuestion q) override { state_.fileDialog = GuiState::FileDialog(int(q) + 1); }
  void askNewScene() override { state_.openNewScene = true; }
  void quit() override { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

 private:
  GLFWwindow* window_;
  GuiState& state_;
};

// The running editor: its window, GPU, GUI and frame loop around the window-free Editor.
struct App {
  App(const EditorOptions& o, GLFWwindow* w, Settings s)
      : options(o), settings(std::move(s)), window(w), ui(w, state) {}
  void start();
  void startGpu();
  void startEditor();
  void startScript();
  void run();
  int stop();

 private:
  bool closeRequested(bool& closing);
  bool drawFrame();
  render::FrameParams frameParams() const;
  Viewport viewport() const;
  bool guiWantsMouse() const { return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureMouse; }
  bool guiWantsKeys() const { return ImGui::GetCurrentContext() && ImGui::GetIO().WantCaptureKeyboard; }
  void close() { glfwSetWindowShouldClose(window, GLFW_TRUE); }

 public:
  EditorOptions options;
  Settings settings;
  GLFWwindow* window;
  vk::ContextOptions contextOptions;
  std::unique_ptr<vk::VulkanContext> ctx;
  VkSurfaceKHR surface = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  std::unique_ptr<render::SwapchainTarget> target;
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<ImGuiLayer> gui;
  std::unique_ptr<Screenshot> screenshot;
  GuiState state;
  WindowUi ui;
  std::unique_ptr<RendererView> view;
  std::unique_ptr<Editor> editor;
  std::unique_ptr<CommandContext> commands;
  std::unique_ptr<EditorInput> input;
  std::vector<Image8> materials;  // the terrain materials' palette pictures, made once
  std::unique_ptr<InputScript> script;
  ScriptHandlers handlers;
  GuiActions actions;
  double frameMs = 0.0;
  bool discardOnQuit = false;  // the user chose to drop the unsaved changes
};

void App::start() {
  for (const std::string& p : settings.problems)
    std::fprintf(stderr, "outdoor-editor: settings: %s\n", p.c_str());
  startGpu();
  startEditor();
  selectRasterPath(*renderer, *ctx, options.raster, frameParams(), target->extent(), target->format(),
                   settings);
  startScript();
}

void App::startGpu() {
  contextOptions = contextOptionsFor(options);
  auto c = vk::VulkanContext::create(contextOptions);
  if (!c) throw std::runtime_error(c.error());
  ctx = std::move(c.value());
  if (glfwCreateWindowSurface(ctx->instance(), window, nullptr, &surface) != VK_SUCCESS)
    throw std::runtime_error("cannot create a Vulkan surface for the window");
  int fw, fh;
  glfwGetFramebufferSize(window, &fw, &fh);
  format = render::SwapchainTarget::chooseFormat(*ctx, surface);
  renderer = std::make_unique<render::Renderer>(*ctx, rendererOptionsFor(*ctx, format));
  target =
      std::make_unique<render::SwapchainTarget>(*ctx, surface, VkExtent2D{uint32_t(fw), uint32_t(fh)}, true);
  screenshot = std::make_unique<Screenshot>(*ctx);
}

void App::startEditor() {
  view = std::make_unique<RendererView>(*renderer, state);
  EditorHooks hooks;
  hooks.gltfMaterials = [](GltfOptions& o) { addTerrainMaterials(o); };
  editor = std::make_unique<Editor>(settings, *view, firstDocument(options), hooks);
  commands = std::make_unique<CommandContext>(CommandContext{*editor, ui});
  input = std::make_unique<EditorInput>(*commands);
  // Our callbacks first: the GUI backend chains to them, and they skip what the GUI consumes.
  connectInput(window, *input);
  gui = std::make_unique<ImGuiLayer>(*ctx, window, format, 3);
  float xs = 1.0f, ys = 1.0f;
  glfwGetWindowContentScale(window, &xs, &ys);
  ImGui::GetIO().FontGlobalScale = std::max(1.0f, xs);
  materials = materialPictures(state);
  refreshPaletteImages(state, *gui, *renderer, editor->doc(), materials, false);
  if (!settings.problems.empty()) editor->status = "settings: " + settings.problems.front();
  if (!options.camera.empty()) {
    Camera c = cameraOption(options.camera);
    c.farPlane = editor->camera().camera().farPlane;  // as the document needs (a streamed world's reach)
    editor->camera().camera() = c;
  }
  actions.saveAndQuit = [this] {
    if (!editor->saveThenQuit()) state.openSaveAs = true;  // Save As first; quitting is then up to the user
  };
  actions.discardAndQuit = [this] {
    discardOnQuit = true;
    close();
  };
}

void App::startScript() {
  if (options.script.empty()) return;
  auto s = InputScript::load(options.script);
  if (!s) throw std::runtime_error(s.error());
  script = std::make_unique<InputScript>(std::move(s.value()));
  handlers.key = [this](Key k, KeyAction a, int mods) { input->onKey(k, a, mods); };
  handlers.button = [this](MouseButton b, KeyAction a, int mods) { input->onButton(b, a, mods); };
  handlers.cursor = [this](double x, double y, int mods) { input->onCursor({float(x), float(y)}, mods); };
  handlers.scroll = [this](double dy, int mods) { input->onScroll(dy, mods); };
  handlers.screenshot = [this](const std::string& p) { screenshot->request(p); };
  handlers.quit = [this] { close(); };
  handlers.busy = [this] { return editor->tasks().busy(); };
  handlers.streaming = [this] {
    const StreamedTerrain* t = editor->doc().streamedTerrain();
    return t && !t->settled();
  };
  handlers.command = [this](const Command& c, const CommandArgs& a) { runCommand(c, *commands, a); };
}

// Closing with unsaved changes asks first (scripts and a chosen discard do not).
bool App::closeRequested(bool& closing) {
  if (glfwWindowShouldClose(window) && !closing) {
    closing = true;
    if (editor->doc().modified() && !script && !discardOnQuit) {
      glfwSetWindowShouldClose(window, GLFW_FALSE);
      state.confirmQuit = true;
      closing = false;
    }
  }
  return closing;
}

void App::run() {
  auto last = Clock::now();
  bool closing = false;
  while (true) {
    input->setViewport(viewport());
    glfwPollEvents();
    if (closeRequested(closing)) break;
    if (editor->pollTask()) close();
    if (auto r = editor->takeRecoveryOffer()) state.recoverOffer = r->autosave, state.recoverScene = r->scene;
    if (script) script->step(handlers);
    auto now = Clock::now();
    float dt = std::chrono::duration<float>(now - last).count();
    frameMs = 1000.0 * dt;
    last = now;
    if (!guiWantsKeys()) editor->camera().update(input->fly(), script ? 1.0f / 30.0f : dt);
    VkExtent2D e = target->extent();
    if (!editor->tasks().busy() && e.height > 0) editor->streamTerrain(float(e.width) / float(e.height));
    if (!drawFrame()) continue;
    // A still scene was copied, not drawn: wait for input for up to a 60th of a second instead of
    // copying it again at once, leaving the cores to streaming.
    if (renderer->lastFrame().sceneReused) {
      double spent = std::chrono::duration<double>(Clock::now() - now).count();
      if (spent < render::Renderer::kIdleFrameSeconds)
        glfwWaitEventsTimeout(render::Renderer::kIdleFrameSeconds - spent);
    }
    screenshot->write(*renderer, target->format());
    if (script && script->finished() && !screenshot->pending()) close();
  }
}

// Builds the GUI and draws the frame; false when it could not be drawn (a minimised or resized window).
bool App::drawFrame() {
  // Thumbnails are rendered between frames, the first time the model palette asks.
  if (state.wantModelImages && !editor->tasks().busy())
    refreshPaletteImages(state, *gui, *renderer, editor->doc(), materials, true);
  gui->newFrame();
  GuiFrame frame{*editor, *commands, frameMs, renderer->lastFrame()};
  drawGui(state, frame, actions);
  editor->autosave(Clock::now());
  int fw, fh;
  glfwGetFramebufferSize(window, &fw, &fh);
  if (fw == 0 || fh == 0) {
    ImGui::EndFrame();
    glfwWaitEventsTimeout(0.05);
    return false;
  }
  auto overlay = [&](VkCommandBuffer cmd, const render::TargetImage& ti, VkExtent2D e) {
    gui->record(cmd, ti.view, e);
    screenshot->record(cmd, ti, e);
  };
  bool sized = uint32_t(fw) == target->extent().width && uint32_t(fh) == target->extent().height;
  if (sized && renderer->render(frameParams(), *target, overlay)) return true;
  ImGui::EndFrame();
  renderer->waitIdle();
  gui->forgetFramebuffers();
  target->recreate({uint32_t(fw), uint32_t(fh)});
  return false;
}

render::FrameParams App::frameParams() const {
  render::FrameParams fp;
  fp.camera = editor->camera().camera();
  fp.sunAzimuthDegrees = editor->doc().settings().sunAzimuthDegrees;
  fp.sunElevationDegrees = editor->doc().settings().sunElevationDegrees;
  if (editor->hover && !guiWantsMouse())
    fp.brush = glm::vec4(editor->hover->position, toolRadius(editor->tool));
  return fp;
}

Viewport App::viewport() const {
  int ww, wh, fw, fh;
  glfwGetWindowSize(window, &ww, &wh);
  glfwGetFramebufferSize(window, &fw, &fh);
  VkExtent2D e = target->extent();
  glm::vec2 scale{ww > 0 ? float(fw) / float(ww) : 1.0f, wh > 0 ? float(fh) / float(wh) : 1.0f};
  return {int(e.width), int(e.height), scale};
}

// Returns the exit code: 3 when the validation layer reported anything.
int App::stop() {
  editor->tasks().stop();  // waits for a long operation still running
  renderer->waitIdle();
  int ww, wh;
  glfwGetWindowSize(window, &ww, &wh);
  if (!script) settings.windowWidth = ww, settings.windowHeight = wh;
  settings.save();
  screenshot.reset();
  gui.reset();
  target.reset();
  renderer.reset();
  vkDestroySurfaceKHR(ctx->instance(), surface, nullptr);
  size_t messages = vk::destroyContext(ctx)->count();  // leaked objects are reported now
  if (!contextOptions.validation || messages == 0) return 0;
  std::fprintf(stderr, "outdoor-editor: error: %zu Vulkan validation messages\n", messages);
  return 3;
}

GLFWwindow* openWindow(const EditorOptions& options, const Settings& settings) {
  int w = options.width > 0 ? options.width : settings.windowWidth;
  int h = options.height > 0 ? options.height : settings.windowHeight;
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_SCALE_TO_MONITOR, GLFW_TRUE);  // HiDPI: the window keeps its size in points
  return glfwCreateWindow(w, h, "Outdoor Editor", nullptr, nullptr);
}

}  // namespace

int runEditor(const EditorOptions& options) {
  if (!haveDisplay()) return 2;
  if (!glfwInit()) {
    const char* display = std::getenv("DISPLAY");
    std::fprintf(stderr,
                 "outdoor-editor: cannot open a window on display %s; use the headless commands "
                 "(outdoor-editor --help)\n",
                 display && *display ? display : std::getenv("WAYLAND_DISPLAY"));
    return 2;
  }
  Settings settings = Settings::load();
  GLFWwindow* window = openWindow(options, settings);
  if (!window) {
    std::fprintf(stderr, "outdoor-editor: cannot create a window\n");
    glfwTerminate();
    return 2;
  }
  int code = 0;
  try {
    App app(options, window, std::move(settings));
    app.start();
    app.run();
    code = app.stop();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "outdoor-editor: error: %s\n", e.what());
    code = 1;
  }
  glfwDestroyWindow(window);
  glfwTerminate();
  return code;
}

}  // namespace oe::editor
