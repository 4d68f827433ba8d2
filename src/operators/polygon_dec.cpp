// Polygon DEC: exterior derivatives on face sides and the lumped vertex areas.

#include "operators/polygon_dec.h"

#include "operators/polygon_face.h"

#include <vector>

namespace geometrycentral {
namespace surface {

Eigen::SparseMatrix<double> assemblePolygonD0(const MeshView& m) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(2 * m.nHalfedges);
  for (size_t f = 0; f < m.nFaces; f++) {
    size_t h = m.fHalfedge[f];
    do {
      triplets.emplace_back(h, m.tail(h), -1.);
      triplets.emplace_back(h, m.tip(h), 1.);
      h = m.heNext[h];
    } while (h != m.fHalfedge[f]);
  }
  Eigen::SparseMatrix<double> d0(m.nHalfedges, m.nVertices);
  d0.setFromTriplets(triplets.begin(), triplets.end());
  return d0;
}

Eigen::SparseMatrix<double> assemblePolygonD1(const MeshView& m) {
  std::vector<Eigen::Triplet<double>> triplets;
  triplets.reserve(m.nHalfedges);
  for (size_t f = 0; f < m.nFaces; f++) {
    size_t h = m.fHalfedge[f];
    do {
      triplets.emplace_back(f, h, 1.);
      h = m.heNext[h];
    } while (h != m.fHalfedge[f]);
  }
  Eigen::SparseMatrix<double> d1(m.nFaces, m.nHalfedges);
  d1.setFromTriplets(triplets.begin(), triplets.end());
  return d1;
}

Eigen::VectorXd polygonLumpedVertexAreas(const MeshView& m, const double* faceAreas) {
  Eigen::VectorXd areas = Eigen::VectorXd::Zero(m.nVertices);
  for (size_t f = 0; f < m.nFaces; f++) {
    const double share = faceAreas[f] / double(faceDegree(m, f));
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
