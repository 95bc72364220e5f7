#version 450
// Shades each pixel the passes drew, once: its fragment's triangle is set up again from the id
// that pass 1 stored (a visibility buffer), and the id is replaced by the colour.
#include "raster.glsl"

layout(local_size_x = 8, local_size_y = 8) in;

void main() {
  ivec2 p = ivec2(gl_GlobalInvocationID.xy);
  if (p.x >= int(rp.size.x) || p.y >= int(rp.size.y)) return;
  uint index = uint(p.y) * rp.size.x + uint(p.x);
  if (depthAt(index) == kEmptyDepth) return;
#ifdef OE_ATOMIC64
  uint id = idAt(index);
#else
  uint id = colourBuffer[index];
#endif
  if ((id >> 9u) >= rp.size.w) return;  // no id stored (cannot happen unless two depths tie oddly)
  Tri t = setupTriangle(id >> 9u, (id >> 1u) & 0xFFu);
  Edges e = setupEdges(t, int(id & 1u));
  colourBuffer[index] = packUnorm4x8(vec4(srgbEncode(clamp(shadePixel(t, e, p), 0.0, 1.0)), 1.0));
}
