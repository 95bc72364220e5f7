#include "core/pick/RayShapes.h"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>

namespace oe {

std::optional<float> intersectSphere(const Ray& r, glm::vec3 c, float radius) {
  glm::vec3 oc = r.origin - c;
  float b = glm::dot(oc, r.direction);
  float q = glm::dot(oc, oc) - radius * radius;
  float disc = b * b - q;
  if (disc < 0.0f) return std::nullopt;
  float s = std::sqrt(disc);
  float t0 = -b - s, t1 = -b + s;
  if (t1 < 0.0f) return std::nullopt;
  return t0 >= 0.0f ? t0 : 0.0f;  // inside the sphere: hit at the origin
}

std::optional<float> intersectBox(const Ray& r, glm::vec3 lo, glm::vec3 hi) {
  float tmin = 0.0f, tmax = INFINITY;
  for (int i = 0; i < 3; ++i) {
    if (std::fabs(r.direction[i]) < 1e-12f) {
      if (r.origin[i] < lo[i] || r.origin[i] > hi[i]) return std::nullopt;
      continue;
    }
    float inv = 1.0f / r.direction[i];
    float t0 = (lo[i] - r.origin[i]) * inv, t1 = (hi[i] - r.origin[i]) * inv;
    if (t0 > t1) std::swap(t0, t1);
    tmin = std::max(tmin, t0);
    tmax = std::min(tmax, t1);
    if (tmin > tmax) return std::nullopt;
  }
  return tmin;
}

std::optional<float> intersectTriangle(const Ray& r, glm::vec3 a, glm::vec3 b, glm::vec3 c) {
  // Moller-Trumbore.
  glm::vec3 e1 = b - a, e2 = c - a;
  glm::vec3 p = glm::cross(r.direction, e2);
  float det = glm::dot(e1, p);
  if (std::fabs(det) < 1e-12f) return std::nullopt;
  float inv = 1.0f / det;
  glm::vec3 s = r.origin - a;
  float u = glm::dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f) return std::nullopt;
  glm::vec3 q = glm::cross(s, e1);
  float v = glm::dot(r.direction, q) * inv;
  if (v < 0.0f || u + v > 1.0f) return std::nullopt;
  float t = glm::dot(e2, q) * inv;
  if (t <= 0.0f) return std::nullopt;
  return t;
}

}  // namespace oe
