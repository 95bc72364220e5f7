#pragma once
// The model source strategies (see ModelSource.h).
#include <string>
#include <vector>

#include "core/scene/ModelSource.h"

namespace oe {

class ProceduralSource final : public ModelSource {
 public:
  ProceduralSource(std::string generator, uint32_t seed);
  Result<Model> load(const ModelLoadContext& ctx) const override;

 private:
  std::string generator_;
  uint32_t seed_;
};

class FileSource final : public ModelSource {
 public:
  explicit FileSource(std::string path) : path_(std::move(path)) {}
  Result<Model> load(const ModelLoadContext& ctx) const override;

 private:
  std::string path_;
};

class CompositeSource final : public ModelSource {
 public:
  explicit CompositeSource(std::vector<ModelSourceSpec::Part> parts) : parts_(std::move(parts)) {}
  Result<Model> load(const ModelLoadContext& ctx) const override;

 private:
  std::vector<ModelSourceSpec::Part> parts_;
};

}  // namespace oe
