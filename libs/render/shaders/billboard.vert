#version 450
// Camera-facing quads from one point per instance: grass tufts and flowers, and the impostors of
// distant trees. In the shadow pass they turn to face the sun instead.
#include "frame.glsl"
#include "instance.glsl"
#include "billboard_shape.glsl"

layout(location = 4) in vec4 instPosScale;
layout(location = 5) in vec4 instRotation;
layout(location = 6) in uvec4 instExtra;

layout(location = 0) out vec3 outWorld;
layout(location = 1) out vec3 outNormal;
layout(location = 2) out vec2 outUv;
layout(location = 3) flat out vec3 outInstance;
layout(location = 4) flat out float outLayer;
layout(location = 5) flat out float outTint;  // per-instance brightness, so a meadow is not uniform

void main() {
  // Two triangles: corners (0,0) (1,0) (1,1) / (0,0) (1,1) (0,1).
  const vec2 corners[6] = vec2[6](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));
  vec3 base = instPosScale.xyz;
  vec3 toViewer = hasFlag(kShadowPass) ? frame.sunDir.xyz : frame.cameraPos.xyz - base;
  BillboardCorner b = billboardCorner(base, instRotation, pc.shape.yz * instPosScale.w, corners[gl_VertexIndex % 6],
                                      toViewer, pc.draw.x, hasFlag(kImpostor) ? pc.shape.w : 0.0);
  outWorld = b.world;
  outNormal = b.normal;
  outUv = b.uv;
  outInstance = base;
  outLayer = b.layer;
  outTint = billboardTint(instExtra.x);
  gl_Position = pc.viewProj * vec4(outWorld, 1.0);
}
