// Polygon DEC: exterior derivatives on face sides and the lumped vertex areas, written straight
// into compressed columns.

#include "operators/polygon_dec.h"

#include "operators/column_assembly.h"

namespace geometrycentral {
namespace surface {

// Column v: −1 at the side leaving each corner at v, +1 at the side arriving there.
void assemblePolygonD0(const PolygonCorners& corners, Eigen::SparseMatrix<double>& d0) {
  assembleByColumns<double>(
      corners.nHalfedges, corners.nVertices,
      [&](size_t v, auto emit) {
        for (uint32_t k = corners.vertexStart[v]; k < corners.vertexStart[v + 1]; k++) {
          const size_t c = corners.vertexCorners[k], f = corners.face(c);
          const size_t arriving = c == corners.first(f) ? c + corners.degree(f) - 1 : c - 1;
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

// A serial scatter in face order, like the triangle mesh's dual areas: one pass over memory.
std::vector<double> polygonLumpedVertexAreas(const MeshView& m, const double* faceAreas) {
  std::vector<double> areas(m.nVertices, 0.);
  for (size_t f = 0; f < m.nFaces; f++) {
    const double share = faceAreas[f] / double(m.faceDegree(f));
    size_t h = m.fHalfedge[f];
    do {
      areas[m.heVertex[h]] += share;
      h = m.heNext[h];
    } while (h != m.fHalfedge[f]);
  }
  return areas;
}

} // namespace surface
} // namespace geometrycentral
