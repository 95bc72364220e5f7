// Per-instance data and per-draw constants of the model, billboard and impostor passes.
// Mirrors GpuInstance and ModelPush in render/GpuModels.h.
layout(push_constant) uniform ModelPush {
  mat4 viewProj;  // the camera's, the sun's (shadow map) or a capture view's (impostors)
  vec4 draw;      // x: texture layer, y: leaf cut-off ratio, z: fade start, w: fade end (metres; w <= z: none)
  vec4 shape;     // x: flags (1 cutout, 2 unlit capture, 4 shadow pass, 8 fade out beyond the band,
                  //    16 impostor, 32 fade in over yz), yz: billboard width and height (meshes with
                  //    flag 32: the fade-in band in metres), w: impostor views
} pc;


bool hasFlag(uint f) { return (uint(pc.shape.x) & f) != 0u; }

#include "instance_math.glsl"

// A mesh level that fills in over its fade-in band (0 before it, 1 beyond).
float fadeInAmount(vec3 instancePos) {
  return clamp((distance(instancePos, frame.cameraPos.xyz) - pc.shape.y) / max(pc.shape.z - pc.shape.y, 1e-3), 0.0, 1.0);
}

// 0 before the fade band, 1 beyond it.
float fadeAmount(vec3 instancePos) {
  if (pc.draw.w <= pc.draw.z) return 0.0;
  return clamp((distance(instancePos, frame.cameraPos.xyz) - pc.draw.z) / (pc.draw.w - pc.draw.z), 0.0, 1.0);
}
