// The compute rasteriser shared by raster.comp (a thread per small triangle), raster_big.comp
// (32 threads per 128x128 block of a large or near-clipped triangle) and shade.comp (a thread per
// pixel). It draws the same terrain, models, billboards and impostors as the raster pipelines, in
// two passes over the same triangles: pass 0 keeps the nearest depth per pixel (atomicMin; with
// 64-bit atomics, with the fragment's id in the same word, and no pass 1), pass 1 the least id of
// the fragments at that depth (as the 64-bit word keeps); then each pixel is shaded once. On GPUs
// whose graphics pipeline runs on a few of their processors only (data-centre parts), this puts
// every triangle and pixel on all of them.
#extension GL_EXT_buffer_reference : require
#extension GL_EXT_buffer_reference_uvec2 : require

#include "frame.glsl"
layout(constant_id = 0) const int kCheapSampling = 0;
layout(set = 0, binding = 1) uniform sampler2DArray materials;
#include "lighting.glsl"
float gMaterialLod = 0.0;  // log2 of texels per pixel at one metre per repeat (set per pixel)
#define MATERIAL_TEXEL(uv, layer) \
  textureLod(materials, vec3(uv, float(layer)), gMaterialLod - log2(frame.materialScale[layer].x))
#include "terrain_shading.glsl"
#include "model_shading.glsl"
#include "instance_math.glsl"
#include "billboard_shape.glsl"

layout(set = 1, binding = 0) uniform sampler2DArray modelTextures;
layout(set = 1, binding = 1) uniform sampler2DArray impostors;

// Mirrors RasterDraw in ComputeRaster.h.
struct Draw {
  uvec4 info;  // x: kind, y: flags (as ModelPush), z: first index, w: vertex offset
  uvec4 addr;  // terrain: vertex buffer address (xy), index buffer address (zw)
  vec4 draw;   // as ModelPush::draw: texture layer, leaf cut-off, fade start, fade end
  vec4 shape;  // as ModelPush::shape: flags, billboard size or fade-in band, impostor views
};
const uint kTerrain = 0u, kMesh = 1u, kBillboard = 2u;

layout(set = 2, binding = 0, std430) readonly buffer Batches { uvec4 batches[]; };  // draw, instance, first triangle, count
layout(set = 2, binding = 1, std430) readonly buffer Draws { Draw draws[]; };
layout(set = 2, binding = 2, std430) readonly buffer Instances { vec4 instances[]; };  // 3 per instance
layout(set = 2, binding = 3, std430) readonly buffer ModelVertices { float modelVertices[]; };  // 9 per vertex
layout(set = 2, binding = 4, std430) readonly buffer ModelIndices { uint modelIndices[]; };
#ifdef OE_ATOMIC64
// Depth (high word) and fragment id (low word) in one 64-bit word: one atomicMin keeps both, so
// the id pass is not needed (devices with 64-bit buffer atomics; built with -DOE_ATOMIC64).
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require
layout(set = 2, binding = 5, std430) buffer Depth { uint64_t depthBuffer[]; };
uint depthAt(uint index) { return uint(depthBuffer[index] >> 32u); }
uint idAt(uint index) { return uint(depthBuffer[index]); }
#else
layout(set = 2, binding = 5, std430) buffer Depth { uint depthBuffer[]; };
uint depthAt(uint index) { return depthBuffer[index]; }
#endif
// Pass 1 stores the winning fragment's id (without 64-bit atomics), shade.comp its colour.
layout(set = 2, binding = 6, std430) buffer Colour { uint colourBuffer[]; };
// bigStart: where the tile pass of a phase after the first starts (the count listed before it).
// work: what the frame did, counted with kCountWork (ComputeRaster::WorkCounts).
layout(set = 2, binding = 7, std430) buffer BigTiles {
  uint bigCount, bigCapacity, bigStart, bigPad;
  uvec4 work;   // clusters skipped whole, triangles set up, of them drawn, tiles drawn
  uvec4 work2;  // candidate pixels of small triangles, of tiles; fragments kept; padding
  uvec4 bigTiles[];
};
// Counting the work (ComputeRaster::countWork) costs atomics; off, it compiles away.
layout(constant_id = 1) const int kCountWork = 0;
uvec4 gWork = uvec4(0u), gWork2 = uvec4(0u);  // this thread's share of work, work2
void countWork() {
  if (kCountWork == 0) return;
  for (int i = 0; i < 4; ++i) {
    if (gWork[i] != 0u) atomicAdd(work[i], gWork[i]);
    if (gWork2[i] != 0u) atomicAdd(work2[i], gWork2[i]);
  }
}
bool gInTile = false;  // the candidates counted are a tile's
// The farthest depth (bits) of each 8x8-pixel block, then of each 32x32 block, after the phases
// before this one (the occluders): a triangle nearer than none of them is hidden.
layout(set = 2, binding = 8, std430) buffer Hzb { uint hzb[]; };
// Bounding spheres (model space: centre, radius) of each mesh part's runs of 256 triangles (a
// batch of a mesh draw is one such cluster; GpuModels::clusterBuffer).
layout(set = 2, binding = 9, std430) readonly buffer Clusters { vec4 clusters[]; };

layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Floats { float v[]; };
layout(buffer_reference, std430, buffer_reference_align = 4) readonly buffer Uints { uint v[]; };

// Mirrors RasterPush in ComputeRaster.h.
layout(push_constant) uniform RasterPush {
  uvec4 size;    // x, y: internal image size; z: pass (0 depth, 1 colour); w: batch count
  vec4 params;   // x: pixel footprint per metre of distance; y: 1 for tile rows stepped together
                 // by a subgroup; z: small-size limit
  uvec4 range;   // x, y: batches [x, y) of this dispatch; z: 1 to test against hzb; w: 1 for the
                 // tile pass to start at bigStart; as hzb.comp's level (0: 8x8 blocks, 1: 32x32)
} rp;

const uint kEmptyDepth = 0xFFFFFFFFu;
// Large triangles are listed in blocks of 128x128 pixels (their set-up is shared by a block) and
// drawn 32x32 pixels at a time, skipping the tiles that the triangle misses.
const int kBigBlock = 128, kBigTile = 32;

// A triangle as drawn: its three source vertices' attributes, and the polygon left after clipping
// at the near plane (3 or 4 corners, each a clip position and barycentrics of the source vertices).
struct Tri {
  vec3 world[3];
  vec3 normal[3];
  vec2 uv[3];
  uint material[3];
  vec4 clip[4];
  vec3 bary[4];
  int corners;  // 0: culled
  uint kind, flags;
  float layer, tint, fadeOut, fadeIn, lod;
  bool twoSided, cutout, frontFacing;
};

vec4 instanceAt(uint i, uint k) { return instances[3u * i + k]; }

// The viewer's side of a double-sided card, and the fades (0..1) of this instance's level.
float fadeOutAmount(Draw d, vec3 p) {
  if (d.draw.w <= d.draw.z) return 0.0;
  return clamp((distance(p, frame.cameraPos.xyz) - d.draw.z) / (d.draw.w - d.draw.z), 0.0, 1.0);
}
float fadeInAmountOf(Draw d, vec3 p) {
  return clamp((distance(p, frame.cameraPos.xyz) - d.shape.y) / max(d.shape.z - d.shape.y, 1e-3), 0.0, 1.0);
}

void clipNear(inout Tri t) {
  // Sutherland-Hodgman against z >= 0 (Vulkan's near plane), carrying barycentrics along.
  vec4 c[3] = vec4[3](t.clip[0], t.clip[1], t.clip[2]);
  const vec3 id[3] = vec3[3](vec3(1, 0, 0), vec3(0, 1, 0), vec3(0, 0, 1));
  int n = 0;
  for (int i = 0; i < 3; ++i) {
    int j = (i + 1) % 3;
    bool inI = c[i].z >= 0.0, inJ = c[j].z >= 0.0;
    if (inI) t.clip[n] = c[i], t.bary[n] = id[i], ++n;
    if (inI != inJ) {
      float s = c[i].z / (c[i].z - c[j].z);
      t.clip[n] = mix(c[i], c[j], s), t.bary[n] = mix(id[i], id[j], s), ++n;
    }
  }
  t.corners = n >= 3 ? n : 0;
}

// Builds triangle `local` of batch `b` (in view space of the camera); corners == 0 when it is
// not drawn (a dropped leaf card, behind the viewer, back-facing or outside the view).
Tri setupTriangle(uint b, uint local) {
  Tri t;
  t.corners = 0;
  uvec4 batch = batches[b];
  Draw d = draws[batch.x];
  t.kind = d.info.x;
  t.flags = d.info.y;
  t.layer = d.draw.x;
  t.tint = 1.0;
  t.fadeOut = 0.0;
  t.fadeIn = 1.0;
  t.lod = 0.0;
  t.cutout = (t.flags & kCutout) != 0u;
  t.twoSided = t.cutout;
  uint tri = batch.z + local;
  vec3 texSize = vec3(1.0);
  if (t.kind == kTerrain) {
    Floats v = Floats(d.addr.xy);
    Uints ix = Uints(d.addr.zw);
    for (int k = 0; k < 3; ++k) {
      uint i = ix.v[3u * tri + uint(k)] * 7u;
      t.world[k] = vec3(v.v[i], v.v[i + 1u], v.v[i + 2u]);
      t.normal[k] = vec3(v.v[i + 3u], v.v[i + 4u], v.v[i + 5u]);
      // The low byte is the material, the next its ambient occlusion (MeshVertex); the terrain has
      // no texture coordinates, so uv.x carries the occlusion.
      uint word = floatBitsToUint(v.v[i + 6u]);
      t.material[k] = min(word & 0xFFu, 15u);
      t.uv[k] = vec2(float((word >> 8u) & 0xFFu) / 255.0, 0.0);
    }
    t.fadeOut = d.draw.x, t.fadeIn = d.draw.y;  // the window of thresholds drawn
  } else if (t.kind == kMesh) {
    vec4 posScale = instanceAt(batch.y, 0u), rotation = instanceAt(batch.y, 1u);
    uint seed = floatBitsToUint(instanceAt(batch.y, 2u).x);
    for (int k = 0; k < 3; ++k) {
      uint i = (modelIndices[d.info.z + 3u * tri + uint(k)] + d.info.w) * 9u;
      if (k == 0 && !keepLeafCard(seed, floatBitsToUint(modelVertices[i + 8u]), d.draw.y)) return t;
      vec3 p = vec3(modelVertices[i], modelVertices[i + 1u], modelVertices[i + 2u]);
      t.world[k] = posScale.xyz + rotateByQuat(rotation, p * posScale.w);
      t.normal[k] = rotateByQuat(rotation, vec3(modelVertices[i + 3u], modelVertices[i + 4u], modelVertices[i + 5u]));
      t.uv[k] = vec2(modelVertices[i + 6u], modelVertices[i + 7u]);
      t.material[k] = 0u;
    }
    t.fadeOut = fadeOutAmount(d, posScale.xyz);
    if ((t.flags & kFadeIn) != 0u) t.fadeIn = fadeInAmountOf(d, posScale.xyz);
    texSize = vec3(textureSize(modelTextures, 0));
  } else {
    uint inst = batch.y + tri / 2u;
    vec4 posScale = instanceAt(inst, 0u), rotation = instanceAt(inst, 1u);
    const vec2 corners[6] = vec2[6](vec2(0, 0), vec2(1, 0), vec2(1, 1), vec2(0, 0), vec2(1, 1), vec2(0, 1));
    bool impostor = (t.flags & kImpostor) != 0u;
    for (int k = 0; k < 3; ++k) {
      BillboardCorner c = billboardCorner(posScale.xyz, rotation, d.shape.yz * posScale.w,
                                          corners[(tri % 2u) * 3u + uint(k)], frame.cameraPos.xyz - posScale.xyz,
                                          d.draw.x, impostor ? d.shape.w : 0.0);
      t.world[k] = c.world;
      t.normal[k] = c.normal;
      t.uv[k] = c.uv;
      t.material[k] = 0u;
      t.layer = c.layer;
    }
    t.tint = billboardTint(floatBitsToUint(instanceAt(inst, 2u).x));
    t.fadeOut = fadeOutAmount(d, posScale.xyz);
    t.twoSided = true;
    t.cutout = true;
    texSize = vec3(impostor ? textureSize(impostors, 0) : textureSize(modelTextures, 0));
  }
  for (int k = 0; k < 3; ++k) t.clip[k] = frame.viewProj * vec4(t.world[k], 1.0);
  // Wholly outside one side of the view volume.
  vec4 c0 = t.clip[0], c1 = t.clip[1], c2 = t.clip[2];
  if ((c0.x > c0.w && c1.x > c1.w && c2.x > c2.w) || (c0.x < -c0.w && c1.x < -c1.w && c2.x < -c2.w) ||
      (c0.y > c0.w && c1.y > c1.w && c2.y > c2.w) || (c0.y < -c0.w && c1.y < -c1.w && c2.y < -c2.w) ||
      (c0.z > c0.w && c1.z > c1.w && c2.z > c2.w) || (c0.z < 0.0 && c1.z < 0.0 && c2.z < 0.0))
    return t;
  t.bary[0] = vec3(1, 0, 0), t.bary[1] = vec3(0, 1, 0), t.bary[2] = vec3(0, 0, 1);
  t.corners = 3;
  if (c0.z < 0.0 || c1.z < 0.0 || c2.z < 0.0) clipNear(t);
  if (t.corners == 0) return t;
  // Back faces of closed surfaces: the raster pipelines' counter-clockwise front faces, with the
  // sign of the area in framebuffer coordinates (y down).
  vec2 s0 = t.clip[0].xy / t.clip[0].w, s1 = t.clip[1].xy / t.clip[1].w, s2 = t.clip[2].xy / t.clip[2].w;
  float area = (s1.x - s0.x) * (s2.y - s0.y) - (s1.y - s0.y) * (s2.x - s0.x);
  t.frontFacing = area < 0.0;
  if (!t.twoSided && !t.frontFacing) t.corners = 0;
  // Texture level of detail: texels per pixel over the whole triangle.
  vec2 du = (t.uv[1] - t.uv[0]) * texSize.xy, dv = (t.uv[2] - t.uv[0]) * texSize.xy;
  float texels = abs(du.x * dv.y - du.y * dv.x);
  float pixels = abs(area) * 0.25 * float(rp.size.x) * float(rp.size.y);
  // Capped at the 8x8 level: beyond it the coverage of a cut-out texture is lost to filtering
  // (a card seen edge-on would vanish).
  t.lod = t.corners == 3 ? clamp(0.5 * log2(max(texels, 1e-8) / max(pixels, 1e-8)), 0.0, 5.0) : 0.0;
  return t;
}

// Screen-space set-up of sub-triangle `sub` (corners 0, sub+1, sub+2 of the clipped polygon).
struct Edges {
  vec2 v[3];             // corners in pixels (snapped to 1/256 pixel), for the inside test
  float areaSign;        // of the corners' winding in framebuffer coordinates
  vec3 e0, e1;           // barycentrics l0, l1 as affine functions of the pixel centre
  vec3 z;                // depth at the corners
  vec3 invW;             // 1 / w at the corners
  ivec4 box;             // pixel bounds, inclusive: x0, y0, x1, y1 (empty when x1 < x0)
  vec3 bary1, bary2;     // barycentrics of the polygon corners sub+1, sub+2 (with corner 0),
                         // copied: indexed per pixel, the polygon's array would sit in slow
                         // memory on a GPU
};

Edges setupEdges(Tri t, int sub) {
  Edges e;
  e.bary1 = t.bary[sub + 1];
  e.bary2 = t.bary[sub + 2];
  vec2 size = vec2(rp.size.xy);
  vec4 a = t.clip[0], b = t.clip[sub + 1], c = t.clip[sub + 2];
  // Snapped, so that a corner shared by triangles drawn in different shaders is the same point.
  precise vec2 p0 = round((a.xy / a.w * 0.5 + 0.5) * size * 256.0) / 256.0,
               p1 = round((b.xy / b.w * 0.5 + 0.5) * size * 256.0) / 256.0,
               p2 = round((c.xy / c.w * 0.5 + 0.5) * size * 256.0) / 256.0;
  e.v[0] = p0, e.v[1] = p1, e.v[2] = p2;
  float area = (p1.x - p0.x) * (p2.y - p0.y) - (p1.y - p0.y) * (p2.x - p0.x);
  e.areaSign = area < 0.0 ? -1.0 : 1.0;
  e.box = ivec4(1, 1, 0, 0);
  if (abs(area) < 1e-12) return e;
  // l0 = cross(p2 - p1, p - p1) / area, l1 = cross(p0 - p2, p - p2) / area.
  float inv = 1.0 / area;
  e.e0 = vec3(-(p2.y - p1.y), p2.x - p1.x, (p2.y - p1.y) * p1.x - (p2.x - p1.x) * p1.y) * inv;
  e.e1 = vec3(-(p0.y - p2.y), p0.x - p2.x, (p0.y - p2.y) * p2.x - (p0.x - p2.x) * p2.y) * inv;
  e.z = vec3(a.z / a.w, b.z / b.w, c.z / c.w);
  e.invW = vec3(1.0 / a.w, 1.0 / b.w, 1.0 / c.w);
  vec2 lo = min(p0, min(p1, p2)), hi = max(p0, max(p1, p2));
  // Pixel centres at +0.5 inside [lo, hi].
  e.box = ivec4(max(ivec2(ceil(lo - 0.5)), ivec2(0)), min(ivec2(floor(hi - 0.5)), ivec2(rp.size.xy) - 1));
  return e;
}

// Whether any pixel centre of the kBigTile-square tile at `origin` may lie inside sub-triangle e:
// each edge function at the tile corner where it is largest.
bool tileOverlaps(Edges e, ivec2 origin) {
  vec2 lo = vec2(origin) + 0.5, hi = lo + float(kBigTile - 1);
  vec3 e2 = vec3(0.0, 0.0, 1.0) - e.e0 - e.e1;
  for (int i = 0; i < 3; ++i) {
    vec3 c = i == 0 ? e.e0 : (i == 1 ? e.e1 : e2);
    if (c.x * (c.x > 0.0 ? hi.x : lo.x) + c.y * (c.y > 0.0 ? hi.y : lo.y) + c.z < -1e-4) return false;
  }
  return true;
}

// The hzb levels: 8x8-pixel blocks from index 0, 32x32 blocks after them.
uvec2 hzbSize(int level) { return (rp.size.xy + uvec2(level == 0 ? 7u : 31u)) / uvec2(level == 0 ? 8u : 32u); }
uint hzbOffset(int level) { return level == 0 ? 0u : hzbSize(0).x * hzbSize(0).y; }

// Whether every pixel of `box` is nearer than depth `z` in the depth drawn by the earlier phases
// (so a surface no nearer than z there is hidden); false without the test.
bool hiddenBehindOccluders(ivec4 box, float z) {
  if (rp.range.z == 0u) return false;
  int level = max(box.z - box.x, box.w - box.y) < 16 ? 0 : 1, shift = level == 0 ? 3 : 5;
  if (((box.z >> shift) - (box.x >> shift) + 1) * ((box.w >> shift) - (box.y >> shift) + 1) > 64)
    return false;  // much of the image: left to the tests of its tiles
  uint width = hzbSize(level).x, base = hzbOffset(level), zb = floatBitsToUint(max(z, 0.0));
  for (int y = box.y >> shift; y <= box.w >> shift; ++y)
    for (int x = box.x >> shift; x <= box.z >> shift; ++x)
      if (hzb[base + uint(y) * width + uint(x)] >= zb) return false;
  return true;
}
// What is known of batch b's cluster as a whole, from its bounding sphere: kClusterUnknown (the
// batch is no mesh cluster, or the cube around the sphere reaches behind the near plane),
// kClusterOutside (the sphere lies outside the view volume), or kClusterInView with its pixels
// (inclusive, clamped to the image; empty when it is off screen) and its nearest depth, from the
// cube's corners (the extremes of depth and of screen position over a box in front of the eye
// are at its corners).
const int kClusterUnknown = 0, kClusterOutside = 1, kClusterInView = 2;
int clusterBounds(uint b, out ivec4 box, out float zNear) {
  uvec4 batch = batches[b];
  Draw d = draws[batch.x];
  if (d.info.x != kMesh || d.addr.y == 0u) return kClusterUnknown;
  vec4 sphere = clusters[d.addr.x + batch.z / 256u];
  vec4 posScale = instances[3u * batch.y], rotation = instances[3u * batch.y + 1u];
  vec3 c = posScale.xyz + rotateByQuat(rotation, sphere.xyz * posScale.w);
  float r = sphere.w * posScale.w;
  // The view volume's planes from the rows of viewProj (x and y within [-w, w], z within [0, w]).
  mat4 rows = transpose(frame.viewProj);
  vec4 planes[6] = vec4[6](rows[3] + rows[0], rows[3] - rows[0], rows[3] + rows[1], rows[3] - rows[1], rows[2],
                           rows[3] - rows[2]);
  for (int i = 0; i < 6; ++i)
    if (dot(planes[i].xyz, c) + planes[i].w < -r * length(planes[i].xyz)) return kClusterOutside;
  vec2 lo = vec2(1e30), hi = vec2(-1e30);
  zNear = 1.0;
  for (int i = 0; i < 8; ++i) {
    vec3 corner = c + r * vec3((i & 1) != 0 ? 1.0 : -1.0, (i & 2) != 0 ? 1.0 : -1.0, (i & 4) != 0 ? 1.0 : -1.0);
    vec4 q = frame.viewProj * vec4(corner, 1.0);
    if (q.w <= 1e-6 || q.z < 0.0) return kClusterUnknown;
    vec2 s = (q.xy / q.w * 0.5 + 0.5) * vec2(rp.size.xy);
    lo = min(lo, s), hi = max(hi, s);
    zNear = min(zNear, q.z / q.w);
  }
  box = ivec4(max(ivec2(floor(lo)), ivec2(0)), min(ivec2(ceil(hi)), ivec2(rp.size.xy) - 1));
  return kClusterInView;
}

float nearestDepth(Edges e) { return min(e.z.x, min(e.z.y, e.z.z)); }
// The nearest depth of sub-triangle e over the pixel centres of `box` (depth is affine in screen
// space: its least value over the box is at a corner), no nearer than the triangle's own.
float nearestDepthIn(Edges e, ivec4 box) {
  vec3 e2 = vec3(0.0, 0.0, 1.0) - e.e0 - e.e1;
  vec3 plane = e.z.x * e.e0 + e.z.y * e.e1 + e.z.z * e2;  // depth = plane.x * x + plane.y * y + plane.z
  vec2 corner = vec2(plane.x > 0.0 ? box.x : box.z, plane.y > 0.0 ? box.y : box.w) + 0.5;
  return max(dot(plane, vec3(corner, 1.0)), nearestDepth(e));
}

// An ordered 4x4 Bayer threshold in (0, 1) for dithered fades between levels (as lighting.glsl).
float bayerAt(ivec2 p) { return bayer4(vec2(p)); }


// Whether p is on the interior side of the triangle's edge from a to b. Both triangles that share
// an edge evaluate it the same way (its ends in a fixed order, without contraction), so they get
// the same value of opposite meaning, and a pixel centre on the edge goes to exactly one of them:
// no cracks between them, and no pixel drawn twice.
bool insideEdge(vec2 a, vec2 b, vec2 p, float areaSign) {
  bool swap = a.x > b.x || (a.x == b.x && a.y > b.y);
  vec2 lo = swap ? b : a, hi = swap ? a : b;
  precise float e = (hi.x - lo.x) * (p.y - lo.y) - (hi.y - lo.y) * (p.x - lo.x);
  float side = swap ? -areaSign : areaSign;  // the interior's sign, the edge taken from lo to hi
  return e * side > 0.0 || (e == 0.0 && side > 0.0);
}

// Pass 0 keeps the nearest depth of the pixel's fragments that survive the alpha test and the
// fades; pass 1 keeps the least `id` (batch, triangle, sub-triangle) of those at that depth.
void rasterPixel(Tri t, Edges e, ivec2 p, uint id) {
  if (kCountWork != 0) gWork2[gInTile ? 1 : 0]++;
  vec2 centre = vec2(p) + 0.5;
  if (!insideEdge(e.v[1], e.v[2], centre, e.areaSign) || !insideEdge(e.v[2], e.v[0], centre, e.areaSign) ||
      !insideEdge(e.v[0], e.v[1], centre, e.areaSign))
    return;
  vec3 pc = vec3(centre, 1.0);
  float l0 = max(dot(e.e0, pc), 0.0), l1 = max(dot(e.e1, pc), 0.0), l2 = max(1.0 - l0 - l1, 0.0);
  float z = l0 * e.z.x + l1 * e.z.y + l2 * e.z.z;
  if (z < 0.0 || z > 1.0) return;
  uint zb = floatBitsToUint(z);
  uint index = uint(p.y) * rp.size.x + uint(p.x);
  uint stored = depthAt(index);
  bool idPass = rp.size.z == 1u;
  if (idPass ? zb != stored : zb >= stored) return;
  // Fades between levels: the same dither as the raster pipelines (terrain: its draw's window of
  // thresholds, LodFades).
  if (t.kind == kTerrain) {
    if (t.fadeOut > 0.0 || t.fadeIn < 1.0) {
      float bayer = bayerAt(p);
      if (bayer < t.fadeOut || bayer >= t.fadeIn) return;
    }
  } else {
    float bayer = bayerAt(p);
    bool fadeOutHides = t.kind == kBillboard && (t.flags & kFadeOut) == 0u ? bayer >= t.fadeOut : bayer < t.fadeOut;
    if (fadeOutHides || bayer >= t.fadeIn) return;
    if (t.cutout) {
      vec3 q = vec3(l0, l1, l2) * e.invW;
      vec3 w = (q.x * t.bary[0] + q.y * e.bary1 + q.z * e.bary2) / (q.x + q.y + q.z);
      vec2 uv = w.x * t.uv[0] + w.y * t.uv[1] + w.z * t.uv[2];
      float alpha = (t.flags & kImpostor) != 0u ? textureLod(impostors, vec3(uv, t.layer), t.lod).a
                                                : textureLod(modelTextures, vec3(uv, t.layer), t.lod).a;
      if (alpha < 0.5) return;
    }
  }
  if (idPass) {
    // Of the fragments at the pixel's depth, the least id: what the 64-bit word's atomicMin keeps.
    atomicMin(colourBuffer[index], id);
    return;
  }
  if (kCountWork != 0) gWork2.z++;
#ifdef OE_ATOMIC64
  atomicMin(depthBuffer[index], (uint64_t(zb) << 32u) | uint64_t(id));
#else
  atomicMin(depthBuffer[index], zb);
#endif
}

// The display colour of pixel p, covered by sub-triangle e of t (found by the passes above).
vec3 shadePixel(Tri t, Edges e, ivec2 p) {
  vec3 pc = vec3(vec2(p) + 0.5, 1.0);
  float l0 = dot(e.e0, pc), l1 = dot(e.e1, pc);
  // Perspective-correct barycentrics of the source triangle.
  vec3 q = vec3(l0, l1, 1.0 - l0 - l1) * e.invW;
  vec3 w = (q.x * t.bary[0] + q.y * e.bary1 + q.z * e.bary2) / (q.x + q.y + q.z);
  vec3 world = w.x * t.world[0] + w.y * t.world[1] + w.z * t.world[2];
  vec3 n = normalize(w.x * t.normal[0] + w.y * t.normal[1] + w.z * t.normal[2]);
  if (t.kind == kTerrain) {
    // The two strongest materials among the corners' (weights as the one-hot interpolation).
    float wm[3] = float[3](w.x, w.y, w.z);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < i; ++j)
        if (t.material[j] == t.material[i]) wm[j] += wm[i], wm[i] = 0.0;
    int i1 = wm[0] >= wm[1] && wm[0] >= wm[2] ? 0 : (wm[1] >= wm[2] ? 1 : 2);
    int i2 = i1 == 0 ? (wm[1] >= wm[2] ? 1 : 2) : (i1 == 1 ? (wm[0] >= wm[2] ? 0 : 2) : (wm[0] >= wm[1] ? 0 : 1));
    vec3 toEye = frame.cameraPos.xyz - world;
    float dist = length(toEye);
    float facing = max(abs(dot(n, toEye / max(dist, 1e-4))), 0.25);
    gMaterialLod = log2(max(dist * rp.params.x * float(textureSize(materials, 0).x) / facing, 1e-6));
    float ambient = dot(w, vec3(t.uv[0].x, t.uv[1].x, t.uv[2].x));
    return terrainColor(world, n, t.material[i1], wm[i1], t.material[i2], wm[i2], ambient);
  }
  vec2 uv = w.x * t.uv[0] + w.y * t.uv[1] + w.z * t.uv[2];
  bool impostor = (t.flags & kImpostor) != 0u;
  vec3 albedo = impostor ? textureLod(impostors, vec3(uv, t.layer), t.lod).rgb
                         : textureLod(modelTextures, vec3(uv, t.layer), t.lod).rgb;
  if (t.kind == kMesh) {
    if (!t.frontFacing) n = -n;  // cards are double-sided
    return modelColor(albedo, world, n, t.cutout);
  }
  return billboardColor(albedo, world, n, impostor, t.tint);
}

uint fragmentId(uint batch, uint local, int sub) { return (batch << 9u) | (local << 1u) | uint(sub); }

// How far (pixels) a span's ends, found from the barycentric functions, may be off the exact edge
// test's: their rounding at coordinates of a few thousand pixels is far below this.
const float kSpanSlack = 1.0 / 64.0;

// The first and last pixels, within [first, last], of the row (alongX) or column at pixel `at`
// whose centres the edges may leave inside, with kSpanSlack against rounding (rasterPixel tests
// the edges exactly); none when the last is before the first. A span then costs what the
// triangle covers of it, not its bounding box.
ivec2 spanOf(Edges e, bool alongX, int at, int first, int last) {
  vec3 e2 = vec3(0.0, 0.0, 1.0) - e.e0 - e.e1;
  float centre = float(at) + 0.5, lo = float(first), hi = float(last) + 1.0;
  for (int i = 0; i < 3; ++i) {
    vec3 c = i == 0 ? e.e0 : (i == 1 ? e.e1 : e2);
    float slope = alongX ? c.x : c.y, rest = (alongX ? c.y : c.x) * centre + c.z;  // slope * u + rest >= 0
    if (abs(slope) < 1e-12) {
      if (rest < 0.0) hi = lo - 1.0;
    } else if (slope > 0.0) {
      lo = max(lo, -rest / slope);
    } else {
      hi = min(hi, -rest / slope);
    }
  }
  return ivec2(max(int(ceil(lo - 0.5 - kSpanSlack)), first), min(int(floor(hi - 0.5 + kSpanSlack)), last));
}

// Every pixel of a sub-triangle in one thread, row by row over the span its edges leave.
void rasterSpans(Tri t, Edges e, uint id) {
  for (int y = e.box.y; y <= e.box.w; ++y) {
    ivec2 span = spanOf(e, true, y, e.box.x, e.box.z);
    for (int x = span.x; x <= span.y; ++x) rasterPixel(t, e, ivec2(x, y), id);
  }
}
