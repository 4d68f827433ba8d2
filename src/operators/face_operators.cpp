// F×F operators assembled on the face–edge pattern (see face_operators.h).

#include "operators/face_operators.h"

#include "operators/coupling_pattern.h"
#include "operators/edge_walks.h"

#include <utility>

namespace geometrycentral {
namespace surface {

void assembleFaceConnectionLaplacian(const MeshView& m, const Vector2* transportAcross,
                                     Eigen::SparseMatrix<std::complex<double>>& L) {
  using Complex = std::complex<double>;
  // One coupling per two-sided edge, between face(a) (side 0) and face(twin(a)).
  auto ends = [&](size_t e) {
    size_t a, b;
    if (!twoSidedEdge(m, e, a, b)) return std::make_pair(INVALID_IND, INVALID_IND);
    return std::make_pair(m.heFace[a], m.heFace[b]);
  };
  auto contribution = [&](size_t e, int side) {
    Vector2 t = transportAcross[m.edgeHalfedge(e)];
    // side 0: column face(a), row face(b), entry −T[a]; side 1: its conjugate.
    Complex aToB(t.x, t.y);
    return CouplingContribution<Complex>{Complex(1.), -(side == 0 ? aToB : std::conj(aToB))};
  };
  if (!m.implicitTwin) {
    assembleCoupledMatrix<Complex>(m.nFaces, m.nEdges, ends, contribution, L);
    return;
  }
  // Manifold: face f meets coupling e = h / 2 at each side h whose twin is interior, as side 0 when
  // h = 2e is e.halfedge(), so its incidence 2e + side is h itself.
  auto keysOf = [&](size_t f, auto push) {
    const size_t first = m.fHalfedge[f];
    size_t h = first;
    do {
      const size_t other = m.heFace[h ^ 1];
      if (other < m.nFaces) push((uint64_t(other) << 32) | h);
      h = m.heNext[h];
    } while (h != first);
  };
  assembleCoupledMatrixByColumn<Complex>(m.nFaces, m.nEdges, keysOf, contribution, L);
}

} // namespace surface
} // namespace geometrycentral
