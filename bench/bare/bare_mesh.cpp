#include "bare/bare_mesh.h"

#include <stdexcept>

namespace bench {

BareMesh makeBareMesh(SurfaceMesh& mesh, const VertexData<Vector3>& positions) {
  if (!mesh.usesImplicitTwin() || !mesh.isTriangular()) {
    throw std::runtime_error("bare baselines need a triangular ManifoldSurfaceMesh");
  }
  BareMesh m;
  m.nVertices = static_cast<int>(mesh.nVertices());
  m.nHalfedges = static_cast<int>(mesh.nHalfedges());
  m.nEdges = static_cast<int>(mesh.nEdges());
  m.nFaces = static_cast<int>(mesh.nFaces());
  m.nBoundaryLoops = static_cast<int>(mesh.nBoundaryLoops());
  m.position.resize(3 * m.nVertices);
  m.vertexHalfedge.resize(m.nVertices);
  m.vertexOnBoundary.resize(m.nVertices);
  for (Vertex v : mesh.vertices()) {
    size_t i = v.getIndex();
    Vector3 p = positions[v];
    m.position[3 * i] = p.x;
    m.position[3 * i + 1] = p.y;
    m.position[3 * i + 2] = p.z;
    m.vertexHalfedge[i] = static_cast<int>(v.halfedge().getIndex());
    m.vertexOnBoundary[i] = v.isBoundary();
  }
  m.next.resize(m.nHalfedges);
  m.vertex.resize(m.nHalfedges);
  m.face.resize(m.nHalfedges);
  for (Halfedge h : mesh.halfedges()) {
    size_t i = h.getIndex();
    m.next[i] = static_cast<int>(h.next().getIndex());
    m.vertex[i] = static_cast<int>(h.vertex().getIndex());
    m.face[i] = h.isInterior() ? static_cast<int>(h.face().getIndex()) : -1;
  }
  m.faceHalfedge.resize(3 * m.nFaces);
  m.faceVertex.resize(3 * m.nFaces);
  for (Face f : mesh.faces()) {
    int h = static_cast<int>(f.halfedge().getIndex());
    for (int k = 0; k < 3; k++, h = m.next[h]) {
      m.faceHalfedge[3 * f.getIndex() + k] = h;
      m.faceVertex[3 * f.getIndex() + k] = m.vertex[h];
    }
  }
  return m;
}

} // namespace bench
