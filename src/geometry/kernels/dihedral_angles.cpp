#include "geometry/kernels/dihedral_angles.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

void dihedralAnglesFromFaceNormals(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                                   double* dihedralAngles) {
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) {
    const size_t partner = dihedralPartnerHalfedge(m, e);
    if (partner == INVALID_IND) {
      dihedralAngles[e] = 0.;
      continue;
    }
    const size_t h = m.edgeHalfedge(e);
    dihedralAngles[e] = dihedralAngleBetween(faceNormals[m.heFace[h]], faceNormals[m.heFace[partner]],
                                             positions[m.tail(h)], positions[m.tip(h)]);
  }
}

} // namespace surface
} // namespace geometrycentral
