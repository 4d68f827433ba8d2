#include "geometry/kernels/dihedral_angles.h"

namespace geometrycentral {
namespace surface {

void dihedralAnglesFromFaceNormals(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                                   double* dihedralAngles) {
#pragma omp parallel for schedule(static)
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
