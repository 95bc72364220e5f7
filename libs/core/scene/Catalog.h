#pragma once
// The model types a scene can place: the built-in nature kit plus users' own types, read from and
// written to JSON (docs/formats/catalog.md). Types are appended, never reordered, so instance
// type indices stay valid while a scene is open.
#include <optional>
#include <string>
#include <vector>

#include "core/scene/ModelType.h"

namespace oe {

class Catalog {
 public:
  // The built-in nature kit (BuiltinCatalog.cpp holds its JSON).
  static Catalog builtIn();
  static const char* builtInJson();

  const std::vector<ModelType>& types() const { return types_; }
  size_t size() const { return types_.size(); }
  const ModelType& operator[](size_t i) const { return types_[i]; }
  std::optional<uint32_t> indexOf(const std::string& name) const;
  const ModelType* find(const std::string& name) const;

  // Adds a type after validating it; a name already present is refused.
  Status add(ModelType type);
  // Adds every type of a catalog JSON document; on any error adds none and says which entry.
  Status addJson(const std::string& json);

  // The whole catalog, or only the types not in the built-in kit, as a JSON document.
  std::string toJson(bool userTypesOnly = false) const;

 private:
  std::vector<ModelType> types_;
};

// Parses a catalog document into types (validated, names unique within it).
Result<std::vector<ModelType>> parseCatalogJson(const std::string& json);

}  // namespace oe
