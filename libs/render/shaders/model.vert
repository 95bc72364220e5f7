#version 450
#include "frame.glsl"
#include "instance.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in uint inCard;
layout(location = 4) in vec4 instPosScale;  // ground point (offset applied), scale
layout(location = 5) in vec4 instRotation;  // quaternion xyzw
layout(location = 6) in uvec4 instExtra;    // x: seed

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) flat out vec3 outInstance;
layout(location = 4) flat out float outLayer;

void main() {
  if (!keepLeafCard(instExtra.x, inCard, pc.draw.y)) {
    // A dropped leaf card: all its vertices land on one point outside the view volume.
    gl_Position = vec4(2.0, 2.0, 2.0, 1.0);
    outWorld = vec3(0.0), outNormal = vec3(0.0, 1.0, 0.0), outUv = vec2(0.0), outInstance = vec3(0.0);
    outLayer = 0.0;
    return;
  }
  outWorld = instPosScale.xyz + rotateByQuat(instRotation, inPosition * instPosScale.w);
  outNormal = rotateByQuat(instRotation, inNormal);
  outUv = inUv;
  outInstance = instPosScale.xyz;
  outLayer = pc.draw.x;
  gl_Position = pc.viewProj * vec4(outWorld, 1.0);
}
