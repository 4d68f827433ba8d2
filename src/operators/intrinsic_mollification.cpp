// Intrinsic mollification (intrinsic_mollification.h).

#include "geometrycentral/surface/intrinsic_mollification.h"

#include "operators/intrinsic_length_checks.h"

#include <cmath>

namespace geometrycentral {
namespace surface {

void mollifyIntrinsic(SurfaceMesh& mesh, EdgeData<double>& edgeLengths, double relativeFactor) {
  checkFactor("mollifyIntrinsic", "relativeFactor", relativeFactor);
  checkEdgeLengths("mollifyIntrinsic", mesh, edgeLengths);
  if (mesh.nEdges() == 0) return;
  double sum = 0.;
  for (Edge e : mesh.edges()) sum += edgeLengths[e];
  mollifyIntrinsicAbsolute(mesh, edgeLengths, sum / static_cast<double>(mesh.nEdges()) * relativeFactor);
}

void mollifyIntrinsicAbsolute(SurfaceMesh& mesh, EdgeData<double>& edgeLengths, double absoluteFactor) {
  checkFactor("mollifyIntrinsicAbsolute", "absoluteFactor", absoluteFactor);
  checkEdgeLengths("mollifyIntrinsicAbsolute", mesh, edgeLengths);
  double eps = 0.;
  for (Halfedge h : mesh.interiorHalfedges()) {
    const double lA = edgeLengths[h.edge()], lB = edgeLengths[h.next().edge()],
                 lC = edgeLengths[h.next().next().edge()];
    eps = std::fmax(eps, lC - lA - lB + absoluteFactor);
  }
  for (Edge e : mesh.edges()) edgeLengths[e] += eps;
}

} // namespace surface
} // namespace geometrycentral
