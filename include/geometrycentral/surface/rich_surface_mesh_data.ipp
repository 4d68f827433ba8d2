#pragma once
// Template members of RichSurfaceMeshData (declared in rich_surface_mesh_data.h).

#include <algorithm>

namespace geometrycentral {
namespace surface {

// ---------------------------------------------------------------- RichSurfaceMeshData

// clang-format off
template <> inline const char* RichSurfaceMeshData::elementName<Vertex>()       { return "vertex"; }
template <> inline const char* RichSurfaceMeshData::elementName<Halfedge>()     { return "halfedge"; }
template <> inline const char* RichSurfaceMeshData::elementName<Corner>()       { return "corner"; }
template <> inline const char* RichSurfaceMeshData::elementName<Edge>()         { return "edge"; }
template <> inline const char* RichSurfaceMeshData::elementName<Face>()         { return "face"; }
template <> inline const char* RichSurfaceMeshData::elementName<BoundaryLoop>() { return "boundaryloop"; }
template <> inline const char* RichSurfaceMeshData::elementKindName<Vertex>()       { return "vertices"; }
template <> inline const char* RichSurfaceMeshData::elementKindName<Halfedge>()     { return "halfedges"; }
template <> inline const char* RichSurfaceMeshData::elementKindName<Corner>()       { return "corners"; }
template <> inline const char* RichSurfaceMeshData::elementKindName<Edge>()         { return "edges"; }
template <> inline const char* RichSurfaceMeshData::elementKindName<Face>()         { return "faces"; }
template <> inline const char* RichSurfaceMeshData::elementKindName<BoundaryLoop>() { return "boundary loops"; }
// clang-format on

// Live elements by increasing raw index: the mesh's iteration order, so the file's record order.
template <typename E>
std::vector<E> RichSurfaceMeshData::liveElements() const {
  std::vector<E> out;
  out.reserve(nElements<E>(mesh));
  const size_t n = elementIndexSize<E>(mesh);
  for (size_t i = 0; i < n; i++) {
    if (elementIsLive<E>(mesh, i)) out.push_back(E(mesh, i));
  }
  return out;
}

template <typename E, typename T>
MeshData<E, T> RichSurfaceMeshData::getElementProperty(std::string propertyName) {
  using Item = typename detail::PlyListItem<T>::type;
  static_assert(PlyTypeOf<Item>::exists, "RichSurfaceMeshData properties are PLY scalars (char, uchar, short, "
                                         "ushort, int, uint, float, double) or std::vectors of them");
  const std::vector<E> elements = liveElements<E>();
  const PlyElement& element = elementForRead(elementName<E>(), elementKindName<E>(), propertyName, elements.size());
  MeshData<E, T> result(*mesh);
  try {
    if constexpr (detail::PlyListItem<T>::isList) {
      std::vector<std::vector<Item>> raw = element.getListProperty<Item>(propertyName);
      for (size_t i = 0; i < elements.size(); i++) result[elements[i]] = T(raw[i].begin(), raw[i].end());
    } else {
      std::vector<T> raw = element.getProperty<T>(propertyName);
      for (size_t i = 0; i < elements.size(); i++) result[elements[i]] = raw[i];
    }
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(std::string("RichSurfaceMeshData: cannot read property '") + propertyName + "' of the " +
                             elementKindName<E>() + ": " + e.what());
  }
  return result;
}

template <typename E, typename T>
void RichSurfaceMeshData::addElementProperty(std::string propertyName, const MeshData<E, T>& data) {
  using Item = typename detail::PlyListItem<T>::type;
  static_assert(PlyTypeOf<Item>::exists, "RichSurfaceMeshData properties are PLY scalars (char, uchar, short, "
                                         "ushort, int, uint, float, double) or std::vectors of them");
  if (data.getMesh() != mesh) {
    throw std::runtime_error(std::string("RichSurfaceMeshData: property '") + propertyName + "' of the " +
                             elementKindName<E>() + " belongs to another mesh");
  }
  const std::vector<E> elements = liveElements<E>();
  PlyElement& element = elementForWrite(elementName<E>(), elements.size());
  if constexpr (detail::PlyListItem<T>::isList) {
    std::vector<std::vector<Item>> raw(elements.size());
    for (size_t i = 0; i < elements.size(); i++) raw[i].assign(data[elements[i]].begin(), data[elements[i]].end());
    element.addListProperty<Item>(propertyName, raw);
  } else {
    std::vector<T> raw(elements.size());
    for (size_t i = 0; i < elements.size(); i++) raw[i] = data[elements[i]];
    element.addProperty<T>(propertyName, raw);
  }
}

} // namespace surface
} // namespace geometrycentral
