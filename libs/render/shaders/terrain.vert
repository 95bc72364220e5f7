#version 450
#include "frame.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in uint inMaterial;

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
// One-hot material weights (16 materials in four vec4s): interpolated across a triangle they give
// soft blends where materials meet.
layout(location = 2) out vec4 outW0;
layout(location = 3) out vec4 outW1;
layout(location = 4) out vec4 outW2;
layout(location = 5) out vec4 outW3;
layout(location = 6) out float outAmbient;  // MeshVertex::ambient, 0..1

void main() {
  outWorld = inPosition;
  outNormal = inNormal;
  vec4 w[4] = vec4[4](vec4(0.0), vec4(0.0), vec4(0.0), vec4(0.0));
  // The low byte is the material, the next its ambient occlusion (MeshVertex).
  uint m = min(inMaterial & 0xFFu, 15u);
  outAmbient = float((inMaterial >> 8u) & 0xFFu) / 255.0;
  w[m >> 2u][m & 3u] = 1.0;
  outW0 = w[0];
  outW1 = w[1];
  outW2 = w[2];
  outW3 = w[3];
  gl_Position = frame.viewProj * vec4(inPosition, 1.0);
}
