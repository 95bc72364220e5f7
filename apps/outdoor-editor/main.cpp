// outdoor-editor: the editor (window) and its headless commands.
#include <cstdio>
#include <map>

#include "commands/Command.h"

int main(int argc, char** argv) {
  using namespace oe::cli;
  CLI::App app{"Outdoor Editor: build outdoor 3D scenes on a voxel terrain.", "outdoor-editor"};
  app.set_version_flag("--version", "outdoor-editor 0.1.0");
  app.require_subcommand(0, 1);
  std::map<std::string, Runner> runners;
  runners["new"] = addNewCommand(app);
  runners["info"] = addInfoCommand(app);
  runners["export-mesh"] = addExportMeshCommand(app);
  runners["render"] = addRenderCommand(app);
  runners["materials"] = addMaterialsCommand(app);
  runners["apply"] = addApplyCommand(app);
  runners["export"] = addExportCommand(app);
  runners["export-json"] = addExportJsonCommand(app);
  runners["import-json"] = addImportJsonCommand(app);
  runners["import-heightmap"] = addImportHeightmapCommand(app);
  runners["export-heightmap"] = addExportHeightmapCommand(app);
  runners["edit"] = addEditCommand(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "outdoor-editor: error: %s (see --help)\n", e.what());
    return kExitBadInput;
  }
  try {
    for (auto& [name, run] : runners)
      if (app.got_subcommand(name)) return run();
    return runners["edit"]();  // no command: the editor on the default scene
  } catch (const UserError& e) {
    std::fprintf(stderr, "outdoor-editor: error: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "outdoor-editor: error: %s\n", e.what());
    return 1;
  }
}
