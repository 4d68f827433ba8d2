#include "geometry/kernels/tangent_bases.h"
#include "geometry/kernels/scale_safe.h"
#include "utilities/parallel_for.h"

namespace geometrycentral {
namespace surface {

void faceTangentBasesFromPositions(const MeshView& m, const Vector3* positions, const Vector3* faceNormals,
                                   TangentBasis3* bases) {
  MESHQ_PARALLEL_FOR(m.nFaces)
  for (size_t f = 0; f < m.nFaces; f++) {
    const size_t h = m.fHalfedge[f];
    const Vector3& n = faceNormals[f];
    const Vector3 basisX = unitScaleSafe((positions[m.tip(h)] - positions[m.tail(h)]).removeComponent(n));
    bases[f] = {{basisX, cross(n, basisX)}};
  }
}

namespace {

size_t previousHalfedge(const MeshView& m, size_t h) {
  size_t g = h;
  while (m.heNext[g] != h) g = m.heNext[g];
  return g;
}

// Rotating a vector u ⊥ n by −arg z about n: (x u − y (n × u)) / |z|.
Vector3 turnBack(const Vector3& u, const Vector3& n, const Vector2& z, double zNorm) {
  return (z.x / zNorm) * u - (z.y / zNorm) * cross(n, u);
}

} // namespace

// The sums of the X estimates are a serial scatter in halfedge order (sequential, the same order
// for any thread count), accumulated in X's slot, while Y's slot marks a vertex without a frame
// (undefined); then each vertex finishes its own basis.
void vertexTangentBasesFromVertexVectors(const MeshView& m, const Vector3* positions, const Vector3* vertexNormals,
                                         const Vector2* halfedgeVectorsInVertex, const double* cornerScaledAngles,
                                         TangentBasis3* bases) {
  for (size_t v = 0; v < m.nVertices; v++) bases[v] = {{Vector3::zero(), Vector3::zero()}};
  for (size_t h = 0; h < m.nHalfedges; h++) {
    const size_t v = m.tail(h);
    const Vector2& z = halfedgeVectorsInVertex[h];
    if (!z.isDefined()) {
      bases[v][1] = Vector3::undefined();
      continue;
    }
    const double r = z.norm();
    if (!(r > 0.)) continue;
    const Vector3& n = vertexNormals[v];
    const Vector3& pv = positions[v];
    bases[v][0] += turnBack((positions[m.tip(h)] - pv).removeComponent(n), n, z, r);
    if (m.implicitTwin) continue;
    const size_t entering = previousHalfedge(m, h);
    if (m.heSibling[entering] != entering) continue;
    // h's corner ends at a boundary edge pointing into v (general meshes).
    bases[v][0] += turnBack((positions[m.tail(entering)] - pv).removeComponent(n), n,
                            z * Vector2::fromAngle(cornerScaledAngles[h]), r);
  }
  MESHQ_PARALLEL_FOR(m.nVertices)
  for (size_t v = 0; v < m.nVertices; v++) {
    if (!bases[v][1].isDefined()) {
      bases[v] = vertexNormals[v].buildTangentBasis(); // no frame at v
      continue;
    }
    const Vector3 basisX = unitScaleSafe(bases[v][0]);
    bases[v] = {{basisX, cross(vertexNormals[v], basisX)}};
  }
}

} // namespace surface
} // namespace geometrycentral
