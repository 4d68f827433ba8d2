// The tufted Laplacian, the tufted cover on a SurfaceMesh, and the intrinsic Delaunay Laplacian
// (tufted_laplacian.h). buildTuftedLaplacian never copies the mesh: it reads the mesh's arrays into
// a triangle soup with its edges (operators/kernels/tufted_cover.h), builds the cover as arrays,
// flips them (operators/kernels/intrinsic_delaunay_flips.h) and assembles L and M from them.

#include "geometrycentral/surface/tufted_laplacian.h"

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/intrinsic_mollification.h"
#include "geometrycentral/surface/simple_idt.h"
#include "mesh/mesh_view.h"
#include "operators/edge_walks.h"
#include "operators/intrinsic_length_checks.h"
#include "operators/kernels/intrinsic_delaunay_flips.h"
#include "operators/kernels/tufted_cover.h"
#include "utilities/fresh_buffer.h"
#include "utilities/parallel_for.h"

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace geometrycentral {
namespace surface {

namespace {

// The fan triangulation of every face, its sides grouped by original edge (mesh edges first, in
// edge order, each with its interior halfedges in sibling order from e.halfedge(); then the
// diagonals, face by face), and the edge lengths from the positions.
TriangleSoupEdges soupFromMesh(const MeshView& m, const Vector3* positions) {
  const size_t nFaces = m.nFaces, nMeshEdges = m.nEdges;
  // Triangles and diagonals before each face.
  std::vector<size_t> triangleStart(nFaces + 1, 0);
  for (size_t f = 0; f < nFaces; f++) triangleStart[f + 1] = triangleStart[f] + m.faceDegree(f) - 2;
  const size_t nTriangles = triangleStart[nFaces];
  const size_t nDiagonals = nTriangles - nFaces; // Σ (d − 3)
  if (6 * nTriangles >= (size_t(1) << 31)) {
    throw std::runtime_error("buildTuftedLaplacian: the tufted cover of " + std::to_string(nTriangles) +
                             " triangles exceeds 2^31 halfedges");
  }
  TriangleSoupEdges soup;
  soup.nVertices = m.nVertices;
  soup.nTriangles = nTriangles;
  soup.nEdges = nMeshEdges + nDiagonals;
  soup.corners = allocateFresh<uint32_t>(3 * nTriangles);
  soup.edgeTail = allocateFresh<uint32_t>(soup.nEdges);
  soup.edgeLengths = allocateFresh<double>(soup.nEdges);
  soup.sideStart = allocateFresh<uint32_t>(soup.nEdges + 1);
  soup.sides = allocateFresh<uint32_t>(3 * nTriangles);
  FreshBuffer<uint32_t> halfedgeSide = allocateFresh<uint32_t>(m.nHalfedges); // interior halfedges only

  // Corners and the side code of every interior halfedge: for the fan (v0, v_i, v_{i+1}),
  // i = 1 .. d − 2, of a face with sides h_0 .. h_{d−1}, h_0 is side 0 of the first triangle, h_i
  // side 1 of triangle i and h_{d−1} side 2 of the last.
  MESHQ_PARALLEL_FOR(nFaces)
  for (size_t f = 0; f < nFaces; f++) {
    const size_t h0 = m.fHalfedge[f], v0 = m.heVertex[h0], first = triangleStart[f];
    const size_t last = triangleStart[f + 1] - 1;
    size_t h = m.heNext[h0];
    halfedgeSide[h0] = static_cast<uint32_t>(3 * first);
    for (size_t t = first; t <= last; t++) {
      soup.corners[3 * t] = static_cast<uint32_t>(v0);
      soup.corners[3 * t + 1] = static_cast<uint32_t>(m.heVertex[h]);
      halfedgeSide[h] = static_cast<uint32_t>(3 * t + 1);
      h = m.heNext[h];
      soup.corners[3 * t + 2] = static_cast<uint32_t>(m.heVertex[h]);
    }
    halfedgeSide[h] = static_cast<uint32_t>(3 * last + 2); // h_{d−1}
  }

  // Side lists: mesh edges (their interior halfedges), then two sides per diagonal.
  auto forEachSide = [&](size_t e, auto body) { forEachInteriorHalfedgeOfEdge(m, e, body); };
  uint32_t* start = soup.sideStart.get();
  start[0] = 0;
  for (size_t e = 0; e < nMeshEdges; e++) {
    uint32_t count = 0;
    forEachSide(e, [&](size_t) { count++; });
    start[e + 1] = start[e] + count;
  }
  for (size_t j = 0; j < nDiagonals; j++) start[nMeshEdges + j + 1] = start[nMeshEdges + j] + 2;
  MESHQ_PARALLEL_FOR(nMeshEdges)
  for (size_t e = 0; e < nMeshEdges; e++) {
    uint32_t pos = start[e];
    forEachSide(e, [&](size_t h) { soup.sides[pos++] = halfedgeSide[h]; });
    const size_t h = m.edgeHalfedge(e), a = m.tail(h), b = m.tip(h);
    soup.edgeTail[e] = static_cast<uint32_t>(a);
    soup.edgeLengths[e] = norm(positions[b] - positions[a]);
  }
  // Diagonal (v0, v_{i+1}) of a face, i = 1 .. d − 3: side 2 of its triangle i, side 0 of i + 1.
  MESHQ_PARALLEL_FOR(nFaces)
  for (size_t f = 0; f < nFaces; f++) {
    const size_t first = triangleStart[f], last = triangleStart[f + 1] - 1;
    for (size_t t = first; t < last; t++) {
      const size_t j = nMeshEdges + (t - f); // diagonals before face f: first − f
      const uint32_t v0 = soup.corners[3 * t], vi = soup.corners[3 * t + 2];
      soup.sides[start[j]] = static_cast<uint32_t>(3 * t + 2);
      soup.sides[start[j] + 1] = static_cast<uint32_t>(3 * (t + 1));
      soup.edgeTail[j] = v0;
      soup.edgeLengths[j] = norm(positions[vi] - positions[v0]);
    }
  }
  return soup;
}

} // namespace

std::tuple<SparseMatrix<double>, SparseMatrix<double>>
buildTuftedLaplacian(SurfaceMesh& mesh, EmbeddedGeometryInterface& geom, double relativeMollificationFactor) {
  const char* call = "buildTuftedLaplacian";
  checkFactor(call, "relativeMollificationFactor", relativeMollificationFactor);
  geom.requireVertexPositions();
  // Kernels read compressed meshes; an edited mesh is read through a compressed copy.
  SurfaceMesh* work = &mesh;
  std::unique_ptr<SurfaceMesh> compact;
  std::unique_ptr<VertexData<Vector3>> compactPositions;
  const VertexData<Vector3>* positions = &geom.vertexPositions;
  if (!mesh.isCompressed()) {
    compact = mesh.copyToSurfaceMesh();
    compactPositions.reset(new VertexData<Vector3>(*compact));
    compactPositions->raw() = geom.vertexPositions.raw();
    compact->compress();
    work = compact.get();
    positions = compactPositions.get();
  }
  for (Vertex v : work->vertices()) {
    const Vector3 p = (*positions)[v];
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      throw std::invalid_argument(std::string(call) + ": vertex v" + std::to_string(v.getIndex()) +
                                  " has a non-finite position");
    }
  }

  SparseMatrix<double> L, M;
  {
    const MeshView m(*work);
    TuftedCoverArrays cover;
    {
      TriangleSoupEdges soup = soupFromMesh(m, positions->raw().data());
      sortSidesAroundEdges(soup, positions->raw().data());
      if (relativeMollificationFactor > 0.) mollifySoupLengths(soup, relativeMollificationFactor);
      cover = buildTuftedCoverArrays(soup);
    }
    ImplicitTwinTopology topology{cover.next.get(), cover.tail.get()};
    flipToDelaunayArrays(topology, cover.lengths.get(), cover.nEdges, DelaunayTest::Euclidean, 1e-6);
    // The cover has twice the input's area: halve both matrices (as the reference does).
    assembleClosedTriangulationOperators(cover.next.get(), cover.tail.get(), cover.lengths.get(), cover.nEdges,
                                         m.nVertices, 0.5, L, M);
  }
  return std::make_tuple(std::move(L), std::move(M));
}

void buildIntrinsicTuftedCover(SurfaceMesh& mesh, EdgeData<double>& edgeLengths, EmbeddedGeometryInterface* posGeom) {
  const char* call = "buildIntrinsicTuftedCover";
  if (mesh.usesImplicitTwin()) {
    throw std::invalid_argument(
        std::string(call) + ": needs a general SurfaceMesh (the cover doubles every face; use copyToSurfaceMesh())");
  }
  checkEdgeLengths(call, mesh, edgeLengths);
  if (posGeom) posGeom->requireVertexPositions();

  // Two sheets per face: the face (front) and its duplicate reversed (back).
  std::vector<Face> originalFaces;
  for (Face f : mesh.faces()) originalFaces.push_back(f);
  std::vector<Edge> originalEdges;
  for (Edge e : mesh.edges()) originalEdges.push_back(e);
  HalfedgeData<Halfedge> otherSheet(mesh);
  FaceData<char> isFront(mesh, 0);
  for (Face f : originalFaces) isFront[f] = 1;
  for (Face front : originalFaces) {
    const Face back = mesh.duplicateFace(front);
    Halfedge hf = front.halfedge(), hb = back.halfedge();
    do {
      otherSheet[hf] = hb;
      otherSheet[hb] = hf;
      hf = hf.next();
      hb = hb.next();
    } while (hf != front.halfedge());
    mesh.invertOrientation(back);
  }

  // Around each original edge, glue the sheet of face i running against e.halfedge() to the sheet
  // of face i + 1 running along it (tufted_cover.h), each pair on an edge of its own.
  std::vector<Halfedge> sides;
  std::vector<double> angles;
  for (Edge e : originalEdges) {
    sides.clear();
    for (Halfedge h : e.adjacentHalfedges()) {
      if (isFront[h.face()]) sides.push_back(h);
    }
    if (posGeom) {
      const Vector3 pTail = posGeom->vertexPositions[e.halfedge().tailVertex()];
      const Vector3 pTip = posGeom->vertexPositions[e.halfedge().tipVertex()];
      const std::array<Vector3, 2> basis = (pTip - pTail).buildTangentBasis();
      angles.clear();
      for (Halfedge h : sides) {
        angles.push_back(tuftedGluingAngle(pTail, basis, posGeom->vertexPositions[h.next().tipVertex()]));
      }
      sortByDecreasingGluingAngle(sides, angles);
    }
    Halfedge current = sides.front();
    if (current.orientation()) current = otherSheet[current];
    for (size_t i = 0; i < sides.size(); i++) {
      Halfedge following = sides[(i + 1) % sides.size()];
      if (current.orientation() == following.orientation()) following = otherSheet[following];
      const Edge glued = mesh.separateToNewEdge(current, following);
      edgeLengths[glued] = edgeLengths[e];
      current = otherSheet[following];
    }
  }
}

std::tuple<SparseMatrix<double>, SparseMatrix<double>>
buildIntrinsicDelaunayLaplacian(SurfaceMesh& mesh, IntrinsicGeometryInterface& geom,
                                double relativeMollificationFactor) {
  checkFactor("buildIntrinsicDelaunayLaplacian", "relativeMollificationFactor", relativeMollificationFactor);
  geom.requireEdgeLengths();
  std::unique_ptr<SurfaceMesh> copy = mesh.copy(); // same raw indices, same dynamic type
  EdgeData<double> lengths(*copy);
  lengths.raw() = geom.edgeLengths.raw();
  if (relativeMollificationFactor > 0.) mollifyIntrinsic(*copy, lengths, relativeMollificationFactor);
  flipToDelaunay(*copy, lengths);
  EdgeLengthGeometry intrinsic(*copy, lengths);
  intrinsic.requireCotanLaplacian();
  intrinsic.requireVertexLumpedMassMatrix();
  return std::make_tuple(intrinsic.cotanLaplacian, intrinsic.vertexLumpedMassMatrix);
}

} // namespace surface
} // namespace geometrycentral
