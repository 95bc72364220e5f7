#include "core/scene/Catalog.h"

#include <cmath>
#include <set>

#include <nlohmann/json.hpp>

namespace oe {

using nlohmann::json;

namespace {

struct BadField {
  std::string message;
};

float num(const json& o, const char* key, float fallback) {
  if (!o.contains(key)) return fallback;
  const json& v = o[key];
  if (!v.is_number()) throw BadField{std::string(key) + " must be a number"};
  double d = v.get<double>();
  if (!std::isfinite(d) || std::fabs(d) > 1e9) throw BadField{std::string(key) + " must be a finite number"};
  return float(d);
}

bool boolean(const json& o, const char* key, bool fallback) {
  if (!o.contains(key)) return fallback;
  if (!o[key].is_boolean()) throw BadField{std::string(key) + " must be true or false"};
  return o[key].get<bool>();
}

std::string str(const json& o, const char* key, const std::string& fallback) {
  if (!o.contains(key)) return fallback;
  if (!o[key].is_string()) throw BadField{std::string(key) + " must be a string"};
  return o[key].get<std::string>();
}

ModelSourceSpec parseSource(const json& s, int depth) {
  if (depth > 4) throw BadField{"composite models nest too deep (at most 4 levels)"};
  if (!s.is_object()) throw BadField{"source must be an object"};
  ModelSourceSpec out;
  int kinds = int(s.contains("procedural")) + int(s.contains("file")) + int(s.contains("composite"));
  if (kinds != 1) throw BadField{"source must have exactly one of procedural, file, composite"};
  if (s.contains("procedural")) {
    out.kind = ModelSourceSpec::Kind::Procedural;
    out.generator = str(s, "procedural", "");
    float seed = num(s, "seed", 1.0f);
    if (!(seed >= 0.0f && seed <= 4294967295.0f) || seed != std::floor(seed))
      throw BadField{"seed must be a whole number in [0, 2^32)"};
    out.seed = s.contains("seed") ? s["seed"].get<uint32_t>() : 1u;
  } else if (s.contains("file")) {
    out.kind = ModelSourceSpec::Kind::File;
    out.path = str(s, "file", "");
  } else {
    out.kind = ModelSourceSpec::Kind::Composite;
    const json& parts = s["composite"];
    if (!parts.is_array()) throw BadField{"composite must be an array of parts"};
    for (const json& p : parts) {
      if (!p.is_object() || !p.contains("source")) throw BadField{"a composite part needs a source"};
      ModelSourceSpec::Part part;
      part.source = parseSource(p["source"], depth + 1);
      if (p.contains("offset")) {
        const json& o = p["offset"];
        if (!o.is_array() || o.size() != 3 || !o[0].is_number() || !o[1].is_number() || !o[2].is_number())
          throw BadField{"offset must be [x, y, z]"};
        part.offset = {o[0].get<float>(), o[1].get<float>(), o[2].get<float>()};
      }
      part.scale = num(p, "scale", 1.0f);
      part.yawDegrees = num(p, "yawDegrees", 0.0f);
      out.parts.push_back(std::move(part));
    }
  }
  return out;
}

json sourceJson(const ModelSourceSpec& s) {
  switch (s.kind) {
    case ModelSourceSpec::Kind::Procedural:
      return {{"procedural", s.generator}, {"seed", s.seed}};
    case ModelSourceSpec::Kind::File:
      return {{"file", s.path}};
    case ModelSourceSpec::Kind::Composite: {
      json parts = json::array();
      for (const auto& p : s.parts)
        parts.push_back({{"source", sourceJson(p.source)},
                         {"offset", {p.offset.x, p.offset.y, p.offset.z}},
                         {"scale", p.scale},
                         {"yawDegrees", p.yawDegrees}});
      return {{"composite", parts}};
    }
  }
  return {};
}

ModelType parseType(const json& t) {
  if (!t.is_object()) throw BadField{"must be an object"};
  static const std::set<std::string> known = {
      "name",        "category", "source",          "scale",        "scaleRange",
      "tiltDegrees", "facing",   "alignToNormal",   "groundOffset", "footprint",
      "leafCutoff",  "impostor", "slopeMaxDegrees", "spacing",      "density"};
  for (auto& [k, v] : t.items())
    if (!known.count(k)) throw BadField{"unknown field '" + k + "'"};
  ModelType m;
  m.name = str(t, "name", "");
  m.category = str(t, "category", m.category);
  if (!t.contains("source")) throw BadField{"source is missing"};
  m.source = parseSource(t["source"], 0);
  m.baseScale = num(t, "scale", m.baseScale);
  if (t.contains("scaleRange")) {
    const json& r = t["scaleRange"];
    if (!r.is_array() || r.size() != 2 || !r[0].is_number() || !r[1].is_number())
      throw BadField{"scaleRange must be [min, max]"};
    m.scaleMin = r[0].get<float>(), m.scaleMax = r[1].get<float>();
  }
  m.tiltDegrees = num(t, "tiltDegrees", m.tiltDegrees);
  std::string facing = str(t, "facing", "random");
  if (facing == "random")
    m.facing = Facing::Random;
  else if (facing == "away-from-viewer")
    m.facing = Facing::AwayFromViewer;
  else
    throw BadField{"facing must be \"random\" or \"away-from-viewer\""};
  m.alignToNormal = boolean(t, "alignToNormal", m.alignToNormal);
  m.groundOffset = num(t, "groundOffset", m.groundOffset);
  m.footprintRadius = num(t, "footprint", m.footprintRadius);
  m.leafCutoff = num(t, "leafCutoff", m.leafCutoff);
  m.impostor = boolean(t, "impostor", m.impostor);
  m.slopeMaxDegrees = num(t, "slopeMaxDegrees", m.slopeMaxDegrees);
  m.spacing = num(t, "spacing", m.spacing);
  m.density = num(t, "density", m.density);
  return m;
}

json typeJson(const ModelType& m) {
  return {{"name", m.name},
          {"category", m.category},
          {"source", sourceJson(m.source)},
          {"scale", m.baseScale},
          {"scaleRange", {m.scaleMin, m.scaleMax}},
          {"tiltDegrees", m.tiltDegrees},
          {"facing", m.facing == Facing::Random ? "random" : "away-from-viewer"},
          {"alignToNormal", m.alignToNormal},
          {"groundOffset", m.groundOffset},
          {"footprint", m.footprintRadius},
          {"leafCutoff", m.leafCutoff},
          {"impostor", m.impostor},
          {"slopeMaxDegrees", m.slopeMaxDegrees},
          {"spacing", m.spacing},
          {"density", m.density}};
}

}  // namespace

Result<std::vector<ModelType>> parseCatalogJson(const std::string& text) {
  json doc = json::parse(text, nullptr, false);
  if (doc.is_discarded()) return Error{"the catalog is not valid JSON"};
  if (!doc.is_object() || !doc.contains("types") || !doc["types"].is_array())
    return Error{"a catalog must be an object with a \"types\" array"};
  if (doc.contains("version") && (!doc["version"].is_number_integer() || doc["version"].get<int64_t>() != 1))
    return Error{"catalog version " + doc["version"].dump() +
                 " is not supported (this build reads version 1)"};
  std::vector<ModelType> out;
  std::set<std::string> names;
  size_t i = 0;
  for (const json& t : doc["types"]) {
    std::string where = "catalog type " + std::to_string(i++);
    try {
      ModelType m = parseType(t);
      if (Status s = validateModelType(m); !s) return Error{where + ": " + s.error()};
      if (!names.insert(m.name).second) return Error{where + ": the name '" + m.name + "' is used twice"};
      out.push_back(std::move(m));
    } catch (const BadField& e) {
      return Error{where + ": " + e.message};
    } catch (const json::exception& e) {
      return Error{where + ": " + e.what()};
    }
  }
  return out;
}

Catalog Catalog::builtIn() {
  Catalog c;
  auto types = parseCatalogJson(builtInJson());
  if (types) c.types_ = std::move(types.value());
  return c;
}

std::optional<uint32_t> Catalog::indexOf(const std::string& name) const {
  for (size_t i = 0; i < types_.size(); ++i)
    if (types_[i].name == name) return uint32_t(i);
  return std::nullopt;
}

const ModelType* Catalog::find(const std::string& name) const {
  auto i = indexOf(name);
  return i ? &types_[*i] : nullptr;
}

Status Catalog::add(ModelType t) {
  if (Status s = validateModelType(t); !s) return s;
  if (indexOf(t.name)) return Error{"a model type named '" + t.name + "' already exists"};
  types_.push_back(std::move(t));
  return {};
}

Status Catalog::addJson(const std::string& text) {
  auto parsed = parseCatalogJson(text);
  if (!parsed) return Error{parsed.error()};
  for (const ModelType& t : parsed.value())
    if (indexOf(t.name)) return Error{"a model type named '" + t.name + "' already exists"};
  for (ModelType& t : parsed.value()) types_.push_back(std::move(t));
  return {};
}

std::string Catalog::toJson(bool userOnly) const {
  Catalog kit = userOnly ? builtIn() : Catalog();
  json types = json::array();
  for (const ModelType& t : types_)
    if (!userOnly || !kit.indexOf(t.name)) types.push_back(typeJson(t));
  return json{{"version", 1}, {"types", types}}.dump(2);
}

}  // namespace oe
