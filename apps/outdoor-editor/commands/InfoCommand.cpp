// outdoor-editor info SCENE [--json]
#include <cinttypes>
#include <cstdio>
#include <map>

#include <nlohmann/json.hpp>

#include "commands/Command.h"
#include "commands/SceneLoading.h"
#include "core/mesh/MarchingCubes.h"
#include "core/mesh/TerrainMesh.h"

namespace oe::cli {

Runner addInfoCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "info", "Print a scene's size, chunk and memory statistics, mesh size and voxel hash");
  struct Opts {
    std::string scene;
    bool json = false;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("SCENE", o->scene, "Scene file (.oevox)")->required();
  cmd->add_flag("--json", o->json, "Print one JSON object instead of text");
  return [o]() {
    Scene sc = loadSceneOrThrow(o->scene);
    World& w = *sc.world;
    TerrainMesh mesh(w);
    mesh.update(w, MarchingCubes());
    World::Stats st = w.stats();
    StoredChunks kept = storedChunks(sc);
    size_t surfaceChunks = 0;
    for (const ChunkMesh& m : mesh.meshes()) surfaceChunks += m.empty() ? 0 : 1;
    IVec3 size = w.bounds().size();
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016" PRIx64, w.contentHash());
    double bytesPerVoxel = double(st.memoryBytes) / double(w.bounds().volume());
    std::map<std::string, size_t> perType;
    for (const Instance& i : sc.instances.all()) perType[sc.catalog[i.type].name]++;
    size_t userTypes = sc.catalog.size() - Catalog::builtIn().size();
    if (o->json) {
      nlohmann::json j = {
          {"file", o->scene},
          {"generator", sc.settings.generator},
          {"seed", sc.settings.seed},
          {"size", {size.x, size.y, size.z}},
          {"bounds_min", {w.bounds().min.x, w.bounds().min.y, w.bounds().min.z}},
          {"bounds_max", {w.bounds().max.x, w.bounds().max.y, w.bounds().max.z}},
          {"chunks", st.chunks},
          {"stored_chunks", kept.stored},
          {"generated_chunks", kept.generated},
          {"uniform_chunks", st.uniformChunks},
          {"dense_chunks", st.denseChunks},
          {"surface_chunks", surfaceChunks},
          {"voxel_memory_bytes", st.memoryBytes},
          {"bytes_per_voxel", bytesPerVoxel},
          {"triangles", mesh.triangleCount()},
          {"vertices", mesh.vertexCount()},
          {"voxel_hash", hash},
          {"instances", sc.instances.size()},
          {"instances_by_type", perType},
          {"user_model_types", userTypes},
      };
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("scene          %s\n", o->scene.c_str());
      std::printf("generator      %s (seed %u)\n", sc.settings.generator.c_str(), sc.settings.seed);
      std::printf("size           %d x %d x %d voxels, from (%d, %d, %d)\n", size.x, size.y, size.z,
                  w.bounds().min.x, w.bounds().min.y, w.bounds().min.z);
      std::printf("chunks         %zu: %zu uniform, %zu dense, %zu with surface\n", st.chunks,
                  st.uniformChunks, st.denseChunks, surfaceChunks);
      std::printf("saving stores  %zu chunks, %zu left to the preset to generate\n", kept.stored,
                  kept.generated);
      std::printf("voxel memory   %zu bytes (%.3f bytes/voxel)\n", st.memoryBytes, bytesPerVoxel);
      std::printf("mesh           %zu triangles, %zu vertices\n", mesh.triangleCount(), mesh.vertexCount());
      std::printf("voxel hash     %s\n", hash);
      std::printf("models         %zu placed", sc.instances.size());
      for (auto& [name, n] : perType)
        std::printf("%s %zu %s", &name == &perType.begin()->first ? ":" : ",", n, name.c_str());
      std::printf("; %zu user model types\n", userTypes);
    }
    return 0;
  };
}

}  // namespace oe::cli
