#version 450
// The blocks listed by raster.comp: 32 threads a block (a column of pixels each, over the rows
// that the triangle covers of it in each 32x32 tile), so that the triangle's set-up is done once
// per block by a single row of threads, not once per pixel group.
// A fixed number of workgroups walks the list (its length is only known on the GPU).
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "raster.glsl"

const uint kRows = 4u;  // independent rows of 32 threads a workgroup
layout(local_size_x = 32, local_size_y = 4) in;

void main() {
  gInTile = true;
  uint n = min(bigCount, bigCapacity), first = rp.range.w != 0u ? bigStart : 0u;
  for (uint i = first + gl_WorkGroupID.x * kRows + gl_LocalInvocationID.y; i < n; i += gl_NumWorkGroups.x * kRows) {
    uvec4 r = bigTiles[i];
    uint local = r.y & 0xFFFFu;
    int sub = int(r.y >> 16u);
    Tri t = setupTriangle(r.x, local);
    Edges e = setupEdges(t, sub);
    uint id = fragmentId(r.x, local, sub);
    ivec2 end = min(ivec2(r.zw) + kBigBlock - 1, e.box.zw);
    for (int ty = int(r.w); ty <= end.y; ty += kBigTile)
      for (int tx = int(r.z); tx <= end.x; tx += kBigTile) {
        if (!tileOverlaps(e, ivec2(tx, ty))) continue;
        ivec4 tile = ivec4(tx, ty, min(ivec2(tx, ty) + kBigTile - 1, end));
        if (hiddenBehindOccluders(tile, nearestDepthIn(e, tile))) continue;
        if (kCountWork != 0 && gl_LocalInvocationID.x == 0u) gWork.w++;
        int x = tx + int(gl_LocalInvocationID.x);
        if (x > end.x) continue;
        ivec2 rows = spanOf(e, false, x, ty, min(ty + kBigTile - 1, end.y));
        if (rp.params.y == 0.0) {
          for (int y = rows.x; y <= rows.y; ++y) rasterPixel(t, e, ivec2(x, y), id);
          continue;
        }
        // The threads of a subgroup step through the rows together, each drawing its column's
        // span: their depth loads and atomics at one time fall in one row (coalesced).
        int top = subgroupMin(rows.x), bottom = subgroupMax(rows.y);
        for (int y = top; y <= bottom; ++y)
          if (y >= rows.x && y <= rows.y) rasterPixel(t, e, ivec2(x, y), id);
      }
  }
  countWork();
}
