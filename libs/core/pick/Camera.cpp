#include "core/pick/Camera.h"

#include <algorithm>
#include <cmath>

#include <glm/ext/matrix_clip_space.hpp>
#include <glm/ext/matrix_transform.hpp>
#include <glm/geometric.hpp>
#include <glm/matrix.hpp>

namespace oe {

Camera Camera::lookAt(glm::vec3 eye, glm::vec3 target, float fov, float aspect) {
  Camera c;
  c.position = eye;
  glm::vec3 d = glm::normalize(target - eye);
  c.pitch = std::asin(std::clamp(d.y, -1.0f, 1.0f));
  c.pitch = std::clamp(c.pitch, glm::radians(-89.0f), glm::radians(89.0f));
  c.yaw = std::atan2(-d.x, -d.z);
  c.fovYDegrees = fov;
  c.aspect = aspect;
  return c;
}

Camera::Framing Camera::overviewFraming(const Box& world) {
  glm::vec3 lo(world.min), hi(world.max), size = hi - lo, c = 0.5f * (lo + hi);
  return {{c.x - 0.42f * size.x, lo.y + 0.95f * size.y, c.z + 0.62f * size.z},
          {c.x + 0.05f * size.x, lo.y + 0.22f * size.y, c.z - 0.05f * size.z}};
}

Camera Camera::overview(const Box& world, float fov, float aspect) {
  Framing f = overviewFraming(world);
  return lookAt(f.eye, f.target, fov, aspect);
}

glm::vec3 Camera::forward() const {
  return {-std::sin(yaw) * std::cos(pitch), std::sin(pitch), -std::cos(yaw) * std::cos(pitch)};
}
glm::vec3 Camera::right() const {
  return {std::cos(yaw), 0.0f, -std::sin(yaw)};
}
glm::vec3 Camera::up() const {
  return glm::cross(right(), forward());
}

glm::mat4 Camera::view() const {
  return glm::lookAtRH(position, position + forward(), up());
}

glm::mat4 Camera::projection() const {
  glm::mat4 p = glm::perspectiveRH_ZO(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
  p[1][1] *= -1.0f;  // Vulkan: +y in clip space points down the image
  return p;
}

Ray Camera::rayThroughPixel(float px, float py, int width, int height) const {
  float ndcX = 2.0f * (px + 0.5f) / float(width) - 1.0f;
  float ndcY = 2.0f * (py + 0.5f) / float(height) - 1.0f;  // row 0 at ndc y = -1 (top)
  float tanHalf = std::tan(glm::radians(fovYDegrees) * 0.5f);
  glm::vec3 dir = forward() + right() * (ndcX * tanHalf * aspect) - up() * (ndcY * tanHalf);
  return {position, glm::normalize(dir)};
}

}  // namespace oe
