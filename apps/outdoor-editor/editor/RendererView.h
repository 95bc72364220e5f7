#pragma once
// The window's SceneView: what the logic reports changed goes to the renderer (chunks re-uploaded,
// instances of changed types rebuilt) and to the palette (thumbnails made again).
#include "editor/EditorGui.h"
#include "editor/SceneView.h"
#include "render/Renderer.h"

namespace oe::editor {

class RendererView final : public SceneView {
 public:
  RendererView(render::Renderer& renderer, GuiState& state) : renderer_(renderer), state_(state) {}

  void sceneReplaced() override {
    renderer_.clearChunks();
    renderer_.clearModels();
    state_.modelImagesOf = nullptr;  // the new document gets its own thumbnails
  }
  void chunksChanged(const World& world, const TerrainMesh& mesh,
                     std::span<const ChunkCoord> chunks) override {
    renderer_.updateChunks(world, mesh, chunks);
  }
  void instancesChanged(const InstanceSet& instances, ModelLibrary& library,
                        const std::set<uint32_t>& types) override {
    renderer_.updateInstances(instances, library, types);
  }
  void levelsChanged(const LodTerrain& terrain, const LodTerrain::Update& update) override {
    renderer_.updateLodNodes(terrain, update);
  }
  void catalogChanged() override { state_.modelImagesOf = nullptr; }

 private:
  render::Renderer& renderer_;
  GuiState& state_;
};

}  // namespace oe::editor
