#pragma once
// The benchmark peer: VTK's vtkFlyingEdges3D (normals on) over an int8 sample grid. Compiled as
// C++17 in its own file, because VTK 9.1's headers do not compile as C++20.
#include <cstdint>
#include <memory>

namespace oe::bench {

class VtkFlyingEdgesPeer {
 public:
  // samples: nx * ny * nz values, x fastest, copied (as int8, or converted to float32 when asFloat).
  // The surface is at `iso`.
  VtkFlyingEdgesPeer(const int8_t* samples, int nx, int ny, int nz, double iso, bool asFloat);
  ~VtkFlyingEdgesPeer();
  static void setThreads(int n);  // vtkSMPTools::Initialize
  void run();                     // one full extraction
  long long triangles() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace oe::bench
