#version 450
// Depth-only pass for the sun's shadow map and the top-down sky occlusion map.
layout(push_constant) uniform Push { mat4 viewProj; } push;

layout(location = 0) in vec3 inPosition;

void main() { gl_Position = push.viewProj * vec4(inPosition, 1.0); }
