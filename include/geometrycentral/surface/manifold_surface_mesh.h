#pragma once
// ManifoldSurfaceMesh: an oriented manifold polygon mesh, possibly with boundary.
//
// Implicit-twin layout: twin(h) = h ^ 1, edge(h) = h / 2, e.halfedge() = 2e, orientation() = h even.
// Edges are numbered in order of first encounter (faces in order, sides in order); the side that
// creates edge e is halfedge 2e, its reverse 2e + 1 (exterior when no face claims it). Exterior
// halfedges form the boundary loops, which are numbered by scanning halfedges in index order.

#include "geometrycentral/surface/surface_mesh.h"

namespace geometrycentral {
namespace surface {

class ManifoldSurfaceMesh : public SurfaceMesh {
public:
  ManifoldSurfaceMesh(); // empty mesh
  // Builds from counter-clockwise polygons. Besides SurfaceMesh's checks, throws
  // std::runtime_error naming the elements on: a non-manifold edge (three or more faces), an
  // inconsistently oriented face, a non-orientable surface (Möbius strip), a vertex whose faces
  // form several fans (bowtie / hourglass) or that lies on the boundary twice.
  ManifoldSurfaceMesh(const std::vector<std::vector<size_t>>& polygons);
  // twins[f][s] = (g, r): side s of face f (from its vertex s to s + 1) is glued to side r of face
  // g; (INVALID_IND, INVALID_IND) marks a boundary side. Allows several edges between one pair of
  // vertices (Δ-complexes).
  ManifoldSurfaceMesh(const std::vector<std::vector<size_t>>& polygons,
                      const std::vector<std::vector<std::tuple<size_t, size_t>>>& twins);
  template <typename T>
  ManifoldSurfaceMesh(const Eigen::MatrixBase<T>& faces) : ManifoldSurfaceMesh(polygonsFromMatrix(faces)) {}
  // Internal: the readers' flat polygons (src/mesh/polygon_source.h), same checks and result.
  explicit ManifoldSurfaceMesh(const FlatPolygons& polygons);

  bool hasBoundary() override { return nBoundaryLoops() > 0; }

  std::unique_ptr<ManifoldSurfaceMesh> copy() const;
  std::unique_ptr<SurfaceMesh> copyToSurfaceMesh() const override;

private:
  // twinSide[s]: the side glued to side s (sides numbered face by face), or INVALID_IND. Taken by
  // value and reused as scratch, so construction holds one side-sized array less at its peak.
  template <typename Polygons>
  void buildFromTwinSides(const Polygons& polygons, size_t nVertices, std::vector<size_t> twinSide);
};

} // namespace surface
} // namespace geometrycentral
