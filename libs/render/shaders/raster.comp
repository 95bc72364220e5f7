#version 450
// Small triangles, a thread each: every pixel it covers, in both passes. Larger ones (and those
// cut by the near plane) are listed in the depth pass for raster_big.comp, one entry for each
// 128x128-pixel block of their bounds. A workgroup takes a batch; a batch of a mesh part (a
// cluster) is skipped whole where its bounding sphere is off screen or hidden.
#include "raster.glsl"

// Threads a workgroup (constant 2): 256 is a thread for each of a batch's triangles (at most
// ComputeRaster::kBatchTriangles); fewer take several each.
layout(local_size_x_id = 2) in;

// Whether the whole batch is hidden: its cluster is off screen, or (testing against the earlier
// phases) every pyramid block under it is nearer than its nearest depth. Every thread tests the
// same blocks (the loads are shared); a cluster is rarely more than a few blocks across.
bool batchHidden(uint b) {
  ivec4 box;
  float zNear;
  int known = clusterBounds(b, box, zNear);
  if (known != kClusterInView) return known == kClusterOutside;
  if (box.z < box.x || box.w < box.y) return true;
  if (rp.range.z == 0u) return false;
  int level = max(box.z - box.x, box.w - box.y) < 64 ? 0 : 1, shift = level == 0 ? 3 : 5;
  ivec2 lo = box.xy >> shift, blocks = (box.zw >> shift) - lo + 1;
  uint n = uint(blocks.x * blocks.y);
  if (n > 256u) return false;  // much of the image: not worth the test
  uint width = hzbSize(level).x, base = hzbOffset(level), zb = floatBitsToUint(max(zNear, 0.0));
  for (int y = lo.y; y < lo.y + blocks.y; ++y)
    for (int x = lo.x; x < lo.x + blocks.x; ++x)
      if (hzb[base + uint(y) * width + uint(x)] >= zb) return false;
  return true;
}

void drawBatch(uint b) {
  if (batchHidden(b)) {
    if (kCountWork != 0 && gl_LocalInvocationIndex == 0u) atomicAdd(work.x, 1u);
    return;
  }
  uint count = batches[b].w;
  for (uint local = gl_LocalInvocationID.x; local < count; local += gl_WorkGroupSize.x) {
    Tri t = setupTriangle(b, local);
    if (kCountWork != 0) gWork.y++, gWork.z += t.corners != 0 ? 1u : 0u;
    for (int sub = 0; sub + 2 < t.corners; ++sub) {
      Edges e = setupEdges(t, sub);
      if (e.box.z < e.box.x || e.box.w < e.box.y) continue;
      if (hiddenBehindOccluders(e.box, nearestDepth(e))) continue;
      ivec2 extent = e.box.zw - e.box.xy + 1;
      if (t.corners == 3 && max(extent.x, extent.y) <= int(rp.params.z)) {
        rasterSpans(t, e, fragmentId(b, local, sub));
        continue;
      }
      if (rp.size.z != 0u) continue;  // its tiles were listed in the depth pass
      ivec2 blocks = (extent + kBigBlock - 1) / kBigBlock;
      uint n = uint(blocks.x * blocks.y);
      uint first = atomicAdd(bigCount, n);
      for (uint i = 0u; i < n && first + i < bigCapacity; ++i) {
        ivec2 block = e.box.xy + ivec2(int(i) % blocks.x, int(i) / blocks.x) * kBigBlock;
        bigTiles[first + i] = uvec4(b, local | (uint(sub) << 16u), uvec2(block));
      }
    }
  }
}

void main() {
  uint b = rp.range.x + gl_WorkGroupID.x + gl_WorkGroupID.y * gl_NumWorkGroups.x;
  if (b >= rp.range.y) return;
  drawBatch(b);
  countWork();
}
