// A model from the built-in nature kit.
#include "core/scene/kit/NatureKit.h"
#include "core/scene/sources/Sources.h"

namespace oe {

ProceduralSource::ProceduralSource(std::string generator, uint32_t seed)
    : generator_(std::move(generator)), seed_(seed) {}

Result<Model> ProceduralSource::load(const ModelLoadContext&) const {
  std::optional<Model> m = buildNatureModel(generator_, seed_);
  if (!m) return Error{"unknown procedural generator '" + generator_ + "'"};
  return std::move(*m);
}

}  // namespace oe
