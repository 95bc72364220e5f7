#pragma once
// Numbering of a cube's corners and edges, shared by the Marching Cubes tables, the mesher and tests.
//   corner c (0..7) sits at offset (c & 1, (c >> 1) & 1, (c >> 2) & 1).
//   edge e (0..11) runs along axis a = e / 4 from edgeCorner0(e) to edgeCorner1(e); e % 4 = b0 + 2 * b1
//   where b0, b1 are the corner offsets on the two other axes, in increasing axis order.
namespace oe::cube {

constexpr int edgeAxis(int e) { return e >> 2; }

constexpr int edgeCorner0(int e) {
  int a = e >> 2, b0 = e & 1, b1 = (e >> 1) & 1;
  int u = a == 0 ? 1 : 0, v = a == 2 ? 1 : 2;  // the other two axes, increasing
  return (b0 << u) | (b1 << v);
}
constexpr int edgeCorner1(int e) { return edgeCorner0(e) | (1 << edgeAxis(e)); }

// The edge joining two corners that differ in exactly one axis.
constexpr int edgeBetween(int c0, int c1) {
  int lo = c0 < c1 ? c0 : c1, diff = c0 ^ c1;
  int a = diff == 1 ? 0 : diff == 2 ? 1 : 2;
  int u = a == 0 ? 1 : 0, v = a == 2 ? 1 : 2;
  return a * 4 + ((lo >> u) & 1) + 2 * ((lo >> v) & 1);
}

}  // namespace oe::cube
