#pragma once
// Ambient occlusion of a chunk's mesh from the voxel field around it: how much of the sky's and
// the ground's diffuse light reaches each vertex. Tunnels, crevices and the feet of walls get
// less; open ground and ridges get all.
//
// The measure is volumetric obscurance (Loos and Sloan, "Volumetric Obscurance", I3D 2010): the
// solid share of boxes of 16 and 32 samples centred on the point. Flat open ground has half of
// every box solid and reads fully lit; a point deep in a tunnel has nearly all of them solid. The
// shares come from each chunk's solid counts per 8^3 block (Chunk::solidCounts, cached), summed
// by a summed-area table, evaluated on a lattice of one point every 8 samples over the chunk and
// interpolated to the vertices: about a microsecond a chunk and a few nanoseconds a vertex. The
// boxes reach kOcclusionReach samples beyond the chunk, so they lie within its 26 neighbours.
// Being centred, the boxes do not tell which side the surface faces: the ground under a thin
// overhang reads open here (the renderer's sky openness darkens it). A level of detail's mesh
// measures in its own samples, so its boxes are 2^level times larger: far terrain darkens at the
// scale of its valleys, and a node's occlusion changes a little when it changes level.
#include <cstdint>

#if defined(__SSE2__)
#include <xmmintrin.h>
#endif

#include "core/voxel/Chunk.h"
#include "core/voxel/Coords.h"

namespace oe {

class AmbientOcclusion {
 public:
  // The chunk and its 26 neighbours, [z + 1][y + 1][x + 1]; nullptr reads as air.
  using Block = const Chunk* [3][3][3];
  explicit AmbientOcclusion(const Block& block);

  static constexpr int kLatticeShift = 3;
  static constexpr int kLatticeStep = 1 << kLatticeShift;         // samples between lattice points
  static constexpr int kLattice = kChunkEdge / kLatticeStep + 1;  // points per axis

  // MeshVertex::ambient (0..255) of a vertex t of the way along the edge from local sample
  // (x, y, z) of the middle chunk (each in [0, kChunkEdge]) to the next sample along axis, as
  // Marching Cubes makes them: trilinear between the lattice points about it.
  uint8_t ambientOnEdge(int x, int y, int z, int axis, float t) const {
    constexpr float k = 1.0f / float(kLatticeStep);
    constexpr int m = kLatticeStep - 1;
    float dt = t * k;
    float tx = float(x & m) * k + (axis == 0 ? dt : 0.0f), ty = float(y & m) * k + (axis == 1 ? dt : 0.0f),
          tz = float(z & m) * k + (axis == 2 ? dt : 0.0f);
    const float* c =
        cells_[(x >> kLatticeShift) + kLattice * ((y >> kLatticeShift) + kLattice * (z >> kLatticeShift))];
    // a + (b - a) t throughout: a point on the chunk's far face lies in the padded cell there with
    // t = 0, and reads the lattice point's value exactly, as the neighbour that shares it does.
#if defined(__SSE2__)
    __m128 x0 = _mm_load_ps(c), x1 = _mm_load_ps(c + 4);
    __m128 r = _mm_add_ps(x0, _mm_mul_ps(_mm_sub_ps(x1, x0), _mm_set1_ps(tx)));  // (y, z): 00 10 01 11
    __m128 y1 = _mm_shuffle_ps(r, r, _MM_SHUFFLE(3, 3, 1, 1));
    __m128 q = _mm_add_ps(r, _mm_mul_ps(_mm_sub_ps(y1, r), _mm_set1_ps(ty)));  // z low: lane 0, high: 2
    __m128 z1 = _mm_movehl_ps(q, q);
    float occ = _mm_cvtss_f32(_mm_add_ss(q, _mm_mul_ss(_mm_sub_ss(z1, q), _mm_set_ss(tz))));
#else
    float r[4];
    for (int i = 0; i < 4; ++i) r[i] = c[i] + (c[i + 4] - c[i]) * tx;
    float lo = r[0] + (r[1] - r[0]) * ty, hi = r[2] + (r[3] - r[2]) * ty;
    float occ = lo + (hi - lo) * tz;
#endif
    int b = int(occ * kByteSlope + kByteOffset);
    return uint8_t(b < 0 ? 0 : b > 255 ? 255 : b);
  }

  // The solid share at or below which a point reads fully open (flat ground: 0.5, with a margin
  // for the boxes' half-sample offset and gently curved ground), and at or above which fully
  // closed; linear between.
  static constexpr float kOpenShare = 0.56f, kClosedShare = 0.96f;

 private:
  static constexpr float kByteSlope = -255.0f / (kClosedShare - kOpenShare);
  static constexpr float kByteOffset = 255.0f * kClosedShare / (kClosedShare - kOpenShare) + 0.5f;

  // The solid share of the boxes (0..1) at the 8 corners of each lattice cell [z][y][x]: the 4
  // with x low, then the 4 with x high, each as (y, z) = 00, 10, 01, 11 (two vector loads). The
  // last cell on each axis is padded: its far corners copy its near ones.
  alignas(16) float cells_[kLattice * kLattice * kLattice][8];
};

}  // namespace oe
