// Mesh + geometry factories.

#include "geometrycentral/surface/surface_mesh_factories.h"

#include <stdexcept>
#include <string>

namespace geometrycentral {
namespace surface {

namespace {

template <typename MeshT>
std::unique_ptr<VertexPositionGeometry> positionsOnMesh(MeshT& mesh, const std::vector<Vector3>& positions) {
  if (positions.size() < mesh.nVertices()) {
    throw std::runtime_error("the faces reference " + std::to_string(mesh.nVertices()) + " vertices but only " +
                             std::to_string(positions.size()) + " positions were given");
  }
  std::unique_ptr<VertexPositionGeometry> geometry(new VertexPositionGeometry(mesh));
  for (Vertex v : mesh.vertices()) geometry->inputVertexPositions[v] = positions[v.getIndex()];
  return geometry;
}

std::unique_ptr<CornerData<Vector2>> cornerParams(SurfaceMesh& mesh,
                                                  const std::vector<std::vector<Vector2>>& paramCoordinates) {
  std::unique_ptr<CornerData<Vector2>> params(new CornerData<Vector2>(mesh));
  if (paramCoordinates.size() != mesh.nFaces()) return params;
  for (Face f : mesh.faces()) {
    const std::vector<Vector2>& faceParams = paramCoordinates[f.getIndex()];
    size_t j = 0;
    for (Corner c : f.adjacentCorners()) {
      if (j < faceParams.size()) (*params)[c] = faceParams[j];
      j++;
    }
  }
  return params;
}

} // namespace

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
makeSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons, const std::vector<Vector3>& vertexPositions) {
  std::unique_ptr<SurfaceMesh> mesh(new SurfaceMesh(polygons));
  std::unique_ptr<VertexPositionGeometry> geometry = positionsOnMesh(*mesh, vertexPositions);
  return std::make_tuple(std::move(mesh), std::move(geometry));
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>>
makeManifoldSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                                   const std::vector<Vector3>& vertexPositions) {
  std::unique_ptr<ManifoldSurfaceMesh> mesh(new ManifoldSurfaceMesh(polygons));
  std::unique_ptr<VertexPositionGeometry> geometry = positionsOnMesh(*mesh, vertexPositions);
  return std::make_tuple(std::move(mesh), std::move(geometry));
}

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>, std::unique_ptr<CornerData<Vector2>>>
makeSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                           const std::vector<std::vector<std::tuple<size_t, size_t>>>& twins,
                           const std::vector<Vector3>& vertexPositions,
                           const std::vector<std::vector<Vector2>>& paramCoordinates) {
  std::unique_ptr<SurfaceMesh> mesh(new SurfaceMesh(polygons, twins));
  std::unique_ptr<VertexPositionGeometry> geometry = positionsOnMesh(*mesh, vertexPositions);
  std::unique_ptr<CornerData<Vector2>> params = cornerParams(*mesh, paramCoordinates);
  return std::make_tuple(std::move(mesh), std::move(geometry), std::move(params));
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>,
           std::unique_ptr<CornerData<Vector2>>>
makeManifoldSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                                   const std::vector<std::vector<std::tuple<size_t, size_t>>>& twins,
                                   const std::vector<Vector3>& vertexPositions,
                                   const std::vector<std::vector<Vector2>>& paramCoordinates) {
  std::unique_ptr<ManifoldSurfaceMesh> mesh(twins.empty() ? new ManifoldSurfaceMesh(polygons)
                                                          : new ManifoldSurfaceMesh(polygons, twins));
  std::unique_ptr<VertexPositionGeometry> geometry = positionsOnMesh(*mesh, vertexPositions);
  std::unique_ptr<CornerData<Vector2>> params = cornerParams(*mesh, paramCoordinates);
  return std::make_tuple(std::move(mesh), std::move(geometry), std::move(params));
}

std::tuple<std::unique_ptr<SurfaceMesh>, std::unique_ptr<VertexPositionGeometry>, std::unique_ptr<CornerData<Vector2>>>
makeParameterizedSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                                        const std::vector<Vector3>& vertexPositions,
                                        const std::vector<std::vector<Vector2>>& paramCoordinates) {
  return makeSurfaceMeshAndGeometry(polygons, {}, vertexPositions, paramCoordinates);
}

std::tuple<std::unique_ptr<ManifoldSurfaceMesh>, std::unique_ptr<VertexPositionGeometry>,
           std::unique_ptr<CornerData<Vector2>>>
makeParameterizedManifoldSurfaceMeshAndGeometry(const std::vector<std::vector<size_t>>& polygons,
                                                const std::vector<Vector3>& vertexPositions,
                                                const std::vector<std::vector<Vector2>>& paramCoordinates) {
  return makeManifoldSurfaceMeshAndGeometry(polygons, {}, vertexPositions, paramCoordinates);
}

} // namespace surface
} // namespace geometrycentral
