#version 450
#include "frame.glsl"

layout(location = 0) in vec2 inNdc;
layout(location = 0) out vec4 outColor;

void main() {
  vec4 farPoint = frame.invViewProj * vec4(inNdc, 1.0, 1.0);
  vec3 dir = normalize(farPoint.xyz / farPoint.w - frame.cameraPos.xyz);
  vec3 c = skyColor(dir);
  float s = dot(dir, frame.sunDir.xyz);
  c += frame.sunColor.rgb * 6.0 * smoothstep(0.9994, 0.9997, s);  // the sun disc
  outColor = vec4(tonemapAces(c), 1.0);
}
