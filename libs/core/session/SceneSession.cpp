#include "core/session/SceneSession.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <filesystem>

#include "core/io/SceneFile.h"
#include "core/io/SceneGenerator.h"
#include "core/scene/DefaultScene.h"
#include "core/voxel/generators/Generator.h"

namespace oe {
namespace {
// How far a streamed world's picks reach: on what is drawn, and on the field where nothing is.
constexpr float kStreamedPickDistance = 20000.0f, kStreamedMarchDistance = 4000.0f;
}  // namespace

SceneSession::SceneSession(Scene scene, std::string path) : scene_(std::move(scene)), path_(std::move(path)) {
  library_ = std::make_unique<ModelLibrary>(scene_.catalog,
                                            ModelLoadContext{std::filesystem::path(path_).parent_path()});
}

Result<std::unique_ptr<SceneSession>> SceneSession::meshed(std::unique_ptr<SceneSession> s,
                                                           Progress* progress) {
  if (*validateWholeWorld(s->world().bounds())) {
    if (Status st = s->startStreaming(); !st) return Error{st.error()};
    return s;
  }
  s->mesh_ = std::make_unique<TerrainMesh>(s->world());
  s->world().markAllDirty();
  s->meshedNotTaken_ = s->mesh_->update(s->world(), s->mesher_, progress);
  if (progressCancelled(progress)) return Error{kCancelled};
  return s;
}

Result<std::unique_ptr<SceneSession>> SceneSession::create(const std::string& preset, IVec3 size,
                                                           uint32_t seed, Progress* progress) {
  Box b = presetBounds(preset, size);
  if (const char* why = validateWorldBounds(b); *why) return Error{why};
  std::string err;
  auto gen = makeGenerator(preset, seed, b, &err);
  if (!gen) return Error{err};
  auto world = std::make_unique<World>(b);
  if (*validateWholeWorld(b)) {  // streamed: nothing is made until it is needed
    for (size_t i = 0; i < world->chunkCount(); ++i) world->markGenerated(world->chunkAt(i));
    world->setGeneratedBy(gen->origin());
    world->clearUnsaved();
  } else {
    generateWorld(*world, *gen, progress);
    if (progressCancelled(progress)) return Error{kCancelled};
    world->markAllUnsaved();
  }
  return meshed(std::unique_ptr<SceneSession>(new SceneSession(Scene(std::move(world), {preset, seed}), "")),
                progress);
}

Result<std::unique_ptr<SceneSession>> SceneSession::builtInDefault(Progress* progress) {
  auto scene = makeDefaultScene();
  if (!scene) return Error{scene.error()};
  return meshed(std::unique_ptr<SceneSession>(new SceneSession(std::move(scene.value()), "")), progress);
}

Result<std::unique_ptr<SceneSession>> SceneSession::open(const std::string& path, Progress* progress) {
  auto r = loadSceneAsEdited(path, progress);
  if (!r) return Error{r.error()};
  return meshed(std::unique_ptr<SceneSession>(new SceneSession(std::move(r.value()), path)), progress);
}

Result<std::unique_ptr<SceneSession>> SceneSession::adopt(Scene scene, std::string path, Progress* progress) {
  if (!scene.world) return Error{"the scene has no terrain"};
  scene.world->markAllUnsaved();
  scene.instances.markAllUnsaved();
  auto s = std::unique_ptr<SceneSession>(new SceneSession(std::move(scene), std::move(path)));
  s->fullSave_ = true;
  s->modified_ = true;
  return meshed(std::move(s), progress);
}

std::string SceneSession::autosaveOf(const std::string& scenePath) {
  std::filesystem::path p(scenePath);
  return (p.parent_path() / (p.stem().string() + ".autosave.oescene")).string();
}

bool SceneSession::hasNewerAutosave(const std::string& scenePath) {
  namespace fs = std::filesystem;
  std::error_code ec, ec2;
  auto autosave = fs::last_write_time(autosaveOf(scenePath), ec), scene = fs::last_write_time(scenePath, ec2);
  return !ec && !ec2 && autosave > scene;
}

Result<std::unique_ptr<SceneSession>> SceneSession::recover(const std::string& autosave,
                                                            const std::string& scenePath,
                                                            Progress* progress) {
  auto r = loadSceneAsEdited(autosave, progress);
  if (!r) return Error{r.error()};
  return adopt(std::move(r.value()), scenePath, progress);
}

Status SceneSession::save(Progress* progress) {
  if (path_.empty()) return Error{"the scene has no file yet: use Save As"};
  Status s = saveAnyScene(path_, scene_, fullSave_ ? SaveMode::Full : SaveMode::ChangedChunks, progress);
  if (s) modified_ = false, fullSave_ = false;
  return s;
}

Status SceneSession::saveAs(const std::string& path, Progress* progress) {
  Status s = writeAs(path, progress);
  if (s) adoptPath(path);
  return s;
}

namespace {
// The folder a file lies in, absolute (a bare file name lies in the working directory).
std::filesystem::path folderOf(const std::string& file) {
  std::error_code ec;
  return std::filesystem::absolute(file, ec).lexically_normal().parent_path();
}

bool usesFiles(const ModelSourceSpec& s) {
  if (s.kind == ModelSourceSpec::Kind::File) return true;
  for (const auto& p : s.parts)
    if (usesFiles(p.source)) return true;
  return false;
}
}  // namespace

std::string SceneSession::whyNotSaveAs(const std::string& path) const {
  // The scene's own model files are found relative to its folder: another folder would lose them.
  if (path_.empty() || folderOf(path) == folderOf(path_)) return "";
  std::string names;
  for (const ModelType& t : scene_.catalog.types())
    if (usesFiles(t.source)) names += (names.empty() ? "" : ", ") + t.name;
  if (names.empty()) return "";
  return "the scene's own models (" + names + ") are files in " + folderOf(path_).string() +
         ": save the scene in that folder, or copy the models beside the new file first";
}

Status SceneSession::writeAs(const std::string& path, Progress* progress) {
  if (std::string why = whyNotSaveAs(path); !why.empty()) return Error{why};
  return saveAnyScene(path, scene_, SaveMode::Full, progress);
}

void SceneSession::followFolder(const std::string& path) {
  namespace fs = std::filesystem;
  // User models are found relative to the scene's folder.
  if (fs::path(path).parent_path() != fs::path(path_).parent_path())
    library_ = std::make_unique<ModelLibrary>(scene_.catalog, ModelLoadContext{fs::path(path).parent_path()});
}

void SceneSession::adoptPath(const std::string& path) {
  followFolder(path);
  path_ = path;
  modified_ = false;
  fullSave_ = false;
}

Result<uint32_t> SceneSession::importModel(const std::string& file, const std::string& typeName) {
  namespace fs = std::filesystem;
  if (path_.empty())
    return Error{"save the scene first: it refers to model files by their path relative to its folder"};
  std::error_code ec;
  fs::path folder = folderOf(path_);
  fs::path rel = fs::absolute(file, ec).lexically_normal().lexically_relative(folder);
  if (rel.empty() || *rel.begin() == "..")
    return Error{"'" + file + "' is outside the scene's folder (" + folder.string() +
                 "): copy the model and its textures there first"};
  // A name the caller chose is kept (addUserModel refuses one in use); one made from the file's
  // name gets a number if it is taken.
  std::string stem = fs::path(file).stem().string(), name = typeName.empty() ? stem : typeName;
  for (int k = 2; typeName.empty() && scene_.catalog.find(name); ++k) name = stem + "_" + std::to_string(k);
  auto r = addUserModel(scene_.catalog, {folder}, rel.generic_string(), name);
  if (r) modified_ = true;
  return r;
}

Status SceneSession::saveCopy(const std::string& path) {
  return saveScene(path, scene_, SaveMode::Copy);
}

std::string SceneSession::autosavePath(const std::string& configFolder) const {
  namespace fs = std::filesystem;
  if (path_.empty()) return (fs::path(configFolder) / "untitled.autosave.oescene").string();
  return autosaveOf(path_);
}

template <class F>
auto SceneSession::timed(F&& f) {
  auto t0 = std::chrono::steady_clock::now();
  auto r = f();
  lastEditMs_ = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  if (r) modified_ = true;
  return r;
}

Result<SceneSculptResult> SceneSession::sculpt(const BrushStroke& s, std::string label) {
  if (label.empty()) label = strokeLabel(s.operation);
  return timed([&] {
    if (streamed_) streamed_->settle();  // the levels' worker reads the edited voxels
    // Only a valid stroke makes chunks resident (sculptScene refuses the others, changing nothing).
    if (validateStroke(s)) residentAround(s.centre, s.radius + float(kMaxMeshPadding) + 2.0f);
    return sculptScene(refs(), s, std::move(label));
  });
}
Result<uint32_t> SceneSession::place(const PlaceParams& p) {
  return timed([&] { return placeModel(refs(), p); });
}
Result<size_t> SceneSession::scatterModels(const ScatterParams& p) {
  return timed([&] {
    if (p.radius > 0.0f && p.radius <= kMaxScatterRadius) residentAround(p.centre, p.radius + 4.0f);
    return scatter(refs(), p);
  });
}

Status SceneSession::startStreaming() {
  std::string err;
  generator_ = sceneGenerator(scene_.settings, world().bounds(), &err);
  if (!generator_) return Error{"a world this large is streamed from its generator, and it has none: " + err};
  world().clearAllDirty();
  streamed_ =
      std::make_unique<StreamedTerrain>(world(), *generator_, StreamedTerrain::kDefaultResidentBudget);
  return {};
}

void SceneSession::setLodSettings(const LodSettings& settings) {
  if (!streamed_) return;
  streamed_->setLodSettings(settings);
}

void SceneSession::residentAround(glm::vec3 p, float reach) {
  if (!streamed_ || !std::isfinite(p.x) || !std::isfinite(p.z) || !(reach >= 0.0f)) return;
  // Bad parameters are refused by the edit itself; an absurd reach is clipped to the world here.
  const Box& b = world().bounds();
  auto clampTo = [](float v, int lo, int hi) { return int(std::clamp(v, float(lo), float(hi))); };
  IVec3 lo(clampTo(std::floor(p.x - reach), b.min.x, b.max.x), b.min.y,
           clampTo(std::floor(p.z - reach), b.min.z, b.max.z));
  IVec3 hi(clampTo(std::ceil(p.x + reach) + 1, b.min.x, b.max.x), b.max.y,
           clampTo(std::ceil(p.z + reach) + 1, b.min.z, b.max.z));
  if (hi.x > lo.x && hi.z > lo.z) streamed_->makeResident({lo, hi});
}

void SceneSession::prepareEdit(glm::vec3 centre, float radius) {
  if (radius > 0.0f && radius <= 2.0f * kMaxBrushRadius)             // a brush's, and a margin for the hover
    residentAround(centre, radius + float(kMaxMeshPadding) + 2.0f);  // as sculpt and paint do
}

void SceneSession::stream(const StreamView& view, SceneChangeSink& sink) {
  if (!streamed_) return;
  streamed_->takeEdits();
  LodTerrain::Update u = streamed_->stream(view);
  if (!u.added.empty() || !u.removed.empty()) sink.levelsChanged(streamed_->levels(), u);
}

std::optional<GroundHit> SceneSession::groundNear(glm::vec3 at, float below, float above) {
  if (!std::isfinite(below) || !std::isfinite(above) || below < 0.0f || above < 0.0f) return std::nullopt;
  residentAround(at, 2.0f);
  return probeGround(world(), at.x, at.z, at.y, at.y - below, at.y + above);
}

std::optional<TerrainHit> SceneSession::refine(const TerrainHit& hit, glm::vec3 eye) {
  if (!streamed_ || hit.level == 0) return hit;
  glm::vec3 d = hit.position - eye;
  float len = glm::length(d);
  if (!(len > 0.0f) || !std::isfinite(len)) return std::nullopt;
  TerrainHit h = hit;
  h.distance = len;
  return streamed_->refine(h, Ray{eye, d / len});
}
Result<size_t> SceneSession::erase(const EraseParams& p) {
  return timed([&] { return eraseInstances(refs(), p); });
}

bool SceneSession::undo() {
  if (!undo_.canUndo()) return false;
  if (streamed_) streamed_->settle();
  undoScene(refs());
  modified_ = true;
  return true;
}

bool SceneSession::redo() {
  if (!undo_.canRedo()) return false;
  if (streamed_) streamed_->settle();
  redoScene(refs());
  modified_ = true;
  return true;
}

void SceneSession::beginStroke() {
  strokeMark_ = undo_.mark();
}

void SceneSession::endStroke() {
  if (!strokeMark_) return;
  uint64_t stamps = undo_.mark() > *strokeMark_ ? undo_.mark() - *strokeMark_ : 0;
  if (stamps >= 2 && undo_.undoCount() > 0)
    undo_.mergeSince(*strokeMark_,
                     undo_.label(undo_.undoCount() - 1) + " (" + std::to_string(stamps) + " stamps)");
  strokeMark_.reset();
}

std::optional<TerrainHit> SceneSession::pickAsDrawn(const Ray& ray) const {
  if (streamed_) return streamed_->pick(ray, kStreamedPickDistance);
  return pickTerrain(world(), *mesh_, ray);
}

std::optional<TerrainHit> SceneSession::pick(const Ray& ray) {
  if (streamed_) {
    streamed_->takeEdits();
    // Refined at every level: a full-detail mesh may be stale (an edit not streamed yet).
    if (auto h = streamed_->pick(ray, kStreamedPickDistance)) {
      auto r = streamed_->refine(*h, ray);
      return r ? r : h;
    }
    return streamed_->march(ray, kStreamedMarchDistance);  // nothing drawn there (yet)
  }
  std::vector<ChunkCoord> changed = mesh_->update(world(), mesher_);
  meshedNotTaken_.insert(meshedNotTaken_.end(), changed.begin(), changed.end());
  return pickTerrain(world(), *mesh_, ray);
}

PublishedChanges SceneSession::publishChanges(SceneChangeSink& sink, Progress* progress) {
  PublishedChanges out;
  if (streamed_) {
    streamed_->takeEdits();  // the levels follow in stream()
  } else {
    std::vector<ChunkCoord> chunks = remesh(progress);
    out.chunks = chunks.size();
    if (!chunks.empty()) sink.chunksChanged(world(), *mesh_, chunks);
  }
  out.types = instances().takeChangedTypes();
  if (!published_)
    for (const Instance& i : instances().all()) out.types.insert(i.type);
  published_ = true;
  if (!out.types.empty()) sink.instancesChanged(instances(), *library_, out.types);
  return out;
}

std::vector<ChunkCoord> SceneSession::remesh(Progress* progress) {
  std::vector<ChunkCoord> out = mesh_->update(world(), mesher_, progress);
  if (!meshedNotTaken_.empty()) {
    // A chunk remeshed for a pick and again since is reported once.
    out.insert(out.end(), meshedNotTaken_.begin(), meshedNotTaken_.end());
    meshedNotTaken_.clear();
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
  }
  return out;
}

}  // namespace oe
