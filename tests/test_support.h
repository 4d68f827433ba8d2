#pragma once
// Shared test helpers: surfaces generated in memory (with their analytic parameters), access to
// the real meshes beside the repository, and the reference-value dumps in tests/data/reference.

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <exception>
#include <map>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

namespace meshq_test {

using geometrycentral::Vector3;
using geometrycentral::surface::ManifoldSurfaceMesh;
using geometrycentral::surface::SurfaceMesh;
using geometrycentral::surface::VertexPositionGeometry;

// A polygon soup: counter-clockwise faces (outward normals on closed surfaces) and positions.
struct TestMesh {
  std::vector<std::vector<size_t>> polygons;
  std::vector<Vector3> positions;
};

// ---- Generated surfaces.
TestMesh tetrahedron();                                  // regular-ish tet, 4 triangles
TestMesh cubeQuads();                                    // unit cube, 6 quads
TestMesh octahedron();                                   // unit octahedron
TestMesh icosahedron();                                  // unit-radius icosahedron
TestMesh icosphere(int subdivisions, double radius = 1.); // subdivided icosahedron projected to the sphere
TestMesh uvSphere(int nLatitude, int nLongitude, double radius = 1.); // triangles, poles as fans
TestMesh ellipsoid(int subdivisions, double a, double b, double c);   // icosphere scaled by (a, b, c)
// Torus with major radius R (tube centre) and minor radius r, nu × nv grid, triangulated if asked.
TestMesh torus(double R, double r, int nu, int nv, bool triangulate = true);
// Open cylinder of radius r and height h (axis z), nTheta × nZ grid of triangles; two boundary loops.
TestMesh cylinder(double r, double h, int nTheta, int nZ);
// Planar grid [0,1]² with nx × ny cells split into triangles (z = 0); one boundary loop.
TestMesh planarGrid(int nx, int ny);
// Same grid with z = height(x, y) (e.g. a saddle z = x² − y² over [−½, ½]²).
TestMesh heightField(int nx, int ny, double (*height)(double, double));
TestMesh planarQuadGrid(int nx, int ny);           // quads
TestMesh annulus(double rInner, double rOuter, int nTheta, int nR); // planar ring, two boundary loops
TestMesh mobiusStrip(int nAround, int nAcross);    // non-orientable, one boundary loop
TestMesh nonManifoldFan(int nFaces);               // nFaces >= 3 triangles sharing one edge
TestMesh bowtie();                                 // two triangles sharing only a vertex
TestMesh hourglass();                              // two closed cones (tet-like) sharing their apex
TestMesh flippedFaceTet();                         // tetrahedron with one face listed clockwise
TestMesh twoComponents();                          // a tetrahedron and a disjoint triangle
TestMesh singleTriangle();

// Mesh + geometry from a generated surface.
std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>> makeGeneral(const TestMesh& m);
std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>> makeManifold(const TestMesh& m);

// ---- Real meshes in ../shared/meshes (absent on some machines).
bool sharedMeshesAvailable();
std::string sharedMeshPath(const std::string& name);
// Use at the top of a test: prints a visible "skipped" line when the directory is missing.
#define MESHQ_REQUIRE_SHARED_MESHES()                                                                                  \
  do {                                                                                                                 \
    if (!meshq_test::sharedMeshesAvailable()) GTEST_SKIP() << "skipped: ../shared/meshes not found";                  \
  } while (false)

std::string testDataPath(const std::string& relative); // under tests/data

// The message of the std::exception thrown by f, or "" when nothing is thrown.
template <typename F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

} // namespace meshq_test
