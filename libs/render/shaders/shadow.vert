#version 450
#include "frame.glsl"

layout(location = 0) in vec3 inPosition;

void main() { gl_Position = frame.lightViewProj * vec4(inPosition, 1.0); }
