#pragma once
// Instance rotations as files and exporters write them: yaw, pitch, roll in degrees with
// R = Ry(yaw) * Rx(pitch) * Rz(roll). Round trips to the same rotation, gimbal lock included.
#include <glm/gtc/quaternion.hpp>
#include <glm/vec3.hpp>

namespace oe {

glm::vec3 instanceEuler(const glm::quat& q);           // (yaw, pitch, roll) degrees
glm::quat instanceRotation(const glm::vec3& degrees);  // from (yaw, pitch, roll)

}  // namespace oe
