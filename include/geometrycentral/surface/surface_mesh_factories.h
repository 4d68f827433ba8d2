#pragma once
// One-call construction of a mesh and its vertex-position geometry. Positions are indexed by
// input vertex index; UVs (params[i][j] for corner j of face i, from f.halfedge()) are copied
// only when params has one entry per face.

#include "geometrycentral/surface/manifold_surface_mesh.h"
#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <Eigen/Core>

#include <memory>
#include <tuple>
#include <vector>

namespace geometrycentral {
namespace surface {

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
makeSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons, const std::vector<Vector3>& vertexPositions);

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
makeManifoldSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                                   const std::vector<Vector3>& vertexPositions);

// With optional twins (manifold only: a general mesh throws on non-empty twins) and corner UVs.
std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>, std::unique_ptr<CornerData<Vector2>>>
makeSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                           const std::vector<std::vector<std::tuple<size_t, size_t>>>& twins,
                           const std::vector<Vector3>& vertexPositions,
                           const std::vector<std::vector<Vector2>>& paramCoordinates);

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>,
           std::unique_ptr<CornerData<Vector2>>>
makeManifoldSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                                   const std::vector<std::vector<std::tuple<size_t, size_t>>>& twins,
                                   const std::vector<Vector3>& vertexPositions,
                                   const std::vector<std::vector<Vector2>>& paramCoordinates);

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>, std::unique_ptr<CornerData<Vector2>>>
makeParameterizedSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                                        const std::vector<Vector3>& vertexPositions,
                                        const std::vector<std::vector<Vector2>>& paramCoordinates);

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>,
           std::unique_ptr<CornerData<Vector2>>>
makeParameterizedManifoldSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                                                const std::vector<Vector3>& vertexPositions,
                                                const std::vector<std::vector<Vector2>>& paramCoordinates);

// V×3 positions and F×D faces (V first).
template <typename Scalar_V, typename Scalar_F>
std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
makeSurfaceMeshAndGeometry(const Eigen::MatrixBase<Scalar_V>& vMat, const Eigen::MatrixBase<Scalar_F>& fMat) {
  std::unique_ptr<SurfaceMesh> mesh(new SurfaceMesh(fMat));
  std::unique_ptr<VertexPositionGeometry> geometry(new VertexPositionGeometry(*mesh, vMat));
  return std::make_tuple(std::move(mesh), std::move(geometry));
}

template <typename Scalar_V, typename Scalar_F>
std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
makeManifoldSurfaceMeshAndGeometry(const Eigen::MatrixBase<Scalar_V>& vMat, const Eigen::MatrixBase<Scalar_F>& fMat) {
  std::unique_ptr<ManifoldSurfaceMesh> mesh(new ManifoldSurfaceMesh(fMat));
  std::unique_ptr<VertexPositionGeometry> geometry(new VertexPositionGeometry(*mesh, vMat));
  return std::make_tuple(std::move(mesh), std::move(geometry));
}

} // namespace surface
} // namespace geometrycentral
