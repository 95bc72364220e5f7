#version 450
#include "frame.glsl"

layout(location = 0) in vec2 inNdc;
layout(location = 0) out vec4 outColor;

void main() { outColor = vec4(skyPixel(inNdc), 1.0); }
