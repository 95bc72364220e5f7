#version 450
// The tiles listed by raster.comp: a workgroup per 32x32 tile, four pixels a thread. A fixed number
// of workgroups walks the list (its length is only known on the GPU).
#include "raster.glsl"

layout(local_size_x = 16, local_size_y = 16) in;

void main() {
  uint n = min(bigCount, bigCapacity);
  for (uint i = gl_WorkGroupID.x; i < n; i += gl_NumWorkGroups.x) {
    uvec4 r = bigTiles[i];
    Tri t = setupTriangle(r.x, r.y & 0xFFFFu);
    Edges e = setupEdges(t, int(r.y >> 16u));
    for (int k = 0; k < 4; ++k) {
      ivec2 p = ivec2(r.zw) + ivec2(gl_LocalInvocationID.xy) + ivec2(k & 1, k >> 1) * 16;
      if (p.x <= e.box.z && p.y <= e.box.w) rasterPixel(t, e, p, fragmentId(r.x, r.y & 0xFFFFu, int(r.y >> 16u)));
    }
  }
}
