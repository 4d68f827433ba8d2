// Polygon DEC: exterior derivatives on face sides and the lumped vertex areas, written straight
// into compressed columns.

#include "operators/polygon_dec.h"

#include "operators/polygon_face_blocks.h"

namespace geometrycentral {
namespace surface {

// Column v: −1 at the side leaving each corner at v, +1 at the side arriving there.
void assemblePolygonD0(const MeshView& m, Eigen::SparseMatrix<double>& d0) {
  const PolygonCorners corners(m);
  assembleByColumns<double>(
      m.nHalfedges, m.nVertices,
      [&](size_t v, auto emit) {
        for (uint32_t k = corners.vertexStart[v]; k < corners.vertexStart[v + 1]; k++) {
          const uint32_t c = corners.vertexCorners[k], f = corners.cornerFace[c];
          const uint32_t arriving = c == corners.faceStart[f] ? corners.faceStart[f + 1] - 1 : c - 1;
          emit(corners.cornerHalfedge[c], -1.);
          emit(corners.cornerHalfedge[arriving], 1.);
        }
      },
      d0);
}

void assemblePolygonD1(const MeshView& m, Eigen::SparseMatrix<double>& d1) {
  assembleByColumns<double>(
      m.nFaces, m.nHalfedges,
      [&](size_t h, auto emit) {
        if (m.isInterior(h)) emit(m.heFace[h], 1.);
      },
      d1);
}

// Summed in face order at each vertex, so the result does not depend on the thread count.
std::vector<double> polygonLumpedVertexAreas(const MeshView& m, const double* faceAreas) {
  const PolygonCorners corners(m);
  std::vector<double> areas(m.nVertices);
  MESHQ_PARALLEL_FOR(m.nVertices)
  for (size_t v = 0; v < m.nVertices; v++) {
    double sum = 0.;
    for (uint32_t k = corners.vertexStart[v]; k < corners.vertexStart[v + 1]; k++) {
      const uint32_t f = corners.cornerFace[corners.vertexCorners[k]];
      sum += faceAreas[f] / double(corners.degree(f));
    }
    areas[v] = sum;
  }
  return areas;
}

} // namespace surface
} // namespace geometrycentral
