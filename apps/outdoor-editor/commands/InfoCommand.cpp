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
    bool streamed = false;
    auto loaded = loadSceneAsEdited(o->scene, nullptr, &streamed);
    if (!loaded) throw UserError(loaded.error());
    Scene sc = std::move(loaded.value());
    World& w = *sc.world;
    // A streamed world is held as its stored chunks: those are what its statistics count, and
    // its whole mesh is never made (it is drawn in levels of detail).
    size_t surfaceChunks = 0, triangles = 0, vertices = 0;
    if (!streamed) {
      TerrainMesh mesh(w);
      mesh.update(w, MarchingCubes());
      for (const ChunkMesh& m : mesh.meshes()) surfaceChunks += m.empty() ? 0 : 1;
      triangles = mesh.triangleCount(), vertices = mesh.vertexCount();
    }
    World::Stats st = w.stats();
    StoredChunks kept = storedChunks(sc);
    IVec3 size = w.bounds().size();
    char hash[17];
    std::snprintf(hash, sizeof hash, "%016" PRIx64, w.contentHash());
    auto orNull = [&](auto v) { return streamed ? nlohmann::json() : nlohmann::json(v); };
    double bytesPerVoxel = double(st.memoryBytes) / double(w.bounds().volume());
    std::map<std::string, size_t> perType;
    for (const Instance& i : sc.instances.all()) perType[sc.catalog[i.type].name]++;
    size_t userTypes = sc.catalog.size() - Catalog::builtIn().size();
    if (o->json) {
      nlohmann::json j = {
          {"file", o->scene},
          {"generator", sc.settings.generator},
          {"generator_version", sc.settings.generatorVersion},
          {"seed", sc.settings.seed},
          {"size", {size.x, size.y, size.z}},
          {"bounds_min", {w.bounds().min.x, w.bounds().min.y, w.bounds().min.z}},
          {"bounds_max", {w.bounds().max.x, w.bounds().max.y, w.bounds().max.z}},
          {"chunks", st.chunks},
          {"stored_chunks", kept.stored},
          {"generated_chunks", kept.generated},
          {"uniform_chunks", st.uniformChunks},
          {"dense_chunks", st.denseChunks},
          {"streamed", streamed},
          {"surface_chunks", orNull(surfaceChunks)},
          {"voxel_memory_bytes", st.memoryBytes},
          {"bytes_per_voxel", bytesPerVoxel},
          {"triangles", orNull(triangles)},
          {"vertices", orNull(vertices)},
          {"voxel_hash", orNull(hash)},
          {"instances", sc.instances.size()},
          {"instances_by_type", perType},
          {"user_model_types", userTypes},
      };
      std::printf("%s\n", j.dump(2).c_str());
    } else {
      std::printf("scene          %s\n", o->scene.c_str());
      std::printf("generator      %s (seed %u, version %d)\n", sc.settings.generator.c_str(),
                  sc.settings.seed, sc.settings.generatorVersion);
      std::printf("size           %d x %d x %d voxels, from (%d, %d, %d)\n", size.x, size.y, size.z,
                  w.bounds().min.x, w.bounds().min.y, w.bounds().min.z);
      if (streamed)
        std::printf("chunks         %zu, streamed: %zu held (the stored ones), the rest made when needed\n",
                    st.chunks, kept.stored);
      else
        std::printf("chunks         %zu: %zu uniform, %zu dense, %zu with surface\n", st.chunks,
                    st.uniformChunks, st.denseChunks, surfaceChunks);
      std::printf("saving stores  %zu chunks, %zu left to the preset to generate\n", kept.stored,
                  kept.generated);
      std::printf("voxel memory   %zu bytes (%.3f bytes/voxel)\n", st.memoryBytes, bytesPerVoxel);
      if (streamed) {
        std::printf("mesh           none whole: the world is drawn in levels of detail\n");
      } else {
        std::printf("mesh           %zu triangles, %zu vertices\n", triangles, vertices);
        std::printf("voxel hash     %s\n", hash);
      }
      std::printf("models         %zu placed", sc.instances.size());
      for (auto& [name, n] : perType)
        std::printf("%s %zu %s", &name == &perType.begin()->first ? ":" : ",", n, name.c_str());
      std::printf("; %zu user model types\n", userTypes);
    }
    return 0;
  };
}

}  // namespace oe::cli
