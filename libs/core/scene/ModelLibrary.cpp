#include "core/scene/ModelLibrary.h"

namespace oe {

ModelLibrary::Entry& ModelLibrary::entry(uint32_t type) {
  if (entries_.size() < catalog_.size()) entries_.resize(catalog_.size());
  Entry& e = entries_[type];
  if (!e.tried && type < catalog_.size()) {
    e.tried = true;
    Result<Model> m = loadModel(catalog_[type].source, ctx_);
    if (m)
      e.model = std::move(m.value());
    else
      e.error = catalog_[type].name + ": " + m.error();
  }
  return e;
}

const Model* ModelLibrary::model(uint32_t type) {
  if (type >= catalog_.size()) return nullptr;
  Entry& e = entry(type);
  return e.model ? &*e.model : nullptr;
}

Result<uint32_t> addUserModel(Catalog& catalog, const ModelLoadContext& ctx, const std::string& rel,
                              const std::string& name) {
  ModelType t;
  t.name = name;
  t.category = "user";
  t.source.kind = ModelSourceSpec::Kind::File;
  t.source.path = rel;
  t.scaleMin = t.scaleMax = 1.0f;
  if (Status s = validateModelType(t); !s) return Error{s.error()};
  if (catalog.find(name)) return Error{"a model type named '" + name + "' already exists"};
  Result<Model> m = loadModel(t.source, ctx);
  if (!m) return Error{m.error()};
  if (Status s = catalog.add(std::move(t)); !s) return Error{s.error()};
  return uint32_t(catalog.size() - 1);
}

const std::string& ModelLibrary::error(uint32_t type) {
  static const std::string unknown = "no such model type";
  if (type >= catalog_.size()) return unknown;
  return entry(type).error;
}

}  // namespace oe
