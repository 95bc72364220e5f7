// outdoor-editor export-mesh SCENE --out terrain.obj
#include <cstdio>

#include "commands/Command.h"
#include "commands/SceneLoading.h"
#include "core/io/ObjExport.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/TerrainMesh.h"

namespace oe::cli {

Runner addExportMeshCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("export-mesh", "Write the terrain mesh as Wavefront OBJ (positions and normals)");
  struct Opts {
    std::string scene, out;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("SCENE", o->scene, "Scene file (.oevox)")->required();
  cmd->add_option("--out", o->out, "OBJ file to write")->required();
  return [o]() {
    Scene sc = loadSceneOrThrow(o->scene);
    TerrainMesh mesh(*sc.world);
    mesh.update(*sc.world, MarchingCubes());
    Status s = exportObj(o->out, *sc.world, mesh);
    if (!s) throw UserError(s.error());
    std::printf("wrote %s: %zu triangles, %zu vertices\n", o->out.c_str(), mesh.triangleCount(),
                mesh.vertexCount());
    return 0;
  };
}

}  // namespace oe::cli
