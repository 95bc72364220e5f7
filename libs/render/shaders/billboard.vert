#version 450
// Camera-facing quads from one point per instance: grass tufts and flowers, and the impostors of
// distant trees. In the shadow pass they turn to face the sun instead.
#include "frame.glsl"
#include "instance.glsl"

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
  vec2 c = corners[gl_VertexIndex % 6];
  vec3 base = instPosScale.xyz;
  vec3 toViewer = hasFlag(kShadowPass) ? frame.sunDir.xyz : frame.cameraPos.xyz - base;
  vec2 flat2 = toViewer.xz;
  if (dot(flat2, flat2) < 1e-8) flat2 = vec2(0.0, 1.0);
  flat2 = normalize(flat2);
  vec3 facing = vec3(flat2.x, 0.0, flat2.y);
  vec3 right = vec3(facing.z, 0.0, -facing.x);
  vec2 size = pc.shape.yz * instPosScale.w;
  outWorld = base + right * (c.x - 0.5) * size.x + vec3(0.0, c.y * size.y, 0.0);
  outUv = vec2(c.x, 1.0 - c.y);
  // Lit as a rounded shape leaning towards the viewer: brighter towards the top.
  outNormal = normalize(facing * 0.6 + vec3(0.0, 0.8, 0.0) + right * (c.x - 0.5) * 0.8);
  outInstance = base;
  outLayer = pc.draw.x;
  outTint = 0.85 + 0.3 * float(instExtra.x & 255u) / 255.0;
  if (hasFlag(kImpostor)) {
    // The captured view nearest the direction the instance is seen from, in its own frame.
    vec3 fwd = rotateByQuat(instRotation, vec3(0.0, 0.0, 1.0));
    float seen = atan(dot(facing, vec3(fwd.z, 0.0, -fwd.x)), dot(facing, vec3(fwd.x, 0.0, fwd.z)));
    float views = pc.shape.w;
    float idx = mod(floor(seen / (6.2831853 / views) + 0.5), views);
    outLayer = pc.draw.x + idx;
    outUv.y = c.y;  // captures have the ground on row 0 (see GpuModels::captureImpostor)
  }
  gl_Position = pc.viewProj * vec4(outWorld, 1.0);
}
