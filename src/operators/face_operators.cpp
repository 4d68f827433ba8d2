// F×F operators assembled on the face–edge pattern (see face_operators.h).

#include "operators/face_operators.h"

#include "operators/coupling_pattern.h"
#include "operators/edge_walks.h"

#include <vector>

namespace geometrycentral {
namespace surface {

Eigen::SparseMatrix<std::complex<double>> assembleFaceConnectionLaplacian(const MeshView& m,
                                                                        const Vector2* transportAcross) {
  using Complex = std::complex<double>;
  // One coupling per two-sided edge, between face(a) (side 0) and face(twin(a)).
  std::vector<size_t> ends(2 * m.nEdges);
#pragma omp parallel for schedule(static)
  for (size_t e = 0; e < m.nEdges; e++) {
    size_t a, b;
    bool twoSided = twoSidedEdge(m, e, a, b);
    ends[2 * e] = twoSided ? m.heFace[a] : INVALID_IND;
    ends[2 * e + 1] = twoSided ? m.heFace[b] : INVALID_IND;
  }
  return CouplingPattern(m.nFaces, ends).assemble<Complex>([&](size_t e, int side) {
    Vector2 t = transportAcross[m.edgeHalfedge(e)];
    // side 0: column face(a), row face(b), entry −T[a]; side 1: its conjugate.
    Complex aToB(t.x, t.y);
    return CouplingContribution<Complex>{Complex(1.), -(side == 0 ? aToB : std::conj(aToB))};
  });
}

} // namespace surface
} // namespace geometrycentral
