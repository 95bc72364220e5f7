#include "core/scene/Placement.h"

#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>

#include "core/scene/GroundProbe.h"
#include "core/util/Random.h"

namespace oe {
namespace {

constexpr float kDegrees = 0.017453292519943295f;

bool finite(glm::vec3 v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// The rotation taking +y to `up` by the shortest arc.
glm::quat alignUp(glm::vec3 up) {
  glm::vec3 y(0, 1, 0);
  up = glm::normalize(up);
  float d = glm::dot(y, up);
  if (d > 0.99999f) return glm::quat(1, 0, 0, 0);
  if (d < -0.99999f) return glm::angleAxis(3.14159265f, glm::vec3(1, 0, 0));
  return glm::angleAxis(std::acos(d), glm::normalize(glm::cross(y, up)));
}

Status checkType(const SceneRefs& s, uint32_t type) {
  if (type >= s.catalog.size()) return Error{"no model type with index " + std::to_string(type)};
  return {};
}

Status checkBrush(glm::vec3 centre, float radius) {
  if (!finite(centre)) return Error{"the brush centre must be finite"};
  if (!(radius > 0.0f && radius <= kMaxScatterRadius)) return Error{"the brush radius must be in (0, 512]"};
  return {};
}

}  // namespace

Instance makeInstance(const ModelType& t, uint32_t typeIndex, glm::vec3 point, glm::vec3 normal,
                      glm::vec3 view, uint32_t seed) {
  Random rng(uint64_t(seed) * 0x9E3779B97F4A7C15ull + typeIndex);
  Instance inst;
  inst.type = typeIndex;
  inst.position = point;
  inst.seed = rng.next32();
  float yaw = rng.uniform(0.0f, 6.2831853f);
  glm::vec2 v(view.x, view.z);
  if (t.facing == Facing::AwayFromViewer && glm::length(v) > 1e-6f)
    yaw = std::atan2(v.x, v.y);  // +z along the view
  float tiltAngle = rng.uniform(0.0f, t.tiltDegrees) * kDegrees, tiltDir = rng.uniform(0.0f, 6.2831853f);
  inst.scale = t.baseScale * rng.uniform(t.scaleMin, t.scaleMax);
  glm::vec3 n = finite(normal) && glm::length(normal) > 1e-6f ? glm::normalize(normal) : glm::vec3(0, 1, 0);
  glm::quat base = t.alignToNormal ? alignUp(n) : glm::quat(1, 0, 0, 0);
  glm::quat tilt = glm::angleAxis(tiltAngle, glm::vec3(std::cos(tiltDir), 0.0f, std::sin(tiltDir)));
  inst.rotation = glm::normalize(base * tilt * glm::angleAxis(yaw, glm::vec3(0, 1, 0)));
  return inst;
}

Result<uint32_t> placeModel(SceneRefs s, const PlaceParams& p) {
  if (Status st = checkType(s, p.type); !st) return Error{st.error()};
  if (!finite(p.point) || !finite(p.normal) || !finite(p.viewDirection))
    return Error{"place: the point, normal and view must be finite"};
  if (!s.world.bounds().contains(
          {int(std::floor(p.point.x)), int(std::floor(p.point.y)), int(std::floor(p.point.z))}))
    return Error{"place: the point is outside the world"};
  Instance inst = makeInstance(s.catalog[p.type], p.type, p.point, p.normal, p.viewDirection, p.seed);
  inst.id = s.instances.add(inst);
  InstanceDelta d;
  d.added.push_back(inst);
  s.undo.recordInstances("place " + s.catalog[p.type].name, std::move(d));
  return inst.id;
}

Result<size_t> scatter(SceneRefs s, const ScatterParams& p) {
  if (Status st = checkType(s, p.type); !st) return Error{st.error()};
  if (Status st = checkBrush(p.centre, p.radius); !st) return Error{"scatter: " + st.error()};
  const ModelType& t = s.catalog[p.type];
  float density = p.density < 0.0f ? t.density : p.density;
  float spacing = p.spacing < 0.0f ? t.spacing : p.spacing;
  float slopeMax = p.slopeMaxDegrees < 0.0f ? t.slopeMaxDegrees : p.slopeMaxDegrees;
  if (!(density >= 0.0f && density <= 100.0f))
    return Error{"scatter: density must be in [0, 100] per square metre"};
  if (!(spacing >= 0.0f && spacing <= 1000.0f)) return Error{"scatter: spacing must be in [0, 1000] metres"};
  if (!(p.slopeMinDegrees >= 0.0f && slopeMax <= 90.0f && p.slopeMinDegrees <= slopeMax))
    return Error{"scatter: the slope range must lie in [0, 90] degrees, min <= max"};
  if (!(p.heightMin <= p.heightMax)) return Error{"scatter: the height range must have min <= max"};
  double wanted = double(density) * 3.14159265 * double(p.radius) * double(p.radius);
  if (wanted > double(kMaxScatterPerStroke))
    return Error{"scatter: " + std::to_string(size_t(wanted)) +
                 " instances in one stroke is more than 1,000,000"};
  size_t target = size_t(std::lround(wanted));
  float maxFootprint = 0.0f;
  for (const ModelType& other : s.catalog.types())
    maxFootprint = std::max(maxFootprint, other.footprintRadius);
  float cosMin = std::cos(slopeMax * kDegrees), cosMax = std::cos(p.slopeMinDegrees * kDegrees);

  Random rng((uint64_t(p.seed) << 32) ^ (uint64_t(p.type) * 0xD1B54A32D192ED03ull) ^ 0x5CA77E5ull);
  InstanceDelta d;
  size_t attempts = target * 30;
  for (size_t a = 0; a < attempts && d.added.size() < target; ++a) {
    // Uniform in the disc.
    float r = p.radius * std::sqrt(rng.uniform()), phi = rng.uniform(0.0f, 6.2831853f);
    float x = p.centre.x + r * std::cos(phi), z = p.centre.z + r * std::sin(phi);
    uint32_t instanceSeed = rng.next32();
    auto hit = probeGround(s.world, x, z, p.centre.y, p.centre.y - p.radius, p.centre.y + p.radius);
    if (!hit) continue;
    float up = hit->normal.y;
    if (up < cosMin - 1e-6f || up > cosMax + 1e-6f) continue;
    if (hit->point.y < p.heightMin || hit->point.y > p.heightMax) continue;
    if (p.materialMask && !(p.materialMask & (1u << (hit->material & 31)))) continue;
    glm::vec3 q = hit->point;
    if (spacing > 0.0f && s.instances.anyNear(q, spacing, [&](const Instance& o) {
          return o.type == p.type && std::fabs(o.position.y - q.y) < spacing + 4.0f;
        }))
      continue;
    if (t.footprintRadius > 0.0f &&
        s.instances.anyNear(q, t.footprintRadius + maxFootprint, [&](const Instance& o) {
          float need = t.footprintRadius + s.catalog[o.type].footprintRadius;
          glm::vec2 dxz(o.position.x - q.x, o.position.z - q.z);
          return s.catalog[o.type].footprintRadius > 0.0f && glm::length(dxz) < need &&
                 std::fabs(o.position.y - q.y) < need + 4.0f;
        }))
      continue;
    Instance inst = makeInstance(t, p.type, q, hit->normal, {0, 0, -1}, instanceSeed);
    inst.id = s.instances.add(inst);
    d.added.push_back(inst);
  }
  size_t n = d.added.size();
  if (n) s.undo.recordInstances("scatter " + t.name, std::move(d));
  return n;
}

Result<size_t> eraseInstances(SceneRefs s, const EraseParams& p) {
  if (Status st = checkBrush(p.centre, p.radius); !st) return Error{"erase: " + st.error()};
  if (p.type) {
    if (Status st = checkType(s, *p.type); !st) return Error{st.error()};
  }
  InstanceDelta d;
  s.instances.forEachNear(p.centre, p.radius, p.radius, [&](const Instance& i) {
    if ((!p.type || i.type == *p.type) && glm::length(i.position - p.centre) <= p.radius)
      d.removed.push_back(i);
  });
  for (const Instance& i : d.removed) s.instances.remove(i.id);
  size_t n = d.removed.size();
  if (n) s.undo.recordInstances(p.type ? "erase " + s.catalog[*p.type].name : "erase", std::move(d));
  return n;
}

}  // namespace oe
