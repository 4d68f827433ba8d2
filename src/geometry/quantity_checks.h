#pragma once
// Preconditions shared by the quantity kernels, with messages that name the quantity and element.

#include "mesh/mesh_view.h"

#include <stdexcept>
#include <string>

namespace geometrycentral {
namespace surface {

// Throws std::runtime_error("<quantity>: faces must be triangular (face f has degree d)") if face
// f is not a triangle.
inline void requireTriangularFace(const MeshView& m, size_t f, const char* quantity) {
  size_t h = m.fHalfedge[f];
  if (m.heNext[m.heNext[m.heNext[h]]] == h) return;
  throw std::runtime_error(std::string(quantity) + ": faces must be triangular (face " + std::to_string(f) +
                           " has degree " + std::to_string(m.faceDegree(f)) + ")");
}

// The same for every face; the message names the first non-triangular one.
inline void requireTriangular(const MeshView& m, const char* quantity) {
  if (m.allTriangles) return;
  for (size_t f = 0; f < m.nFaces; f++) requireTriangularFace(m, f, quantity);
}

// Throws unless the mesh is a ManifoldSurfaceMesh (for quantities defined only there).
inline void requireManifoldMesh(const MeshView& m, const char* quantity) {
  if (!m.implicitTwin) {
    throw std::runtime_error(std::string(quantity) + ": only defined on a ManifoldSurfaceMesh");
  }
}

} // namespace surface
} // namespace geometrycentral
