// The opening example of the seed document (quantities.md), verbatim except for the std::tie
// typo in its std::tie line (fixed so that it compiles). Run it in a directory that holds spot.obj.
#include "geometrycentral/surface/vertex_position_geometry.h"
#include "geometrycentral/surface/meshio.h"
using namespace geometrycentral::surface;

#include <iostream>

int main() {
  // ---- begin seed example
// Load a mesh and geometry from file
std::unique_ptr<SurfaceMesh> mesh;
std::unique_ptr<VertexPositionGeometry> positionGeometry;
std::tie(mesh, positionGeometry) = readSurfaceMesh("spot.obj");

// For the sake of the example, use an interface type that offers
// only the quantities which we will actually use below.
IntrinsicGeometryInterface& geometry = *positionGeometry;

// populate the quantity
geometry.requireFaceAreas();

for(Face f : mesh->faces()) {

  // Managed array holding quantity
  double area = geometry.faceAreas[f];

  // Immediate computation, computes directly from 
  // input data without touching caches.
  // Generally discouraged but occasionally useful.
  area = positionGeometry->faceArea(f);
}
  // ---- end seed example
  std::cout << "spot.obj: " << mesh->nFaces() << " faces, total area " << geometry.faceAreas.toVector().sum()
            << std::endl;
  return 0;
}
