// outdoor-editor export SCENE --out scene.glb|scene.gltf [--terrain-only] [--no-instancing]
#include <cstdio>
#include <cstring>
#include <filesystem>

#include "GltfTerrainMaterials.h"
#include "commands/Command.h"
#include "commands/SceneLoading.h"
#include "core/io/GltfExport.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/TerrainMesh.h"

namespace oe::cli {

Runner addExportCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("export", "Export the scene as glTF 2.0 (.glb, or .gltf with a .bin beside it)");
  struct Opts {
    std::string scene, out;
    bool terrainOnly = false, noInstancing = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("SCENE", o->scene, "Scene file")->required();
  cmd->add_option("--out", o->out, "scene.glb or scene.gltf")->required();
  cmd->add_flag("--terrain-only", o->terrainOnly, "Only the terrain, not the placed models");
  cmd->add_flag("--no-instancing", o->noInstancing,
                "Plain nodes instead of EXT_mesh_gpu_instancing (for models)");
  return [o]() {
    auto ends = [&](const char* ext) {
      size_t n = std::strlen(ext);
      return o->out.size() >= n && o->out.compare(o->out.size() - n, n, ext) == 0;
    };
    if (!ends(".glb") && !ends(".gltf")) throw UserError("--out must end in .glb or .gltf");
    Scene sc = loadSceneOrThrow(o->scene);
    TerrainMesh mesh(*sc.world);
    mesh.update(*sc.world, MarchingCubes());
    GltfOptions opt;
    opt.binary = ends(".glb");
    addTerrainMaterials(opt);
    ModelLibrary library(sc.catalog, {std::filesystem::path(o->scene).parent_path()});
    std::vector<std::string> skipped;
    if (!o->terrainOnly) {
      opt.instances = &sc.instances;
      opt.library = &library;
      opt.instancing = !o->noInstancing;
      opt.skippedTypes = &skipped;
    }
    Status s = exportGltf(o->out, *sc.world, mesh, opt);
    if (!s) throw UserError(s.error());
    for (const std::string& k : skipped)
      std::fprintf(stderr, "outdoor-editor: warning: not exported: %s\n", k.c_str());
    std::printf("wrote %s: %zu terrain triangles, %zu models%s\n", o->out.c_str(), mesh.triangleCount(),
                o->terrainOnly ? size_t(0) : sc.instances.size(),
                o->terrainOnly || o->noInstancing ? "" : " (EXT_mesh_gpu_instancing)");
    return 0;
  };
}

}  // namespace oe::cli
