#include "core/scene/ModelType.h"

#include <algorithm>
#include <cmath>

#include "core/scene/ScenePaths.h"
#include "core/scene/kit/NatureKit.h"

namespace oe {
namespace {

Status validateSource(const ModelSourceSpec& s, int depth) {
  using K = ModelSourceSpec::Kind;
  if (depth > 4) return Error{"composite models nest too deep (at most 4 levels)"};
  switch (s.kind) {
    case K::Procedural: {
      const auto& names = natureKitGenerators();
      if (std::find(names.begin(), names.end(), s.generator) == names.end())
        return Error{"unknown procedural generator '" + s.generator + "'"};
      return {};
    }
    case K::File:
      return checkRelativeModelPath(s.path);
    case K::Composite:
      if (s.parts.empty() || s.parts.size() > 64) return Error{"a composite needs 1 to 64 parts"};
      for (const auto& p : s.parts) {
        if (!std::isfinite(p.offset.x) || !std::isfinite(p.offset.y) || !std::isfinite(p.offset.z) ||
            std::fabs(p.offset.x) > 1000 || std::fabs(p.offset.y) > 1000 || std::fabs(p.offset.z) > 1000)
          return Error{"a composite part's offset must be finite and within 1000 m"};
        if (!(p.scale > 0.0f && p.scale <= 100.0f))
          return Error{"a composite part's scale must be in (0, 100]"};
        if (!std::isfinite(p.yawDegrees)) return Error{"a composite part's yaw must be finite"};
        if (Status st = validateSource(p.source, depth + 1); !st) return st;
      }
      return {};
  }
  return Error{"unknown model source"};
}

bool inRange(float v, float lo, float hi) {
  return v >= lo && v <= hi;
}  // false for NaN

}  // namespace

bool isValidTypeName(const std::string& n) {
  if (n.empty() || n.size() > 64) return false;
  for (char c : n)
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == ' ')) return false;
  return true;
}

Status validateModelType(const ModelType& t) {
  auto bad = [&](const std::string& what) { return Status(Error{"model type '" + t.name + "': " + what}); };
  if (!isValidTypeName(t.name))
    return Error{"model type name '" + t.name + "' must be 1-64 characters of a-z 0-9 _ - space"};
  if (!inRange(t.baseScale, 1e-3f, 1000.0f)) return bad("scale must be in [0.001, 1000]");
  if (!inRange(t.scaleMin, 0.01f, 100.0f) || !inRange(t.scaleMax, t.scaleMin, 100.0f))
    return bad("scaleRange must be two numbers with 0.01 <= min <= max <= 100");
  if (!inRange(t.tiltDegrees, 0.0f, 90.0f)) return bad("tiltDegrees must be in [0, 90]");
  if (!inRange(t.groundOffset, -100.0f, 100.0f)) return bad("groundOffset must be in [-100, 100]");
  if (!inRange(t.footprintRadius, 0.0f, 100.0f)) return bad("footprint must be in [0, 100]");
  if (!inRange(t.leafCutoff, 0.0f, 1.0f)) return bad("leafCutoff must be in [0, 1]");
  if (!inRange(t.slopeMaxDegrees, 0.0f, 90.0f)) return bad("slopeMaxDegrees must be in [0, 90]");
  if (!inRange(t.spacing, 0.05f, 1000.0f)) return bad("spacing must be in [0.05, 1000]");
  if (!inRange(t.density, 0.0f, 100.0f)) return bad("density must be in [0, 100] per square metre");
  if (Status s = validateSource(t.source, 0); !s) return bad(s.error());
  return {};
}

}  // namespace oe
