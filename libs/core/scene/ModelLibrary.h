#pragma once
// The models of a catalog's types, loaded once each on first use. A type whose model cannot be
// loaded keeps its error (shown to the user) and has no model; its instances are kept, not drawn.
#include <optional>
#include <string>
#include <vector>

#include "core/scene/Catalog.h"
#include "core/scene/ModelSource.h"

namespace oe {

class ModelLibrary {
 public:
  ModelLibrary(const Catalog& catalog, ModelLoadContext ctx) : catalog_(catalog), ctx_(std::move(ctx)) {}

  // nullptr if the type's model failed to load (see error()).
  const Model* model(uint32_t type);
  const std::string& error(uint32_t type);
  const Catalog& catalog() const { return catalog_; }

 private:
  struct Entry {
    bool tried = false;
    std::optional<Model> model;
    std::string error;
  };
  Entry& entry(uint32_t type);
  const Catalog& catalog_;
  ModelLoadContext ctx_;
  std::vector<Entry> entries_;
};

// Imports a user's model file (relative to ctx.folder) as a new catalog type named `name`: the
// file is read first, so a missing, corrupt or unsupported one leaves the catalog unchanged.
// Returns the new type's index.
Result<uint32_t> addUserModel(Catalog& catalog, const ModelLoadContext& ctx, const std::string& relativePath,
                              const std::string& name);

}  // namespace oe
