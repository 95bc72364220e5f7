#include "core/scene/InstanceRotation.h"

#include <algorithm>
#include <cmath>

#include <glm/mat3x3.hpp>
#include <glm/trigonometric.hpp>

namespace oe {

glm::vec3 instanceEuler(const glm::quat& q) {
  glm::mat3 m = glm::mat3_cast(glm::normalize(q));  // m[column][row]
  auto R = [&](int row, int col) { return m[col][row]; };
  float s = std::clamp(-R(1, 2), -1.0f, 1.0f);
  float pitch = std::asin(s), yaw, roll;
  if (std::fabs(s) < 0.99999f) {
    yaw = std::atan2(R(0, 2), R(2, 2));
    roll = std::atan2(R(1, 0), R(1, 1));
  } else {  // gimbal lock: put all of the turn about y into yaw
    yaw = std::atan2(-R(2, 0), R(0, 0));
    roll = 0.0f;
  }
  return glm::degrees(glm::vec3(yaw, pitch, roll));
}

glm::quat instanceRotation(const glm::vec3& d) {
  glm::vec3 r = glm::radians(d);
  return glm::normalize(glm::angleAxis(r.x, glm::vec3(0, 1, 0)) * glm::angleAxis(r.y, glm::vec3(1, 0, 0)) *
                        glm::angleAxis(r.z, glm::vec3(0, 0, 1)));
}

}  // namespace oe
