#pragma once
// Shared declarations of the Python module `meshq._meshq` (python/src/*.cpp): the mesh and geometry
// handles Python holds, the error translation and the thread count applied around computes.

#include "geometrycentral/surface/edge_length_geometry.h"
#include "geometrycentral/surface/surface_mesh.h"
#include "geometrycentral/surface/vertex_position_geometry.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace meshq {
namespace python {

namespace py = pybind11;
namespace gcs = geometrycentral::surface;

// A mesh as Python holds it: shared by the Python Mesh object and every geometry built on it, so
// the mesh outlives its geometries whatever order Python frees them in.
struct MeshHandle {
  std::shared_ptr<gcs::SurfaceMesh> mesh;
  bool manifold = false; // a ManifoldSurfaceMesh (implicit twins, boundary loops, exterior halfedges)
  std::vector<size_t> cornerSlots; // the raw slot of the k-th corner, built on first use (immediate_bindings.cpp)
};

class BufferOwner;

// A geometry as Python holds it: the C++ geometry (VertexPositionGeometry or EdgeLengthGeometry), the
// mesh handle it lives on, the quantities Python keeps required, and the owners of the NumPy views
// handed out (see BufferOwner).
struct GeometryHandle {
  virtual ~GeometryHandle() = default; // polymorphic: pybind11 returns the most derived Python class

  std::shared_ptr<MeshHandle> mesh; // declared first: destroyed after the geometry
  std::unique_ptr<gcs::IntrinsicGeometryInterface> geometry;
  gcs::VertexPositionGeometry* embedded = nullptr; // non-null for a VertexPositionGeometry
  const void* inputBuffer = nullptr;               // inputVertexPositions / inputEdgeLengths: never reallocated
  std::set<std::string> requiredByPython;          // require keys ("FaceAreas", "DECOperators", ...)
  std::map<std::string, bool> leadingLive;         // per element kind: live elements are the leading slots

  // A member whose buffer NumPy views: the views' owner, and how to move the buffer out of the member.
  struct ViewedBuffer {
    BufferOwner* owner;
    std::function<std::shared_ptr<void>()> takeBuffer;
  };
  std::map<const void*, ViewedBuffer> owners; // member address -> its current buffer's owner

  // Moves every viewed buffer into its owner and leaves a copy in the member (before refresh / purge).
  void retireViewedBuffers();
};

// The base object of the NumPy arrays viewing one cached buffer: it holds a reference to the Python
// geometry (so the geometry, its mesh and the buffer outlive every view) and, once the buffer is
// retired, the buffer itself (so a view taken before refresh / purge keeps its values).
class BufferOwner {
public:
  BufferOwner(py::object geometryObject, GeometryHandle* handle, const void* member)
      : geometryObject_(std::move(geometryObject)), handle_(handle), member_(member) {}
  ~BufferOwner() {
    if (handle_ != nullptr) handle_->owners.erase(member_);
  }
  BufferOwner(const BufferOwner&) = delete;
  BufferOwner& operator=(const BufferOwner&) = delete;
  // Takes the buffer away from the geometry (`retired` holds it) and stops tracking the member.
  void retire(std::shared_ptr<void> retired) {
    retired_ = std::move(retired);
    handle_ = nullptr;
  }

private:
  py::object geometryObject_;
  GeometryHandle* handle_;
  const void* member_;
  std::shared_ptr<void> retired_;
};

// Translates meshq's exceptions into Python's built-in classes (registered once by the module).
void registerExceptionTranslation();
// Re-raises a C++ exception from reading `path` as FileNotFoundError / OSError / ValueError.
[[noreturn]] void raiseReadError(const std::string& path, const std::exception& error);

// The thread count Python asked for with set_num_threads (0: the library's default). OpenMP's count
// is per calling thread, so every compute applies it on the thread that runs it.
void applyPythonThreadCount();
int pythonThreadCount();
void setPythonThreadCount(int n);

void bindMesh(py::module_& m);
// A mesh from faces in CSR form (face f is indices[offsets[f]:offsets[f + 1]]); the mesh
// constructors' errors (out-of-range index, short face, non-manifold input for manifold) propagate.
std::shared_ptr<MeshHandle> buildMesh(py::array_t<int64_t, py::array::c_style | py::array::forcecast> offsets,
                                      py::array_t<int64_t, py::array::c_style | py::array::forcecast> indices,
                                      bool manifold);
void bindGeometry(py::module_& m);
// The immediate methods (edge_length(e), ...) of the geometry classes bindGeometry made.
void bindImmediates(py::module_& m);
// _tufted_laplacian (robust_bindings.cpp).
void bindRobustOperators(py::module_& m);

// A VertexPositionGeometry on `mesh` with positions (nV, 3) in vertex index order.
std::shared_ptr<GeometryHandle> makeVertexPositionGeometry(std::shared_ptr<MeshHandle> mesh,
                                                           py::array_t<double, py::array::c_style> positions);
// The handle of a geometry built by the C++ readers.
std::shared_ptr<GeometryHandle> adoptVertexPositionGeometry(std::shared_ptr<MeshHandle> mesh,
                                                            std::unique_ptr<gcs::VertexPositionGeometry> geometry);

} // namespace python
} // namespace meshq
