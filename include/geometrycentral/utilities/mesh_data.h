#pragma once
// MeshData<E, T>: one value of type T per element of kind E (VertexData<T> = MeshData<Vertex, T>, ...).
//
// The buffer has one slot per raw index (size() = the mesh's capacity for E, not the element
// count). operator[](E) indexes by element; operator[](size_t) by raw slot, which equals the
// dense index only on a compressed mesh. toVector()/fromVector() convert to and from dense
// Eigen vectors in iteration order. A container detaches itself (size 0, no mesh) when its mesh
// is destroyed.

#include "geometrycentral/utilities/memory_advice.h"
#include "geometrycentral/utilities/utilities.h"

#include <Eigen/Core>

#include <cassert>
#include <cstddef>
#include <functional>
#include <list>
#include <string>
#include <stdexcept>
#include <type_traits>
#include <utility>
#include <vector>

namespace geometrycentral {

// Per-element-kind facts MeshData needs, specialised by each mesh type (surface_mesh.ipp).
template <typename E>
size_t nElements(const typename E::ParentMeshT* mesh);
template <typename E>
size_t elementCapacity(const typename E::ParentMeshT* mesh);
template <typename E>
size_t elementIndexSize(const typename E::ParentMeshT* mesh); // 1 + the largest raw index in use
template <typename E>
bool elementIsLive(const typename E::ParentMeshT* mesh, size_t rawIndex); // live data slot (corners: interior)
template <typename E>
std::string typeShortName(); // "v", "he", "c", "e", "f", "bl"
// The mesh's callback lists that keep a container of E valid under mutation.
template <typename E>
std::list<std::function<void(size_t)>>& getExpandCallbackList(typename E::ParentMeshT* mesh);
template <typename E>
std::list<std::function<void(const std::vector<size_t>&)>>& getPermuteCallbackList(typename E::ParentMeshT* mesh);

template <typename E, typename T>
class MeshData {
public:
  using ParentMeshT = typename E::ParentMeshT;
  using DATA_T = Eigen::Matrix<T, Eigen::Dynamic, 1>;
  using key_type = E;
  using mapped_type = T;
  using value_type = std::pair<E, T>;

  // Detached: size() = 0, getMesh() = nullptr.
  MeshData() {}
  // One slot per raw index, each holding `initVal` (the default: T() zero-initialised).
  MeshData(ParentMeshT& parentMesh) : MeshData(parentMesh, T()) {}
  MeshData(ParentMeshT& parentMesh, T initVal) : mesh(&parentMesh), defaultValue(initVal) {
    data.resize(elementCapacity<E>(mesh));
    prepareFreshMemory(data.data(), sizeof(T) * data.size());
    for (Eigen::Index i = 0; i < data.size(); i++) data[i] = defaultValue;
    registerWithMesh();
  }
  // meshq extension: one slot per raw index, left uninitialised (T must be trivially copyable),
  // for code that writes every slot next; saves a pass over fresh memory. defaultValue is T().
  struct Uninitialized {};
  MeshData(ParentMeshT& parentMesh, Uninitialized) : mesh(&parentMesh), defaultValue() {
    static_assert(std::is_trivially_copyable<T>::value, "MeshData::Uninitialized needs a trivially copyable T");
    data.resize(elementCapacity<E>(mesh));
    prepareFreshMemory(data.data(), sizeof(T) * data.size());
    registerWithMesh();
  }
  // Construct, then fromVector(vector).
  MeshData(ParentMeshT& parentMesh, const Eigen::Matrix<T, Eigen::Dynamic, 1>& vector) : MeshData(parentMesh) {
    fromVector(vector);
  }
  MeshData(ParentMeshT& parentMesh, const Eigen::Matrix<T, Eigen::Dynamic, 1>& vector,
           const MeshData<E, size_t>& indexer)
      : MeshData(parentMesh) {
    fromVector(vector, indexer);
  }

  // Copies are deep and register with the same mesh.
  MeshData(const MeshData& other) : mesh(other.mesh), defaultValue(other.defaultValue), data(other.data) {
    registerWithMesh();
  }
  MeshData(MeshData&& other) noexcept
      : mesh(other.mesh), defaultValue(std::move(other.defaultValue)), data(std::move(other.data)) {
    other.deregisterFromMesh();
    other.mesh = nullptr;
    other.data.resize(0);
    registerWithMesh();
  }
  MeshData& operator=(const MeshData& other) {
    if (this == &other) return *this;
    deregisterFromMesh();
    mesh = other.mesh;
    defaultValue = other.defaultValue;
    data = other.data;
    registerWithMesh();
    return *this;
  }
  MeshData& operator=(MeshData&& other) noexcept {
    if (this == &other) return *this;
    deregisterFromMesh();
    other.deregisterFromMesh();
    mesh = other.mesh;
    defaultValue = std::move(other.defaultValue);
    data = std::move(other.data);
    other.mesh = nullptr;
    other.data.resize(0);
    registerWithMesh();
    return *this;
  }
  ~MeshData() { deregisterFromMesh(); }

  T& operator[](E e) {
    assert(mesh != nullptr && "MeshData is not attached to a mesh");
    assert(e.getMesh() == mesh && "element belongs to another mesh");
    return data[e.getIndex()];
  }
  const T& operator[](E e) const {
    assert(mesh != nullptr && "MeshData is not attached to a mesh");
    assert(e.getMesh() == mesh && "element belongs to another mesh");
    return data[e.getIndex()];
  }
  // By raw slot.
  T& operator[](size_t i) { return data[i]; }
  const T& operator[](size_t i) const { return data[i]; }

  size_t size() const { return static_cast<size_t>(data.size()); }
  DATA_T& raw() { return data; }
  const DATA_T& raw() const { return data; }
  ParentMeshT* getMesh() const { return mesh; }

  // Sets every live element.
  void fill(T val) {
    for (size_t i = 0; i < size(); i++) {
      if (elementIsLive<E>(mesh, i)) data[i] = val;
    }
  }
  // Detaches from the mesh and empties; the default goes back to T().
  void clear() {
    deregisterFromMesh();
    mesh = nullptr;
    data.resize(0);
    defaultValue = T();
  }

  // Dense values of the live elements in iteration order.
  Eigen::Matrix<T, Eigen::Dynamic, 1> toVector() const {
    Eigen::Matrix<T, Eigen::Dynamic, 1> out(mesh ? nElements<E>(mesh) : 0);
    size_t j = 0;
    for (size_t i = 0; i < size(); i++) {
      if (elementIsLive<E>(mesh, i)) out[j++] = data[i];
    }
    return out;
  }
  // out[indexer[e]] = value, skipping elements whose index is INVALID_IND.
  Eigen::Matrix<T, Eigen::Dynamic, 1> toVector(const MeshData<E, size_t>& indexer) const {
    size_t count = 0;
    for (size_t i = 0; i < size(); i++) {
      if (elementIsLive<E>(mesh, i) && indexer[i] != INVALID_IND) count++;
    }
    Eigen::Matrix<T, Eigen::Dynamic, 1> out(count);
    for (size_t i = 0; i < size(); i++) {
      if (elementIsLive<E>(mesh, i) && indexer[i] != INVALID_IND) out[indexer[i]] = data[i];
    }
    return out;
  }
  // The inverse of toVector(); throws on a length mismatch.
  void fromVector(const Eigen::Matrix<T, Eigen::Dynamic, 1>& vector) {
    if (mesh == nullptr || static_cast<size_t>(vector.size()) != nElements<E>(mesh)) {
      throw std::runtime_error("MeshData::fromVector: vector has " + std::to_string(vector.size()) +
                               " entries, the mesh has " + std::to_string(mesh ? nElements<E>(mesh) : 0) +
                               " elements");
    }
    size_t j = 0;
    for (size_t i = 0; i < size(); i++) {
      if (elementIsLive<E>(mesh, i)) data[i] = vector[j++];
    }
  }
  void fromVector(const Eigen::Matrix<T, Eigen::Dynamic, 1>& vector, const MeshData<E, size_t>& indexer) {
    for (size_t i = 0; i < size(); i++) {
      if (elementIsLive<E>(mesh, i) && indexer[i] != INVALID_IND) data[i] = vector[indexer[i]];
    }
  }

  // The same values on another mesh with the same counts and index layout (raw copy).
  MeshData<E, T> reinterpretTo(ParentMeshT& targetMesh) const {
    assert(nElements<E>(&targetMesh) == nElements<E>(mesh) && "reinterpretTo: element counts differ");
    MeshData<E, T> out(targetMesh, defaultValue);
    size_t n = std::min(out.size(), size());
    for (size_t i = 0; i < n; i++) out.data[i] = data[i];
    return out;
  }

  // Existing values are untouched; only slots past the last live index take the new default.
  void setDefault(T newDefault) {
    defaultValue = newDefault;
    size_t firstUnused = mesh ? elementIndexSize<E>(mesh) : 0;
    for (size_t i = firstUnused; i < size(); i++) data[i] = defaultValue;
  }
  T getDefault() const { return defaultValue; }

protected:
  ParentMeshT* mesh = nullptr;
  T defaultValue = T();
  DATA_T data;

private:
  // Three callbacks on the mesh: expansion (new slots take the default; the buffer grows to the
  // element capacity, never shrinks), permutation at compress(), and the mesh's destruction
  // (detaches: size 0, no mesh).
  void registerWithMesh() {
    if (mesh == nullptr) return;
    auto& expandList = getExpandCallbackList<E>(mesh);
    expandList.push_front([this](size_t) {
      const Eigen::Index oldSize = data.size(), newSize = Eigen::Index(elementCapacity<E>(mesh));
      if (newSize <= oldSize) return;
      data.conservativeResize(newSize);
      for (Eigen::Index i = oldSize; i < newSize; i++) data[i] = defaultValue;
    });
    expandCallback = expandList.begin();
    auto& permuteList = getPermuteCallbackList<E>(mesh);
    permuteList.push_front([this](const std::vector<size_t>& newToOld) {
      DATA_T permuted(Eigen::Index(newToOld.size()));
      for (size_t i = 0; i < newToOld.size(); i++) {
        permuted[Eigen::Index(i)] = newToOld[i] == INVALID_IND ? defaultValue : data[Eigen::Index(newToOld[i])];
      }
      data.swap(permuted);
    });
    permuteCallback = permuteList.begin();
    mesh->meshDeleteCallbackList.push_front([this]() {
      mesh = nullptr;
      data.resize(0);
      registered = false;
    });
    deleteCallback = mesh->meshDeleteCallbackList.begin();
    registered = true;
  }
  void deregisterFromMesh() {
    if (mesh != nullptr && registered) {
      getExpandCallbackList<E>(mesh).erase(expandCallback);
      getPermuteCallbackList<E>(mesh).erase(permuteCallback);
      mesh->meshDeleteCallbackList.erase(deleteCallback);
    }
    registered = false;
  }
  std::list<std::function<void(size_t)>>::iterator expandCallback;
  std::list<std::function<void(const std::vector<size_t>&)>>::iterator permuteCallback;
  std::list<std::function<void()>>::iterator deleteCallback;
  bool registered = false;
};

// ---- Elementwise operators. Container–container (same mesh, else throws), container–scalar and
// scalar–container forms; the result type is MeshData<E, decltype(a op b)>, computed slot by slot.

namespace mesh_data_detail {
template <typename E, typename R, typename F>
MeshData<E, R> mapSlots(typename E::ParentMeshT* mesh, size_t n, F f) {
  if (mesh == nullptr) return MeshData<E, R>();
  MeshData<E, R> out(*mesh);
  for (size_t i = 0; i < n && i < out.size(); i++) out[i] = f(i);
  return out;
}
template <typename E, typename A, typename B>
void checkSameMesh(const MeshData<E, A>& a, const MeshData<E, B>& b) {
  if (a.getMesh() != b.getMesh()) throw std::runtime_error("MeshData operator: containers are on different meshes");
}
template <typename T>
struct IsMeshData : std::false_type {};
template <typename E, typename T>
struct IsMeshData<MeshData<E, T>> : std::true_type {};
} // namespace mesh_data_detail

#define MESHQ_MESHDATA_BINARY_OP(OP)                                                                                   \
  template <typename E, typename A, typename B>                                                                        \
  auto operator OP(const MeshData<E, A>& a, const MeshData<E, B>& b)                                                   \
      ->MeshData<E, decltype(std::declval<A>() OP std::declval<B>())> {                                               \
    using R = decltype(std::declval<A>() OP std::declval<B>());                                                        \
    mesh_data_detail::checkSameMesh(a, b);                                                                             \
    return mesh_data_detail::mapSlots<E, R>(a.getMesh(), a.size(), [&](size_t i) { return R(a[i] OP b[i]); });        \
  }                                                                                                                    \
  template <typename E, typename A, typename S,                                                                        \
            typename = std::enable_if_t<!mesh_data_detail::IsMeshData<S>::value>>                                      \
  auto operator OP(const MeshData<E, A>& a, const S& s)->MeshData<E, decltype(std::declval<A>() OP std::declval<S>())> { \
    using R = decltype(std::declval<A>() OP std::declval<S>());                                                        \
    return mesh_data_detail::mapSlots<E, R>(a.getMesh(), a.size(), [&](size_t i) { return R(a[i] OP s); });           \
  }                                                                                                                    \
  template <typename E, typename A, typename S,                                                                        \
            typename = std::enable_if_t<!mesh_data_detail::IsMeshData<S>::value>>                                      \
  auto operator OP(const S& s, const MeshData<E, A>& a)->MeshData<E, decltype(std::declval<S>() OP std::declval<A>())> { \
    using R = decltype(std::declval<S>() OP std::declval<A>());                                                        \
    return mesh_data_detail::mapSlots<E, R>(a.getMesh(), a.size(), [&](size_t i) { return R(s OP a[i]); });           \
  }

#define MESHQ_MESHDATA_COMPOUND_OP(OP, COMPOUND)                                                                       \
  MESHQ_MESHDATA_BINARY_OP(OP)                                                                                         \
  template <typename E, typename A, typename B>                                                                        \
  MeshData<E, A>& operator COMPOUND(MeshData<E, A>& a, const MeshData<E, B>& b) {                                      \
    mesh_data_detail::checkSameMesh(a, b);                                                                             \
    for (size_t i = 0; i < a.size(); i++) a[i] COMPOUND b[i];                                                          \
    return a;                                                                                                          \
  }                                                                                                                    \
  template <typename E, typename A, typename S,                                                                        \
            typename = std::enable_if_t<!mesh_data_detail::IsMeshData<S>::value>>                                      \
  MeshData<E, A>& operator COMPOUND(MeshData<E, A>& a, const S& s) {                                                   \
    for (size_t i = 0; i < a.size(); i++) a[i] COMPOUND s;                                                             \
    return a;                                                                                                          \
  }

MESHQ_MESHDATA_COMPOUND_OP(+, +=)
MESHQ_MESHDATA_COMPOUND_OP(-, -=)
MESHQ_MESHDATA_COMPOUND_OP(*, *=)
MESHQ_MESHDATA_COMPOUND_OP(/, /=)
MESHQ_MESHDATA_COMPOUND_OP(%, %=)
MESHQ_MESHDATA_COMPOUND_OP(&, &=)
MESHQ_MESHDATA_COMPOUND_OP(|, |=)
MESHQ_MESHDATA_COMPOUND_OP(^, ^=)
MESHQ_MESHDATA_COMPOUND_OP(<<, <<=)
MESHQ_MESHDATA_COMPOUND_OP(>>, >>=)
MESHQ_MESHDATA_BINARY_OP(&&)
MESHQ_MESHDATA_BINARY_OP(||)
#undef MESHQ_MESHDATA_COMPOUND_OP
#undef MESHQ_MESHDATA_BINARY_OP

#define MESHQ_MESHDATA_UNARY_OP(OP)                                                                                    \
  template <typename E, typename A>                                                                                    \
  auto operator OP(const MeshData<E, A>& a)->MeshData<E, decltype(OP std::declval<A>())> {                            \
    using R = decltype(OP std::declval<A>());                                                                          \
    return mesh_data_detail::mapSlots<E, R>(a.getMesh(), a.size(), [&](size_t i) { return R(OP a[i]); });             \
  }
MESHQ_MESHDATA_UNARY_OP(+)
MESHQ_MESHDATA_UNARY_OP(-)
MESHQ_MESHDATA_UNARY_OP(!)
MESHQ_MESHDATA_UNARY_OP(~)
#undef MESHQ_MESHDATA_UNARY_OP

} // namespace geometrycentral
