// The export dialog's two forms of placed models: instanced (one mesh per type, for clients that
// read EXT_mesh_gpu_instancing) and one node per model (for Godot 4 and Blender 3).
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "EditorFixture.h"

namespace oe::editor::testing {
namespace {
namespace fs = std::filesystem;

TEST_F(EditorTest, ExportWritesTheFormChosenInTheDialog) {
  Document& doc = editor->doc();
  uint32_t stag = *doc.catalog().indexOf("stag");
  for (float x : {-20.0f, 0.0f, 20.0f}) ASSERT_TRUE(doc.place({stag, {x, 17, 10}, {0, 1, 0}, {1, 0, 0}, 3}));
  fs::path dir = fs::temp_directory_path() / ("oe-export-form-" + std::to_string(getpid()));
  fs::create_directories(dir);
  auto nodes = [&](const char* name) {
    editor->files().exportGltf((dir / name).string());
    finishTask();
    auto j = nlohmann::json::parse(std::ifstream(dir / name));
    return std::pair(j["nodes"].size(), j.value("extensionsUsed", nlohmann::json::array()).size());
  };
  EXPECT_TRUE(editor->files().exportInstanced);  // the default: instanced
  auto [instancedNodes, instancedExt] = nodes("a.gltf");
  editor->files().exportInstanced = false;
  auto [plainNodes, plainExt] = nodes("b.gltf");
  EXPECT_EQ(instancedNodes, 2u);  // the terrain and the stags' instanced node
  EXPECT_EQ(instancedExt, 1u);
  EXPECT_EQ(plainNodes, 4u);  // the terrain and one node per stag
  EXPECT_EQ(plainExt, 0u);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace oe::editor::testing
