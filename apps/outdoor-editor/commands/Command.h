#pragma once
// Each headless command registers itself on the CLI11 app; its callback returns the exit code.
#include <filesystem>
#include <functional>
#include <stdexcept>
#include <string>

#include <CLI/CLI.hpp>

namespace oe::cli {

// Exit code for bad input (arguments, files): one clear line on stderr.
inline constexpr int kExitBadInput = 2;

// Thrown by a command for bad input; main prints "outdoor-editor: error: <what>" and exits 2.
struct UserError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

using Runner = std::function<int()>;

// Commands that create a scene file refuse to replace one that exists unless --force is given: a
// name typed twice must not swap an edited scene for a fresh one. (A directory there is left to
// the save, which cannot write it.)
inline void addForceFlag(CLI::App* cmd, bool& force) {
  cmd->add_flag("--force", force, "Replace the output file if it exists");
}
inline void refuseToReplace(const std::string& path, bool force) {
  std::error_code ec;
  if (!force && std::filesystem::exists(path, ec) && !std::filesystem::is_directory(path, ec))
    throw UserError("'" + path + "' exists; pass --force to replace it");
}

Runner addNewCommand(CLI::App& app);
Runner addInfoCommand(CLI::App& app);
Runner addExportMeshCommand(CLI::App& app);
Runner addRenderCommand(CLI::App& app);
Runner addMaterialsCommand(CLI::App& app);
Runner addApplyCommand(CLI::App& app);
Runner addExportCommand(CLI::App& app);
Runner addExportJsonCommand(CLI::App& app);
Runner addImportJsonCommand(CLI::App& app);
Runner addImportHeightmapCommand(CLI::App& app);
Runner addExportHeightmapCommand(CLI::App& app);
Runner addEditCommand(CLI::App& app);

}  // namespace oe::cli
