#pragma once
// Math for the nature kit that gives the same bits on every platform: sine and cosine from a fixed
// polynomial (libm's differ in the last bit between implementations), rotations built on them,
// and small shaping helpers. Only +, -, *, /, sqrt and floor, which IEEE 754 rounds exactly.
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

namespace oe::kit {

constexpr float kPi = 3.14159265358979323846f;
constexpr float kTwoPi = 6.28318530717958647692f;

inline double sinD(double x) {
  constexpr double pi = 3.14159265358979323846, twoPi = 6.28318530717958647692;
  double r = x - std::floor(x * (1.0 / twoPi) + 0.5) * twoPi;  // [-pi, pi]
  if (r > 0.5 * pi) r = pi - r;
  if (r < -0.5 * pi) r = -pi - r;  // [-pi/2, pi/2]: Taylor to r^15 is within 1e-9
  double r2 = r * r;
  return r * (1.0 + r2 * (-1.0 / 6 +
                          r2 * (1.0 / 120 +
                                r2 * (-1.0 / 5040 +
                                      r2 * (1.0 / 362880 + r2 * (-1.0 / 39916800 +
                                                                 r2 * (1.0 / 6227020800.0 +
                                                                       r2 * (-1.0 / 1307674368000.0))))))));
}
inline float ksin(float x) {
  return float(sinD(double(x)));
}
inline float kcos(float x) {
  return float(sinD(double(x) + 1.57079632679489661923));
}

inline float clamp01(float x) {
  return x < 0.0f ? 0.0f : (x > 1.0f ? 1.0f : x);
}
inline float smooth01(float x) {
  x = clamp01(x);
  return x * x * (3.0f - 2.0f * x);
}
inline float lerpf(float a, float b, float t) {
  return a + (b - a) * t;
}

// Rodrigues' rotation of v about the unit axis.
inline glm::vec3 rotateAround(glm::vec3 v, glm::vec3 axis, float angle) {
  float c = kcos(angle), s = ksin(angle);
  return v * c + glm::cross(axis, v) * s + axis * (glm::dot(axis, v) * (1.0f - c));
}

// A unit vector perpendicular to the unit vector v.
inline glm::vec3 anyPerpendicular(glm::vec3 v) {
  glm::vec3 a = std::fabs(v.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(1, 0, 0);
  return glm::normalize(glm::cross(a, v));
}

// Direction from azimuth (about +y, 0 = +x) and elevation above the horizontal plane.
inline glm::vec3 direction(float azimuth, float elevation) {
  float ce = kcos(elevation);
  return {ce * kcos(azimuth), ksin(elevation), ce * ksin(azimuth)};
}

}  // namespace oe::kit
