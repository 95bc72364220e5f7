#include "core/mesh/MarchingCubes.h"

#include <bit>
#include <cmath>
#include <cstring>
#include <memory>
#include <optional>

#include "core/mesh/AmbientOcclusion.h"
#include "core/mesh/MarchingCubesTables.h"

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace oe {
namespace {

constexpr int N = kChunkEdge + MarchingCubes::kPadLow + MarchingCubes::kPadHigh;  // padded samples
constexpr int M = kChunkEdge + 1;  // samples touched by the chunk's cells
constexpr uint64_t kRowBits = (uint64_t(1) << M) - 1;
constexpr uint64_t kCellBits = (uint64_t(1) << kChunkEdge) - 1;

// Per-thread buffers, allocated once per thread and reused for every chunk.
struct Scratch {
  int8_t density[N * N * N];  // (x + 1) + N * ((y + 1) + N * (z + 1)) for local x, y, z in [-1, 33]
  uint64_t solid[M * M];      // [z * M + y]: bit x set when sample (x, y, z) is solid
  int32_t xEdge[2][M * M];    // vertex of the x-edge starting at (x, y) on planes z % 2
  int32_t yEdge[2][M * M];
  int32_t zEdge[M * M];  // vertex of the z-edge from (x, y, z) to (x, y, z + 1)
  // One plane of cells' triangles (at most 5 a cell), appended to the mesh at once: writing them
  // one by one into the mesh's vector reloaded and tested its end and capacity at every index.
  uint32_t planeIndices[kChunkEdge * kChunkEdge * 15];
};

Scratch& threadScratch() {
  thread_local std::unique_ptr<Scratch> s = std::make_unique<Scratch>();
  return *s;
}

inline int sampleIndex(int x, int y, int z) {
  return (x + 1) + N * ((y + 1) + N * (z + 1));
}

uint64_t solidMask(const int8_t* row) {
#if defined(__SSE2__)
  const __m128i zero = _mm_setzero_si128();
  uint64_t lo = uint32_t(_mm_movemask_epi8(_mm_cmpgt_epi8(_mm_loadu_si128((const __m128i*)row), zero)));
  uint64_t hi =
      uint32_t(_mm_movemask_epi8(_mm_cmpgt_epi8(_mm_loadu_si128((const __m128i*)(row + 16)), zero)));
  uint64_t m = lo | (hi << 16);
  for (int x = 32; x < M; ++x) m |= uint64_t(row[x] > kIsoValue) << x;
  return m;
#else
  uint64_t m = 0;
  for (int x = 0; x < M; ++x) m |= uint64_t(row[x] > kIsoValue) << x;
  return m;
#endif
}

// The 3 x 3 x 3 chunks around the one being meshed; nullptr outside the world (reads as air).
struct Neighbourhood {
  const Chunk* at[3][3][3];  // [z + 1][y + 1][x + 1]
  explicit Neighbourhood(const MarchingCubes::Block& b) { std::memcpy(at, b, sizeof at); }
  Neighbourhood(const World& w, ChunkCoord c) {
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) at[dz + 1][dy + 1][dx + 1] = w.chunk({c.x + dx, c.y + dy, c.z + dz});
  }
  // Material of local voxel (x, y, z), each in [0, 32]: the chunk itself or its +x/+y/+z neighbours.
  MaterialId material(int x, int y, int z) const {
    const Chunk* ch = at[1 + (z >> kChunkShift)][1 + (y >> kChunkShift)][1 + (x >> kChunkShift)];
    if (!ch) return kAirVoxel.material;
    if (ch->isUniform()) return ch->uniformValue().material;
    return ch->materials()[localIndex(x & kChunkMask, y & kChunkMask, z & kChunkMask)];
  }
};

// One chunk's samples as rows are read from it: its densities, or its one density (uniform, or
// air outside the world).
struct RowSource {
  const int8_t* data;
  int8_t fill;
  explicit RowSource(const Chunk* ch)
      : data(ch && !ch->isUniform() ? ch->densities() : nullptr),
        fill(!ch               ? kDensityAir
             : ch->isUniform() ? ch->uniformValue().density
                               : int8_t(0)) {}
  int8_t at(int i) const { return data ? data[i] : fill; }
};

// Fills the padded density block from the neighbourhood: whole 32-voxel rows from the chunks on
// the row's line, plus the apron samples from the -x and +x neighbours. The chunks are chosen once
// per band of rows (below, inside, above the chunk), not per row.
void gatherDensities(const Neighbourhood& nb, int8_t* out) {
  constexpr int kLo = -MarchingCubes::kPadLow, kHi = kChunkEdge + MarchingCubes::kPadHigh;
  constexpr int kBand[4] = {kLo, 0, kChunkEdge, kHi};
  for (int z = kLo; z < kHi; ++z) {
    int cz = z < 0 ? 0 : z < kChunkEdge ? 1 : 2, lz = z & kChunkMask;
    for (int cy = 0; cy < 3; ++cy) {
      RowSource left(nb.at[cz][cy][0]), mid(nb.at[cz][cy][1]), right(nb.at[cz][cy][2]);
      for (int y = kBand[cy]; y < kBand[cy + 1]; ++y) {
        int8_t* row = out + sampleIndex(0, y, z);
        int base = int(localIndex(0, y & kChunkMask, lz));
        if (mid.data)
          std::memcpy(row, mid.data + base, kChunkEdge);
        else
          std::memset(row, uint8_t(mid.fill), kChunkEdge);
        row[-1] = left.at(base + kChunkMask);
        for (int x = 0; x < MarchingCubes::kPadHigh; ++x) row[kChunkEdge + x] = right.at(base + x);
      }
    }
  }
}

// kOcclusion: whether vertices get their ambient occlusion (a parameter of the type, so that
// meshing without it pays nothing).
template <bool kOcclusion>
class ChunkMesherRun {
 public:
  // origin: the sample coordinates of local (0, 0, 0); scale: world voxels per sample.
  ChunkMesherRun(Scratch& s, const Neighbourhood& nb, IVec3 origin, float scale, ChunkMesh& out)
      : s_(s), nb_(nb), origin_(origin), scale_(scale), out_(out) {
    const Chunk* own = nb.at[1][1][1];
    ownMaterials_ = own && !own->isUniform() ? own->materials() : nullptr;
  }

  void run() {
    for (int z = 0; z < M; ++z)
      for (int y = 0; y < M; ++y) s_.solid[z * M + y] = solidMask(&s_.density[sampleIndex(0, y, z)]);
    makePlaneVertices(0);
    const auto& cases = marchingCubesCases();
    for (int z = 0; z < kChunkEdge; ++z) {
      makePlaneVertices(z + 1);
      makeZVertices(z);
      const int32_t* edgeBase[12];
      for (int k = 0; k < 4; ++k) {
        int d0 = k & 1, d1 = k >> 1;
        edgeBase[0 + k] = s_.xEdge[(z + d1) & 1] + d0 * M;
        edgeBase[4 + k] = s_.yEdge[(z + d1) & 1] + d0;
        edgeBase[8 + k] = s_.zEdge + d1 * M + d0;
      }
      uint32_t* written = s_.planeIndices;
      for (int y = 0; y < kChunkEdge; ++y) {
        uint64_t m00 = s_.solid[z * M + y], m10 = s_.solid[z * M + y + 1];
        uint64_t m01 = s_.solid[(z + 1) * M + y], m11 = s_.solid[(z + 1) * M + y + 1];
        uint64_t any = m00 | m10 | m01 | m11, all = m00 & m10 & m01 & m11;
        uint64_t cells = (any | (any >> 1)) & ~(all & (all >> 1)) & kCellBits;
        while (cells) {
          int x = std::countr_zero(cells);
          cells &= cells - 1;
          unsigned cs = unsigned((m00 >> x) & 3) | unsigned((m10 >> x) & 3) << 2 |
                        unsigned((m01 >> x) & 3) << 4 | unsigned((m11 >> x) & 3) << 6;
          const McCase& c = cases[cs];
          const int cell = y * M + x, n = 3 * c.triangleCount;
          for (int i = 0; i < n; ++i) written[i] = uint32_t(edgeBase[c.edges[i]][cell]);
          written += n;
        }
      }
      out_.indices.insert(out_.indices.end(), s_.planeIndices, written);
    }
  }

 private:
  // Vertices on the crossed x- and y-edges of plane z.
  void makePlaneVertices(int z) {
    int32_t* xe = s_.xEdge[z & 1];
    int32_t* ye = s_.yEdge[z & 1];
    for (int y = 0; y < M; ++y) {
      uint64_t m = s_.solid[z * M + y];
      for (uint64_t e = (m ^ (m >> 1)) & kCellBits; e; e &= e - 1) {
        int x = std::countr_zero(e);
        xe[y * M + x] = makeVertex(0, x, y, z);
      }
      if (y == kChunkEdge) break;
      for (uint64_t e = (m ^ s_.solid[z * M + y + 1]) & kRowBits; e; e &= e - 1) {
        int x = std::countr_zero(e);
        ye[y * M + x] = makeVertex(1, x, y, z);
      }
    }
  }

  // Vertices on the crossed z-edges between planes z and z + 1.
  void makeZVertices(int z) {
    for (int y = 0; y < M; ++y)
      for (uint64_t e = (s_.solid[z * M + y] ^ s_.solid[(z + 1) * M + y]) & kRowBits; e; e &= e - 1) {
        int x = std::countr_zero(e);
        s_.zEdge[y * M + x] = makeVertex(2, x, y, z);
      }
  }

  glm::vec3 gradient(int i) const {
    const int8_t* d = s_.density;
    return {float(d[i + 1] - d[i - 1]), float(d[i + N] - d[i - N]), float(d[i + N * N] - d[i - N * N])};
  }

  int32_t makeVertex(int axis, int x, int y, int z) {
    static constexpr int kStride[3] = {1, N, N * N};
    int i0 = sampleIndex(x, y, z), i1 = i0 + kStride[axis];
    int a = s_.density[i0], b = s_.density[i1];
    // Interpolate at iso + 0.5: samples are integers and solid means > iso, so this is the same
    // classification, and t stays strictly inside (0, 1): no two vertices of a cell coincide.
    float t = (float(a) - 0.5f) / float(a - b);
    glm::vec3 p(float(origin_.x + x), float(origin_.y + y), float(origin_.z + z));
    p[axis] += t;
    p *= scale_;  // exact for level 0
    glm::vec3 g0 = gradient(i0), g1 = gradient(i1);
    glm::vec3 n = g0 + (g1 - g0) * t;
    float len2 = n.x * n.x + n.y * n.y + n.z * n.z;
    if (len2 > 0.0f) {
      n *= -1.0f / std::sqrt(len2);
    } else {
      n = glm::vec3(0.0f);
      n[axis] = a > kIsoValue ? 1.0f : -1.0f;  // out of the solid end
    }
    IVec3 solidEnd(x, y, z);
    if (a <= kIsoValue) solidEnd[axis] += 1;
    // Most solid ends lie in the chunk itself: its materials straight away, without choosing
    // among the neighbours.
    MaterialId m = (solidEnd.x | solidEnd.y | solidEnd.z) < kChunkEdge && ownMaterials_
                       ? ownMaterials_[localIndex(solidEnd.x, solidEnd.y, solidEnd.z)]
                       : nb_.material(solidEnd.x, solidEnd.y, solidEnd.z);
    uint8_t ambient = 255;
    if constexpr (kOcclusion) {
      if (!ao_) ao_.emplace(nb_.at);  // on the first vertex: a chunk without any needs none
      ambient = ao_->ambientOnEdge(x, y, z, axis, t);
    }
    out_.vertices.push_back({p, n, m, ambient});
    return int32_t(out_.vertices.size() - 1);
  }

  Scratch& s_;
  const Neighbourhood& nb_;
  IVec3 origin_;
  float scale_;
  std::optional<AmbientOcclusion> ao_;
  ChunkMesh& out_;
  const MaterialId* ownMaterials_;  // the chunk's own, unless it is uniform
};

void meshNeighbourhood(Scratch& s, const Neighbourhood& nb, IVec3 origin, float scale, bool occlusion,
                       ChunkMesh& out) {
  if (occlusion)
    ChunkMesherRun<true>(s, nb, origin, scale, out).run();
  else
    ChunkMesherRun<false>(s, nb, origin, scale, out).run();
}

// True when the chunk and every neighbour its apron reads are uniform on the same side of the surface.
bool provablyEmpty(const Neighbourhood& nb) {
  int solid = -1;
  for (auto& plane : nb.at)
    for (auto& row : plane)
      for (const Chunk* n : row) {
        if (n && !n->isUniform()) return false;
        int s = n ? int(n->uniformValue().solid()) : 0;
        if (solid >= 0 && s != solid) return false;
        solid = s;
      }
  return true;
}

}  // namespace

void MarchingCubes::meshChunk(const World& world, ChunkCoord c, ChunkMesh& out) const {
  out.clear();
  if (!world.containsChunk(c)) return;
  Neighbourhood nb(world, c);
  if (provablyEmpty(nb)) return;
  Scratch& s = threadScratch();
  gatherDensities(nb, s.density);
  meshNeighbourhood(s, nb, c.origin(), 1.0f, ambientOcclusion_, out);
}

void MarchingCubes::meshLevelChunk(const Block& block, ChunkCoord c, int level, ChunkMesh& out,
                                   bool ambientOcclusion) {
  out.clear();
  Neighbourhood nb(block);
  if (provablyEmpty(nb)) return;
  Scratch& s = threadScratch();
  gatherDensities(nb, s.density);
  meshNeighbourhood(s, nb, c.origin(), float(1 << level), ambientOcclusion, out);
}

}  // namespace oe
