// outdoor-editor apply SCENE SCRIPT.json [--out OUT]: applies a list of edits to a scene and saves
// it. Script (version 1):
//   {"version": 1, "operations": [
//     {"brush": "sphere-smooth", "operation": "add", "centre": [x, y, z], "radius": 8, "strength": 0.5,
//      "material": "rock", "falloff": "cosine", "shape": "sphere", "normal": [0, 1, 0], "seed": 7},
//     {"brush": "drill", "pixel": [640, 360],
//      "camera": {"eye": [x, y, z], "target": [x, y, z], "fov": 60, "size": [1280, 720]}},
//     {"place": "stag", "at": [x, y, z], "view": [dx, dy, dz], "seed": 3},
//     {"scatter": "grass", "centre": [x, y, z], "radius": 10, "density": 1.5, "spacing": 0.5,
//      "slope": [0, 30], "height": [10, 60], "materials": ["grass"], "seed": 1},
//     {"erase": "grass", "centre": [x, y, z], "radius": 5},   ("erase": true erases every type)
//     {"import_model": "models/oak.glb", "name": "oak"},  (a user's model file, relative to the
//      scene's folder, becomes model type "oak" in the scene's catalog; later entries may use it)
//     {"undo": 1}, {"redo": 1}]}
// "pixel" + "camera" pick the terrain as a click would ("normal": "hit" then flattens along the
// hit normal; "place" then faces along the click's ray). "place" stands the model on the ground
// nearest "at". Every entry is checked before the first one runs; any error names the entry and
// leaves the scene file untouched.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "commands/Command.h"
#include "core/edit/BrushPresets.h"
#include "core/scene/GroundProbe.h"
#include "core/session/SceneSession.h"
#include "core/voxel/Materials.h"

namespace oe::cli {
namespace {

using nlohmann::json;

struct Step {
  enum class Kind { Stroke, History, Place, Scatter, Erase, Import } kind = Kind::Stroke;
  std::string model;  // Place, Scatter, Erase (empty: every type); Import: the new type's name
  std::string file;   // Import: relative to the scene's folder
  ScatterParams scatter;
  glm::vec3 view{0.0f, 0.0f, -1.0f};
  bool hasView = false;
  BrushStroke stroke;
  bool usePixel = false, hitNormal = false;
  glm::vec2 pixel{0.0f};
  Camera camera;
  int width = 0, height = 0;
  int undo = 0, redo = 0;
};

template <class Names>
std::string joined(const Names& names) {
  std::string out;
  for (const char* n : names) out += (out.empty() ? "" : ", ") + std::string(n);
  return out;
}

std::string brushNames() {
  std::string names;
  for (const BrushPreset& p : brushPresets()) names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

glm::vec3 vec3Of(const json& j, const char* what) {
  if (!j.is_array() || j.size() != 3) throw UserError(std::string(what) + " must be an array of 3 numbers");
  glm::vec3 v;
  for (int i = 0; i < 3; ++i) {
    if (!j[size_t(i)].is_number()) throw UserError(std::string(what) + " must be an array of 3 numbers");
    v[i] = j[size_t(i)].get<float>();
    if (!std::isfinite(v[i])) throw UserError(std::string(what) + " must be finite");
  }
  return v;
}

float numberOf(const json& j, const char* what) {
  if (!j.is_number()) throw UserError(std::string(what) + " must be a number");
  return j.get<float>();
}

void parseCentre(const json& e, Step& s, glm::vec3& centre);

// place / scatter / erase entries.
Step parseModelStep(const json& e) {
  Step s;
  int kinds = int(e.contains("place")) + int(e.contains("scatter")) + int(e.contains("erase"));
  if (kinds != 1 || e.contains("brush")) throw UserError("needs exactly one of brush, place, scatter, erase");
  const char* key = e.contains("place") ? "place" : e.contains("scatter") ? "scatter" : "erase";
  s.kind = e.contains("place")     ? Step::Kind::Place
           : e.contains("scatter") ? Step::Kind::Scatter
                                   : Step::Kind::Erase;
  const json& m = e[key];
  if (s.kind == Step::Kind::Erase && m.is_boolean() && m.get<bool>())
    s.model.clear();
  else if (m.is_string())
    s.model = m.get<std::string>();
  else
    throw UserError(std::string(key) + " must name a model type");
  if (s.kind == Step::Kind::Place) {
    if (e.contains("at"))
      s.stroke.centre = vec3Of(e["at"], "at");
    else
      parseCentre(e, s, s.stroke.centre);
    if (e.contains("view")) {
      s.view = vec3Of(e["view"], "view");
      s.hasView = true;
      if (glm::length(s.view) < 1e-6f) throw UserError("view must not be zero");
    }
  } else {
    parseCentre(e, s, s.scatter.centre);
    s.scatter.radius = e.contains("radius") ? numberOf(e["radius"], "radius") : 8.0f;
    if (!(s.scatter.radius > 0.0f && s.scatter.radius <= 512.0f))
      throw UserError("radius must be in (0, 512]");
  }
  if (s.kind == Step::Kind::Scatter) {
    ScatterParams& p = s.scatter;
    if (e.contains("density")) p.density = numberOf(e["density"], "density");
    if (e.contains("spacing")) p.spacing = numberOf(e["spacing"], "spacing");
    auto range = [&](const char* k, float& lo, float& hi) {
      if (!e.contains(k)) return;
      const json& r = e[k];
      if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
        throw UserError(std::string(k) + " must be [min, max]");
      lo = r[0].get<float>(), hi = r[1].get<float>();
    };
    range("slope", p.slopeMinDegrees, p.slopeMaxDegrees);
    range("height", p.heightMin, p.heightMax);
    if (e.contains("materials")) {
      if (!e["materials"].is_array()) throw UserError("materials must be an array of names");
      for (const json& n : e["materials"]) {
        auto id = n.is_string() ? materialByName(n.get<std::string>()) : std::nullopt;
        if (!id) throw UserError("unknown material " + n.dump());
        p.materialMask |= 1u << (*id & 31);
      }
    }
  }
  if (e.contains("seed")) {
    if (!e["seed"].is_number_unsigned() || e["seed"].get<uint64_t>() > 0xFFFFFFFFull)
      throw UserError("seed must be a whole number from 0 to 4294967295");
    s.scatter.seed = s.stroke.seed = e["seed"].get<uint32_t>();
  }
  return s;
}

Step parseStep(const json& e) {
  Step s;
  if (!e.is_object()) throw UserError("must be an object");
  for (auto& [k, v] : e.items())
    if (k != "brush" && k != "operation" && k != "centre" && k != "center" && k != "radius" &&
        k != "strength" && k != "material" && k != "falloff" && k != "shape" && k != "normal" &&
        k != "seed" && k != "pixel" && k != "camera" && k != "undo" && k != "redo" && k != "place" &&
        k != "scatter" && k != "erase" && k != "at" && k != "view" && k != "density" && k != "spacing" &&
        k != "slope" && k != "height" && k != "materials" && k != "import_model" && k != "name")
      throw UserError("unknown key '" + k + "'");
  if (e.contains("import_model")) {
    if (e.size() != 2 || !e.contains("name")) throw UserError("import_model takes exactly a \"name\"");
    if (!e["import_model"].is_string() || !e["name"].is_string())
      throw UserError("import_model and name must be strings");
    s.kind = Step::Kind::Import;
    s.file = e["import_model"].get<std::string>();
    s.model = e["name"].get<std::string>();
    if (s.model.empty()) throw UserError("name must not be empty");
    return s;
  }
  if (e.contains("undo") || e.contains("redo")) {
    const char* key = e.contains("undo") ? "undo" : "redo";
    if (!e[key].is_number_integer() || e[key].get<int>() < 0 || e[key].get<int>() > 1000000)
      throw UserError(std::string(key) + " must be a whole number of steps");
    (e.contains("undo") ? s.undo : s.redo) = e[key].get<int>();
    s.kind = Step::Kind::History;
    return s;
  }
  if (e.contains("place") || e.contains("scatter") || e.contains("erase")) return parseModelStep(e);
  if (!e.contains("brush") || !e["brush"].is_string()) throw UserError("needs a \"brush\" name");
  auto preset = brushPreset(e["brush"].get<std::string>());
  if (!preset)
    throw UserError("unknown brush '" + e["brush"].get<std::string>() + "' (" + brushNames() + ")");
  s.stroke = *preset;
  if (e.contains("operation")) {
    if (!e["operation"].is_string()) throw UserError("operation must be a name");
    auto op = operationByName(e["operation"].get<std::string>());
    if (!op) throw UserError("unknown operation '" + e["operation"].get<std::string>() + "'");
    s.stroke.operation = *op;
  }
  if (e.contains("radius")) s.stroke.radius = numberOf(e["radius"], "radius");
  if (e.contains("strength")) s.stroke.strength = numberOf(e["strength"], "strength");
  if (e.contains("material")) {
    if (!e["material"].is_string()) throw UserError("material must be a name");
    auto m = materialByName(e["material"].get<std::string>());
    if (!m) throw UserError("unknown material '" + e["material"].get<std::string>() + "'");
    s.stroke.material = *m;
  }
  if (e.contains("falloff")) {
    auto f = e["falloff"].is_string() ? falloffByName(e["falloff"].get<std::string>()) : std::nullopt;
    if (!f) throw UserError("falloff must be one of " + joined(kFalloffNames));
    s.stroke.falloff = *f;
  }
  if (e.contains("shape")) {
    auto f = e["shape"].is_string() ? brushShapeByName(e["shape"].get<std::string>()) : std::nullopt;
    if (!f) throw UserError("shape must be one of " + joined(kBrushShapeNames));
    s.stroke.shape = *f;
  }
  if (e.contains("seed")) {
    if (!e["seed"].is_number_unsigned() || e["seed"].get<uint64_t>() > 0xFFFFFFFFull)
      throw UserError("seed must be a whole number from 0 to 4294967295");
    s.stroke.seed = e["seed"].get<uint32_t>();
  }
  if (e.contains("normal")) {
    if (e["normal"].is_string() && e["normal"] == "hit")
      s.hitNormal = true;
    else
      s.stroke.planeNormal = vec3Of(e["normal"], "normal");
  }
  parseCentre(e, s, s.stroke.centre);
  if (!s.usePixel)
    if (Status st = validateStroke(s.stroke); !st) throw UserError(st.error());
  return s;
}

void parseCentre(const json& e, Step& s, glm::vec3& centre) {
  const json* centreJson = e.contains("centre")   ? &e["centre"]
                           : e.contains("center") ? &e["center"]
                                                  : nullptr;
  if (centreJson) {
    centre = vec3Of(*centreJson, "centre");
  } else if (e.contains("pixel") && e.contains("camera")) {
    const json& p = e["pixel"];
    if (!p.is_array() || p.size() != 2 || !p[0].is_number() || !p[1].is_number())
      throw UserError("pixel must be [x, y]");
    s.pixel = {p[0].get<float>(), p[1].get<float>()};
    const json& c = e["camera"];
    if (!c.is_object() || !c.contains("eye") || !c.contains("target") || !c.contains("size"))
      throw UserError("camera needs eye, target and size");
    glm::vec3 eye = vec3Of(c["eye"], "camera eye"), target = vec3Of(c["target"], "camera target");
    if (glm::length(target - eye) < 1e-3f) throw UserError("camera eye and target must differ");
    const json& sz = c["size"];
    if (!sz.is_array() || sz.size() != 2 || !sz[0].is_number_integer() || !sz[1].is_number_integer() ||
        sz[0].get<int>() < 1 || sz[1].get<int>() < 1 || sz[0].get<int>() > 16384 || sz[1].get<int>() > 16384)
      throw UserError("camera size must be [width, height] in pixels");
    s.width = sz[0].get<int>();
    s.height = sz[1].get<int>();
    float fov = c.contains("fov") ? numberOf(c["fov"], "camera fov") : 60.0f;
    if (!(fov > 1.0f && fov < 179.0f)) throw UserError("camera fov must be between 1 and 179 degrees");
    if (!(s.pixel.x >= 0 && s.pixel.y >= 0 && s.pixel.x < float(s.width) && s.pixel.y < float(s.height)))
      throw UserError("pixel lies outside the camera image");
    s.camera = Camera::lookAt(eye, target, fov, float(s.width) / float(s.height));
    s.usePixel = true;
  } else {
    throw UserError("needs a \"centre\", or a \"pixel\" with a \"camera\"");
  }
}

// Reads and checks the whole script before the scene is touched.
std::vector<Step> readScript(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw UserError("cannot open '" + path + "'");
  std::stringstream ss;
  ss << f.rdbuf();
  std::string text = ss.str();
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::parse_error& e) {
    size_t line =
        1 + size_t(std::count(text.begin(), text.begin() + std::min(text.size(), size_t(e.byte)), '\n'));
    throw UserError(path + ": line " + std::to_string(line) + ": not valid JSON");
  } catch (const json::exception& e) {
    throw UserError(path + ": not readable JSON (a number out of range?)");
  }
  if (!doc.is_object() || !doc.contains("operations") || !doc["operations"].is_array())
    throw UserError(path + ": needs an \"operations\" array");
  if (doc.contains("version") && (!doc["version"].is_number_integer() || doc["version"].get<int>() != 1))
    throw UserError(path + ": unsupported script version (this program reads version 1)");
  std::vector<Step> steps;
  for (size_t i = 0; i < doc["operations"].size(); ++i) {
    try {
      steps.push_back(parseStep(doc["operations"][i]));
    } catch (const UserError& e) {
      throw UserError(path + ": entry " + std::to_string(i + 1) + ": " + e.what());
    } catch (const json::exception&) {
      throw UserError(path + ": entry " + std::to_string(i + 1) + ": a value has the wrong type");
    }
  }
  return steps;
}

struct Tally {
  size_t strokes = 0, imported = 0, placed = 0, erased = 0;
};

// Model imports run first and every model type named is looked up, so that a bad file or name
// stops the script before the scene changes. Returns each entry's type (empty: none or every type).
std::vector<std::optional<uint32_t>> importAndResolveTypes(SceneSession& session,
                                                           const std::string& scenePath,
                                                           const std::vector<Step>& steps, Tally& tally) {
  std::vector<std::optional<uint32_t>> types(steps.size());
  auto folder = std::filesystem::path(scenePath).parent_path();
  for (size_t i = 0; i < steps.size(); ++i) {
    const Step& s = steps[i];
    if (s.kind == Step::Kind::Import) {
      auto t = session.importModel((folder / s.file).string(), s.model);
      if (!t) throw UserError("entry " + std::to_string(i + 1) + ": " + t.error());
      ++tally.imported;
      continue;
    }
    bool usesType =
        s.kind == Step::Kind::Place || s.kind == Step::Kind::Scatter || s.kind == Step::Kind::Erase;
    if (!usesType || s.model.empty()) continue;
    types[i] = session.catalog().indexOf(s.model);
    if (!types[i])
      throw UserError("entry " + std::to_string(i + 1) + ": unknown model type '" + s.model + "'");
  }
  return types;
}

void runHistory(SceneSession& session, const Step& s) {
  for (int k = 0; k < s.undo; ++k)
    if (!session.undo()) throw UserError("nothing to undo");
  for (int k = 0; k < s.redo; ++k)
    if (!session.redo()) throw UserError("nothing to redo");
}

// A "pixel" entry aims where a click there would: the centre, the normal and the view direction.
glm::vec3 aimAtPixel(SceneSession& session, Step& s) {
  Ray ray = s.camera.rayThroughPixel(s.pixel.x, s.pixel.y, s.width, s.height);
  auto hit = session.pick(ray);
  if (!hit) throw UserError("the pixel does not hit the terrain");
  s.stroke.centre = s.scatter.centre = hit->position;
  if (s.hitNormal) s.stroke.planeNormal = hit->normal;
  if (!s.hasView) s.view = ray.direction;
  return hit->normal;
}

void runStep(SceneSession& session, Step& s, std::optional<uint32_t> type, size_t entry, Tally& tally) {
  if (s.kind == Step::Kind::Import) return;  // done before the first step
  if (s.kind == Step::Kind::History) return runHistory(session, s);
  std::optional<glm::vec3> hitNormal;
  if (s.usePixel) hitNormal = aimAtPixel(session, s);
  if (s.kind == Step::Kind::Place) {
    glm::vec3 at = s.stroke.centre;
    auto g = session.groundNear(at, 8.0f, 8.0f);
    if (!g) throw UserError("there is no ground within 8 m of the point");
    auto r = session.place({*type, g->point, hitNormal.value_or(g->normal), s.view, s.stroke.seed});
    if (!r) throw UserError(r.error());
    ++tally.placed;
  } else if (s.kind == Step::Kind::Scatter) {
    s.scatter.type = *type;
    auto r = session.scatterModels(s.scatter);
    if (!r) throw UserError(r.error());
    tally.placed += r.value();
  } else if (s.kind == Step::Kind::Erase) {
    auto r = session.erase({s.scatter.centre, s.scatter.radius, type});
    if (!r) throw UserError(r.error());
    tally.erased += r.value();
  } else {
    auto r = session.sculpt(s.stroke, "entry " + std::to_string(entry));
    if (!r) throw UserError(r.error());
    ++tally.strokes;
  }
}

}  // namespace

Runner addApplyCommand(CLI::App& app) {
  auto* cmd = app.add_subcommand(
      "apply", "Apply an edit script (JSON: brush strokes, models, undo, redo) to a scene and save it");
  struct Opts {
    std::string scene, script, out;
  };
  auto o = std::make_shared<Opts>();
  cmd->add_option("SCENE", o->scene, "Scene file (.oescene or .oevox)")->required();
  cmd->add_option("SCRIPT", o->script, "Edit script (JSON)")->required();
  cmd->add_option("--out", o->out, "Where to save (default: over SCENE)");
  return [o]() {
    std::vector<Step> steps = readScript(o->script);
    auto opened = SceneSession::open(o->scene);
    if (!opened) throw UserError(opened.error());
    SceneSession& session = *opened.value();
    Tally tally;
    auto inEntry = [&](size_t i, auto&& f) {
      try {
        f();
      } catch (const UserError& e) {
        throw UserError(o->script + ": " + (i ? "entry " + std::to_string(i) + ": " : std::string()) +
                        e.what());
      }
    };
    std::vector<std::optional<uint32_t>> types;
    inEntry(0, [&] { types = importAndResolveTypes(session, o->scene, steps, tally); });
    // A save that would be refused is refused before the first edit.
    std::string out = o->out.empty() ? o->scene : o->out;
    if (std::string why = session.whyNotSaveAs(out); !why.empty()) throw UserError(why);
    for (size_t i = 0; i < steps.size(); ++i)
      inEntry(i + 1, [&] { runStep(session, steps[i], types[i], i + 1, tally); });
    // In place, only the changed chunks are written (in one transaction); elsewhere, the whole scene.
    Status st = out == o->scene ? session.save() : session.saveAs(out);
    if (!st) throw UserError(st.error());
    std::printf(
        "applied %zu strokes, imported %zu model types, placed %zu and erased %zu models (%zu undo steps "
        "left; %zu models in the scene), wrote %s\n",
        tally.strokes, tally.imported, tally.placed, tally.erased, session.undoStack().undoCount(),
        session.instances().size(), out.c_str());
    return 0;
  };
}

}  // namespace oe::cli
