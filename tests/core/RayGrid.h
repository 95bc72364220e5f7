#pragma once
// Ray casting against triangle meshes for tests: triangles binned on an (x, z) grid, rays walked
// through it cell by cell. Reports the nearest hit and whether it struck the triangle's front.
#include <cmath>
#include <optional>
#include <vector>

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include "core/mesh/ChunkMesh.h"

namespace oe::test {

class RayGrid {
 public:
  RayGrid(float minX, float minZ, float maxX, float maxZ, float cell)
      : x0_(minX),
        z0_(minZ),
        cell_(cell),
        nx_(int(std::ceil((maxX - minX) / cell))),
        nz_(int(std::ceil((maxZ - minZ) / cell))),
        bins_(size_t(nx_) * size_t(nz_)) {}

  void add(const ChunkMesh& m) {
    for (size_t i = 0; i + 2 < m.indices.size(); i += 3) {
      Tri t{m.vertices[m.indices[i]].position, m.vertices[m.indices[i + 1]].position,
            m.vertices[m.indices[i + 2]].position};
      auto id = uint32_t(tris_.size());
      tris_.push_back(t);
      float lx = std::min({t.a.x, t.b.x, t.c.x}), hx = std::max({t.a.x, t.b.x, t.c.x});
      float lz = std::min({t.a.z, t.b.z, t.c.z}), hz = std::max({t.a.z, t.b.z, t.c.z});
      for (int z = cellZ(lz); z <= cellZ(hz); ++z)
        for (int x = cellX(lx); x <= cellX(hx); ++x) bins_[size_t(z) * size_t(nx_) + size_t(x)].push_back(id);
    }
  }

  struct Hit {
    double t;
    uint32_t triangle;  // in the order added
  };
  // The nearest hits along origin + t * dir (t > 0) on triangles that face the ray (the ray comes
  // from the side they face, counter-clockwise seen from there) and on ones that face away.
  struct Hits {
    std::optional<Hit> front, back;
    // The ray entered the solid through a hole: it meets a back face clearly before any front face.
    bool throughHole(double eps) const { return back && (!front || back->t < front->t - eps); }
  };
  Hits cast(glm::dvec3 o, glm::dvec3 d) const {
    Hits best;
    // Start where the ray enters the grid's (x, z) rectangle.
    double t = 0, tEnd = 1e9;
    for (int axis : {0, 2}) {
      double lo = axis == 0 ? x0_ : z0_, hi = lo + (axis == 0 ? nx_ : nz_) * double(cell_);
      if (d[axis] == 0) {
        if (o[axis] < lo || o[axis] > hi) return best;
        continue;
      }
      double ta = (lo - o[axis]) / d[axis], tb = (hi - o[axis]) / d[axis];
      t = std::max(t, std::min(ta, tb));
      tEnd = std::min(tEnd, std::max(ta, tb));
    }
    // Walk the cells the ray's (x, z) shadow crosses, in order of t.
    for (int step = 0; step < 4 * (nx_ + nz_) && t < tEnd; ++step) {
      glm::dvec3 p = o + d * (t + 1e-9);
      int cx = cellX(p.x), cz = cellZ(p.z);
      for (uint32_t id : bins_[size_t(cz) * size_t(nx_) + size_t(cx)]) {
        bool front = false;
        auto h = intersect(tris_[id], o, d, front);
        std::optional<Hit>& slot = front ? best.front : best.back;
        if (h && (!slot || *h < slot->t)) slot = Hit{*h, id};
      }
      double tx = nextBoundary(o.x, d.x, x0_, cx), tz = nextBoundary(o.z, d.z, z0_, cz);
      double tNext = std::min(tx, tz);
      if (best.front && best.front->t <= tNext) return best;
      t = tNext;
    }
    return best;
  }

 private:
  struct Tri {
    glm::vec3 a, b, c;
  };
  int cellX(double x) const { return std::clamp(int(std::floor((x - x0_) / cell_)), 0, nx_ - 1); }
  int cellZ(double z) const { return std::clamp(int(std::floor((z - z0_) / cell_)), 0, nz_ - 1); }
  double nextBoundary(double o, double d, float origin, int c) const {
    if (d > 0) return (origin + (c + 1) * double(cell_) - o) / d;
    if (d < 0) return (origin + c * double(cell_) - o) / d;
    return 1e30;
  }
  static std::optional<double> intersect(const Tri& tri, glm::dvec3 o, glm::dvec3 d, bool& front) {
    glm::dvec3 a(tri.a), e1 = glm::dvec3(tri.b) - a, e2 = glm::dvec3(tri.c) - a;
    glm::dvec3 p = glm::cross(d, e2);
    double det = glm::dot(e1, p);
    if (std::fabs(det) < 1e-18) return std::nullopt;
    double inv = 1.0 / det;
    glm::dvec3 s = o - a;
    double u = glm::dot(s, p) * inv;
    if (u < 0 || u > 1) return std::nullopt;
    glm::dvec3 q = glm::cross(s, e1);
    double v = glm::dot(d, q) * inv;
    if (v < 0 || u + v > 1) return std::nullopt;
    double t = glm::dot(e2, q) * inv;
    if (t <= 1e-9) return std::nullopt;
    front = det > 0;  // d points against the normal e1 x e2
    return t;
  }

  float x0_, z0_, cell_;
  int nx_, nz_;
  std::vector<std::vector<uint32_t>> bins_;
  std::vector<Tri> tris_;
};

}  // namespace oe::test
