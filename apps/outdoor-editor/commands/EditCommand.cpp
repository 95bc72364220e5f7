// outdoor-editor [edit [SCENE]] [--script INPUT.json] [--camera EX,EY,EZ:TX,TY,TZ] [--size WxH]
// [--validation] [--raster pipeline|compute|auto]: the editor window (the default scene when none is given).
#include "commands/Command.h"
#include "commands/Parse.h"
#include "editor/EditorApp.h"

namespace oe::cli {

Runner addEditCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("edit", "Open the editor window (the default command)");
  auto o = std::make_shared<editor::EditorOptions>();
  auto size = std::make_shared<std::string>();
  cmd->add_option("SCENE", o->scene, "Scene file to open (default: a new default scene)");
  cmd->add_option("--script", o->script, "Recorded input to play (JSON, see editor/InputScript.h)");
  cmd->add_option("--camera", o->camera, "Start camera EX,EY,EZ:TX,TY,TZ");
  cmd->add_option("--size", *size, "Window size WxH (default: as last time)");
  cmd->add_flag("--validation", o->validation, "Enable the Vulkan validation layer; exit 3 on any message");
  cmd->add_option("--raster", o->raster,
                  "Draw through the graphics 'pipeline', the 'compute' rasteriser, or 'auto': the faster "
                  "of the two, timed on the scene the first time a device is used and kept in the settings")
      ->check(CLI::IsMember({"pipeline", "compute", "auto"}));
  return [o, size]() {
    if (!size->empty()) {
      auto v = parseFloats(*size, 2, "--size", "x");
      if (v[0] < 200 || v[1] < 150 || v[0] > 16384 || v[1] > 16384)
        throw UserError("--size must be at least 200x150");
      o->width = int(v[0]), o->height = int(v[1]);
    }
    return editor::runEditor(*o);
  };
}

}  // namespace oe::cli
