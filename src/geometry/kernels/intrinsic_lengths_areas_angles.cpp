#include "geometry/kernels/intrinsic_lengths_areas_angles.h"
#include "utilities/parallel_for.h"

#include "geometry/kernels/triangle_from_lengths.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {

namespace {

// ½ cot of the angle opposite interior halfedge h = (i → j) in its triangle (i, j, k).
inline double halfCotanAt(const MeshView& m, const double* edgeLength, const double* faceArea, size_t h) {
  size_t hjk = m.heNext[h];
  size_t hki = m.heNext[hjk];
  return halfCotanFromLengths(edgeLength[m.edge(h)], edgeLength[m.edge(hjk)], edgeLength[m.edge(hki)],
                              faceArea[m.heFace[h]]);
}

} // namespace

void faceAreasFromLengths(const MeshView& m, const double* edgeLength, double* faceArea) {
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) {
    size_t h0 = m.fHalfedge[f];
    size_t h1 = m.heNext[h0];
    size_t h2 = m.heNext[h1];
    faceArea[f] = triangleAreaFromLengths(edgeLength[m.edge(h0)], edgeLength[m.edge(h1)], edgeLength[m.edge(h2)]);
  }
}

void cornerAnglesFromLengths(const MeshView& m, const double* edgeLength, double* cornerAngle) {
  // The corner of halfedge h = (i → j) in triangle (i, j, k) is at i, between sides ij and ki,
  // opposite jk.
  // A block's terms first, then their atan in one call.
  constexpr size_t kBlock = 256;
  const size_t nBlocks = (m.nHalfedges + kBlock - 1) / kBlock;
  MESHQ_PARALLEL_FOR_BLOCKS(m.nHalfedges, kBlock)
  for (size_t b = 0; b < nBlocks; b++) {
    const size_t begin = b * kBlock, end = std::min(m.nHalfedges, begin + kBlock);
    TriangleAngleTerms terms[kBlock];
    double halfAngleAtan[kBlock];
    for (size_t h = begin; h < end; h++) {
      TriangleAngleTerms& t = terms[h - begin];
      t = {-1., 0.}; // exterior halfedges: skipped below
      if (m.isInterior(h)) {
        size_t hOpposite = m.heNext[h];
        size_t hBefore = m.heNext[hOpposite];
        t = triangleAngleTermsFromLengths(edgeLength[m.edge(h)], edgeLength[m.edge(hBefore)],
                                          edgeLength[m.edge(hOpposite)]);
      }
      halfAngleAtan[h - begin] = t.halfAngleTangent;
    }
    atanArray(halfAngleAtan, halfAngleAtan, end - begin);
    for (size_t h = begin; h < end; h++) {
      if (m.isInterior(h)) cornerAngle[h] = triangleAngleFromTerms(terms[h - begin], halfAngleAtan[h - begin]);
    }
  }
}

void halfedgeCotanWeightsFromLengths(const MeshView& m, const double* edgeLength, const double* faceArea,
                                     double* halfedgeCotan) {
  MESHQ_PARALLEL_FOR(m.nHalfedges)
  for (size_t h = 0; h < m.nHalfedges; h++) {
    halfedgeCotan[h] = m.isInterior(h) ? halfCotanAt(m, edgeLength, faceArea, h) : 0.;
  }
}

void edgeCotanWeightsFromLengths(const MeshView& m, const double* edgeLength, const double* faceArea,
                                 double* edgeCotan) {
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) {
    size_t first = m.edgeHalfedge(e);
    double sum = 0.;
    size_t h = first;
    do {
      if (m.isInterior(h)) sum += halfCotanAt(m, edgeLength, faceArea, h);
      h = m.twin(h);
    } while (h != first);
    edgeCotan[e] = sum;
  }
}

} // namespace surface
} // namespace geometrycentral
