// outdoor-editor import-heightmap IMAGE --out SCENE [--height H] [--cell C] [--raw-size WxH] [--force]
// outdoor-editor export-heightmap SCENE --out h.png [--splat splat.png]
#include <cstdio>

#include "commands/Command.h"
#include "commands/Parse.h"
#include "commands/SceneLoading.h"
#include "core/io/Heightmap.h"

namespace oe::cli {

Runner addImportHeightmapCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("import-heightmap",
                                 "Make a scene from an 8/16-bit grayscale PNG or a RAW16 heightmap");
  struct Opts {
    std::string image, out, rawSize;
    float height = 64.0f, cell = 1.0f;
    bool force = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("IMAGE", o->image, "Heightmap (.png, or .raw with --raw-size)")->required();
  cmd->add_option("--out", o->out, "Scene file to write")->required();
  cmd->add_option("--height", o->height, "Voxels between black and white")->capture_default_str();
  cmd->add_option("--cell", o->cell, "Voxels between neighbouring pixels")->capture_default_str();
  cmd->add_option("--raw-size", o->rawSize, "WxH of a RAW16 (little-endian) heightmap");
  addForceFlag(cmd, o->force);
  return [o]() {
    refuseToReplace(o->out, o->force);
    Result<HeightField> f = Error{""};
    if (!o->rawSize.empty()) {
      auto s = parseFloats(o->rawSize, 2, "--raw-size", "x");
      f = readHeightmapRaw16(o->image, int(s[0]), int(s[1]));
    } else {
      f = readHeightmapPng(o->image);
    }
    if (!f) throw UserError(f.error());
    auto w = worldFromHeightmap(f.value(), o->height, o->cell);
    if (!w) throw UserError(w.error());
    Status s = saveAnyScene(o->out, w.value(), SaveMode::Full);
    if (!s) throw UserError(s.error());
    IVec3 size = w->world->bounds().size();
    std::printf("wrote %s: %dx%d heightmap, world %d x %d x %d voxels\n", o->out.c_str(), f->width, f->height,
                size.x, size.y, size.z);
    return 0;
  };
}

Runner addExportHeightmapCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("export-heightmap",
                                 "Write the top surface as a 16-bit PNG and the top materials as a splatmap");
  struct Opts {
    std::string scene, out, splat;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("SCENE", o->scene, "Scene file")->required();
  cmd->add_option("--out", o->out, "16-bit grayscale PNG: 0 = world floor, 65535 = world ceiling")
      ->required();
  cmd->add_option("--splat", o->splat, "8-bit PNG of the top voxel's material id (default: OUT with -splat)");
  return [o]() {
    Scene sc = loadSceneOrThrow(o->scene);
    std::string splat = o->splat;
    if (splat.empty()) {
      size_t dot = o->out.rfind('.');
      splat = (dot == std::string::npos ? o->out : o->out.substr(0, dot)) + "-splat.png";
    }
    Status s = exportHeightmap(*sc.world, o->out, splat);
    if (!s) throw UserError(s.error());
    std::printf("wrote %s and %s\n", o->out.c_str(), splat.c_str());
    return 0;
  };
}

}  // namespace oe::cli
