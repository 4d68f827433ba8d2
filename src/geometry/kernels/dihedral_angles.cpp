#include "geometry/kernels/dihedral_angles.h"
#include "utilities/parallel_for.h"

#include <algorithm>

namespace geometrycentral {
namespace surface {

void dihedralAnglesFromFaceNormals(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                                   double* dihedralAngles) {
  // A block's atan2 arguments first, then their atan2 in one call, straight into the output.
  constexpr size_t kBlock = 256;
  const size_t nBlocks = (m.nEdges + kBlock - 1) / kBlock;
  MESHQ_PARALLEL_FOR_BLOCKS(m.nEdges, kBlock)
  for (size_t b = 0; b < nBlocks; b++) {
    const size_t begin = b * kBlock, end = std::min(m.nEdges, begin + kBlock);
    double cosine[kBlock];
    for (size_t e = begin; e < end; e++) {
      const size_t partner = dihedralPartnerHalfedge(m, e);
      DihedralAngleTerms t{0., 1.};
      if (partner != INVALID_IND) {
        const size_t h = m.edgeHalfedge(e);
        t = dihedralAngleTermsBetween(faceNormals[m.heFace[h]], faceNormals[m.heFace[partner]], positions[m.tail(h)],
                                      positions[m.tip(h)]);
      }
      dihedralAngles[e] = t.sine;
      cosine[e - begin] = t.cosine;
    }
    atan2Array(dihedralAngles + begin, cosine, dihedralAngles + begin, end - begin);
  }
}

} // namespace surface
} // namespace geometrycentral
