// outdoor-editor export-json SCENE --out scene.json
// outdoor-editor import-json scene.json --out SCENE [--force]
#include <cstdio>

#include "commands/Command.h"
#include "commands/SceneLoading.h"
#include "core/io/SceneJson.h"

namespace oe::cli {

Runner addExportJsonCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("export-json", "Write the scene as human-readable JSON (voxels as base64 of zstd)");
  struct Opts {
    std::string scene, out;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("SCENE", o->scene, "Scene file")->required();
  cmd->add_option("--out", o->out, "JSON file to write")->required();
  return [o]() {
    Scene sc = loadSceneOrThrow(o->scene);
    Status s = exportSceneJson(o->out, sc);
    if (!s) throw UserError(s.error());
    std::printf("wrote %s\n", o->out.c_str());
    return 0;
  };
}

Runner addImportJsonCommand(CLI::App& app) {
  auto* cmd =
      app.add_subcommand("import-json", "Read a scene JSON (from export-json) and save it as a scene file");
  struct Opts {
    std::string json, out;
    bool force = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("JSON", o->json, "Scene JSON")->required();
  cmd->add_option("--out", o->out, "Scene file to write (.oescene)")->required();
  addForceFlag(cmd, o->force);
  return [o]() {
    refuseToReplace(o->out, o->force);
    auto r = importSceneJson(o->json);
    if (!r) throw UserError(r.error());
    Status s = saveAnyScene(o->out, r.value(), SaveMode::Full);
    if (!s) throw UserError(s.error());
    std::printf("wrote %s\n", o->out.c_str());
    return 0;
  };
}

}  // namespace oe::cli
