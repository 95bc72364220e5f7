#version 450
// Shadow-map pass of alpha-tested cards and impostors: only the alpha test.
#include "frame.glsl"
#include "instance.glsl"

layout(set = 1, binding = 0) uniform sampler2DArray modelTextures;
layout(set = 1, binding = 1) uniform sampler2DArray impostors;

layout(location = 2) in vec2 inUv;
layout(location = 4) flat in float inLayer;

void main() {
  float a = hasFlag(kImpostor) ? texture(impostors, vec3(inUv, inLayer)).a : texture(modelTextures, vec3(inUv, inLayer)).a;
  if (a < 0.5) discard;
}
