#include "core/scene/ModelSource.h"

#include "core/scene/sources/Sources.h"

namespace oe {

std::unique_ptr<ModelSource> makeModelSource(const ModelSourceSpec& s) {
  switch (s.kind) {
    case ModelSourceSpec::Kind::Procedural:
      return std::make_unique<ProceduralSource>(s.generator, s.seed);
    case ModelSourceSpec::Kind::File:
      return std::make_unique<FileSource>(s.path);
    case ModelSourceSpec::Kind::Composite:
      return std::make_unique<CompositeSource>(s.parts);
  }
  return nullptr;
}

Result<Model> loadModel(const ModelSourceSpec& spec, const ModelLoadContext& ctx) {
  auto src = makeModelSource(spec);
  if (!src) return Error{"unknown model source"};
  return src->load(ctx);
}

}  // namespace oe
