// outdoor-editor new OUT --preset P [--size X,Y,Z] [--seed N] [--force]
#include <algorithm>
#include <charconv>
#include <chrono>
#include <cstdio>

#include "commands/Command.h"
#include "core/io/SceneFile.h"
#include "core/voxel/generators/Generator.h"

namespace oe::cli {
namespace {

IVec3 parseSize(const std::string& s) {
  IVec3 v(0);
  const char* p = s.data();
  const char* end = s.data() + s.size();
  for (int i = 0; i < 3; ++i) {
    long long x = 0;
    auto r = std::from_chars(p, end, x);
    if (r.ec != std::errc() || x <= 0 || x > (1 << 24))
      throw UserError("--size must be three positive integers X,Y,Z (got '" + s + "')");
    v[i] = int(x);
    p = r.ptr;
    if (i < 2) {
      if (p == end || *p != ',')
        throw UserError("--size must be three positive integers X,Y,Z (got '" + s + "')");
      ++p;
    }
  }
  if (p != end) throw UserError("--size must be three positive integers X,Y,Z (got '" + s + "')");
  return v;
}

}  // namespace

Runner addNewCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand("new", "Generate a new scene from a preset and write it");
  struct Opts {
    std::string out, preset = "default", size;
    std::string seed = "1";
    bool force = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("OUT", o->out, "Scene file to write (.oescene; .oevox for the terrain-only format)")
      ->required();
  cmd->add_option("--preset", o->preset, "default | flat | hills | planet")->capture_default_str();
  cmd->add_option("--size", o->size,
                  "World size in voxels X,Y,Z, multiples of 32 (default 256,128,256; planet 192,192,192)");
  cmd->add_option("--seed", o->seed, "Random seed, 0..4294967295")->capture_default_str();
  addForceFlag(cmd, o->force);
  return [o]() {
    auto names = presetNames();
    if (std::find(names.begin(), names.end(), o->preset) == names.end())
      throw UserError("unknown preset '" + o->preset + "' (choose default, flat, hills or planet)");
    IVec3 size =
        o->size.empty() ? (o->preset == "planet" ? IVec3(192) : IVec3(256, 128, 256)) : parseSize(o->size);
    unsigned long long seed = 0;
    auto r = std::from_chars(o->seed.data(), o->seed.data() + o->seed.size(), seed);
    if (r.ec != std::errc() || r.ptr != o->seed.data() + o->seed.size() || seed > 0xFFFFFFFFull)
      throw UserError("--seed must be an integer from 0 to 4294967295 (got '" + o->seed + "')");
    Box bounds = presetBounds(o->preset, size);
    if (const char* why = validateWorldBounds(bounds); *why) throw UserError(std::string("--size: ") + why);
    refuseToReplace(o->out, o->force);

    auto t0 = std::chrono::steady_clock::now();
    SceneSettings settings{o->preset, uint32_t(seed)};
    Status s;
    if (o->out.size() >= 6 && o->out.compare(o->out.size() - 6, 6, ".oevox") == 0) {
      // The terrain-only format holds every voxel: generate them.
      if (const char* why = validateWholeWorld(bounds); *why) throw UserError(std::string("--size: ") + why);
      Scene scene(std::make_unique<World>(bounds), settings);
      std::string err;
      auto gen = makeGenerator(o->preset, uint32_t(seed), bounds, &err);
      if (!gen) throw UserError(err);
      generateWorld(*scene.world, *gen);
      s = saveAnyScene(o->out, scene, SaveMode::Full);
    } else {
      s = writeNewScene(o->out, settings, bounds);  // the preset and seed: generated when opened
    }
    if (!s) throw UserError(s.error());
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    std::printf("wrote %s: preset %s, seed %llu, %d x %d x %d voxels (%.0f ms)\n", o->out.c_str(),
                o->preset.c_str(), seed, size.x, size.y, size.z, ms);
    return 0;
  };
}

}  // namespace oe::cli
