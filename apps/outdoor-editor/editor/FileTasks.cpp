#include "editor/FileTasks.h"

#include <filesystem>

#include "core/io/Heightmap.h"
#include "editor/Editor.h"

namespace oe::editor {
namespace {

namespace fs = std::filesystem;

std::string fileName(const std::string& path) {
  return fs::path(path).filename().string();
}

// NAME.oescene beside the heightmap, or the first NAME-k.oescene that does not exist.
std::string freeSceneBeside(const std::string& heightmap) {
  std::string out = fs::path(heightmap).replace_extension(".oescene").string();
  std::error_code ec;
  for (int k = 2; fs::exists(out, ec); ++k)
    out = (fs::path(heightmap).parent_path() /
           (fs::path(heightmap).stem().string() + "-" + std::to_string(k) + ".oescene"))
              .string();
  return out;
}

// The heightmap as a new scene, saved in full to a free name beside it.
Result<std::unique_ptr<Document>> heightmapScene(const std::string& path, Progress& p) {
  auto hf = readHeightmapPng(path);
  if (!hf) return Error{hf.error()};
  auto w = worldFromHeightmap(hf.value(), 64.0f, 1.0f);
  if (!w) return Error{w.error()};
  auto doc = Document::adopt(std::move(w.value()), freeSceneBeside(path), &p);
  if (!doc) return doc;
  if (Status s = doc.value()->save(&p); !s) return Error{s.error()};
  return doc;
}

std::string exportedStatus(const Status& s, const std::string& path, size_t skipped) {
  if (!s) return s.error() == kCancelled ? "export cancelled: nothing written" : s.error();
  if (skipped == 0) return "exported " + path;
  return "exported " + path + " without " + std::to_string(skipped) + " model types";
}

}  // namespace

void FileTasks::save() {
  std::string path = editor_.doc().path();
  editor_.startTask("Saving " + fileName(path), [this, path](Progress& p) {
    Status s = editor_.doc().save(&p);
    return [this, s, path] {
      editor_.status = s ? "saved " + path : s.error();
      if (s) editor_.settings().addRecent(path);
    };
  });
}

void FileTasks::saveAs(const std::string& path) {
  editor_.startTask("Saving " + fileName(path), [this, path](Progress& p) {
    Status s = editor_.doc().writeAs(path, &p);
    return [this, s, path] {
      editor_.status = s ? "saved " + path : s.error();
      if (!s) return;
      editor_.doc().adoptPath(path);  // here, not on the worker: the window reads the path every frame
      editor_.settings().addRecent(path);
    };
  });
}

BackgroundTask::Finish FileTasks::adoptWhenDone(Opened r) {
  auto shared = std::make_shared<Opened>(std::move(r));
  return [this, shared] {
    if (!*shared)
      editor_.status = shared->error() == kCancelled ? "cancelled: the scene is as it was" : shared->error();
    else
      editor_.adopt(std::move(shared->value()));
  };
}

void FileTasks::replaceDocument(std::string title, std::function<Opened(Progress&)> make) {
  editor_.startTask(
      std::move(title), [this, make = std::move(make)](Progress& p) { return adoptWhenDone(make(p)); }, true);
}

void FileTasks::open(const std::string& path) {
  replaceDocument("Opening " + fileName(path), [path](Progress& p) { return Document::open(path, &p); });
}

void FileTasks::recover(const std::string& autosave, const std::string& scenePath) {
  replaceDocument("Recovering " + fileName(autosave),
                  [autosave, scenePath](Progress& p) { return Document::recover(autosave, scenePath, &p); });
}

void FileTasks::newScene(const std::string& preset, IVec3 size, uint32_t seed) {
  replaceDocument("Generating a " + preset + " world",
                  [preset, size, seed](Progress& p) { return Document::create(preset, size, seed, &p); });
}

void FileTasks::importHeightmap(const std::string& path) {
  replaceDocument("Importing " + fileName(path),
                  [path](Progress& p) -> Opened { return heightmapScene(path, p); });
}

void FileTasks::exportGltf(const std::string& path) {
  if (editor_.doc().streamed()) {
    editor_.status =
        "this world is streamed (too large to generate whole): the window exports whole worlds only; "
        "export a region of it with 'outdoor-editor export SCENE --box ...'";
    return;
  }
  // The form is taken now: the dialog may change it while the task runs.
  auto work = [this, path, instanced = exportInstanced](Progress& p) -> BackgroundTask::Finish {
    GltfOptions o;
    o.binary = fs::path(path).extension() != ".gltf";
    if (materials_) materials_(o);
    o.instances = &editor_.doc().instances();
    o.library = &editor_.doc().library();
    o.instancing = instanced;
    o.progress = &p;
    auto skipped = std::make_shared<std::vector<std::string>>();
    o.skippedTypes = skipped.get();
    Status s = oe::exportGltf(path, editor_.doc().world(), editor_.doc().mesh(), o);
    return [this, s, path, skipped] { editor_.status = exportedStatus(s, path, skipped->size()); };
  };
  editor_.startTask("Exporting " + fileName(path), work, true);
}

void FileTasks::importModel(const std::string& path) {
  if (editor_.refuseWhileBusy()) return;
  auto r = editor_.doc().importModel(path);
  if (!r) {
    editor_.status = r.error();
    return;
  }
  editor_.tool.mode = Mode::Place;
  editor_.tool.modelType = r.value();
  editor_.sceneView().catalogChanged();  // a palette picture for it too
  editor_.status = "imported " + editor_.doc().catalog()[r.value()].name;
}

}  // namespace oe::editor
