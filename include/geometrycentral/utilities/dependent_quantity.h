#pragma once
// The managed cache behind every geometry quantity.
//
// Each quantity is a node {compute function, computed flag, require count, clearable flag}
// registered, in declaration order, in its geometry's list. require() counts a user and computes
// on demand; ensureHave() computes a dependency without counting it; unrequire() below zero
// throws std::logic_error. All cache operations of one geometry share one recursive mutex, so
// several threads may require quantities and read computed ones concurrently.
//
// Failure: a compute function that throws leaves its node as it was — not computed, its require
// count unchanged (require() counts only a successful compute), its buffer the one it held
// before (restored, see DependentQuantityD) — and the exception propagates. Dependencies that it
// computed with ensureHave() on the way stay computed; their counts were never raised. The
// geometry's refreshQuantities() recomputes every required quantity even when one of them
// throws, then rethrows the first exception (in declaration order).

#include <Eigen/SparseCore>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace geometrycentral {

template <typename E, typename T>
class MeshData;

// On a mesh with dead elements (edited, not compressed) a geometry computes each quantity on a
// compressed copy of the mesh and carries the result back: CompactMeshMaps holds, per element
// kind, the edited mesh's raw index of each of the copy's elements (base_geometry_interface.h).
struct CompactMeshMaps;
// Sets `mine` to `compact` carried back to the edited mesh: MeshData slot by slot through the
// maps (dead slots take the container default), matrices and scalars as they are (they are
// indexed densely already).
template <typename E, typename T>
void adoptBuffer(MeshData<E, T>& mine, const MeshData<E, T>& compact, const CompactMeshMaps& maps);
template <typename T>
void adoptBuffer(Eigen::SparseMatrix<T>& mine, const Eigen::SparseMatrix<T>& compact, const CompactMeshMaps&) {
  mine = compact;
}
inline void adoptBuffer(double& mine, const double& compact, const CompactMeshMaps&) { mine = compact; }
template <typename T>
void adoptBuffer(std::shared_ptr<T>& mine, const std::shared_ptr<T>& compact, const CompactMeshMaps&) {
  mine = compact;
}

class DependentQuantity {
public:
  DependentQuantity(std::function<void()> evaluate, std::function<void()> clear,
                    std::vector<DependentQuantity*>& registry, std::recursive_mutex& mutex)
      : evaluateFunc(std::move(evaluate)), clearFunc(std::move(clear)), cacheMutex(&mutex) {
    registry.push_back(this);
  }
  virtual ~DependentQuantity() = default;
  DependentQuantity(const DependentQuantity&) = delete;
  DependentQuantity& operator=(const DependentQuantity&) = delete;

  // Computes the quantity if it is not computed, without counting a user. If the compute
  // function throws, the node stays not computed and the exception propagates.
  void ensureHave() {
    if (computed) return; // fast path for readers of an already-computed quantity
    std::lock_guard<std::recursive_mutex> lock(*cacheMutex);
    if (!computed) {
      evaluate();
      computed = true;
    }
  }
  // Computes on demand and counts a user; a compute that throws counts nothing. The lock is held
  // from the compute to the count, so a concurrent purge cannot free the buffer in between.
  void require() {
    std::lock_guard<std::recursive_mutex> lock(*cacheMutex);
    ensureHave();
    requireCount++;
  }
  void unrequire() {
    std::lock_guard<std::recursive_mutex> lock(*cacheMutex);
    if (requireCount <= 0) throw std::logic_error("quantity unrequired more often than it was required");
    requireCount--;
  }
  // Frees the buffer if no user holds it (double scalars are left as they are).
  void clearIfNotRequired() {
    if (requireCount <= 0 && clearable && computed) {
      clearFunc();
      computed = false;
    }
  }

  std::function<void()> evaluateFunc;
  std::function<void()> clearFunc;
  // Runs the compute function; DependentQuantityD restores the buffer when it throws.
  virtual void evaluate() { evaluateFunc(); }
  // Takes the value of the same quantity of a geometry on the compressed copy (see adoptBuffer).
  virtual void adoptFrom(const DependentQuantity& compact, const CompactMeshMaps& maps) = 0;
  std::recursive_mutex* cacheMutex;
  std::atomic<bool> computed{false};
  int requireCount = 0;
  bool clearable = true;
};

// Empties a quantity's buffer.
template <typename E, typename T>
void clearQuantityBuffer(MeshData<E, T>& data) {
  data.clear();
}
template <typename T>
void clearQuantityBuffer(Eigen::SparseMatrix<T>& matrix) {
  matrix = Eigen::SparseMatrix<T>();
}
inline void clearQuantityBuffer(double&) {}
template <typename T>
void clearQuantityBuffer(std::shared_ptr<T>& pointer) {
  pointer.reset();
}

// Exchanges two buffers without copying their contents (Eigen 3.4 sparse matrices have no move,
// so they swap their storage).
template <typename D>
void swapQuantityBuffers(D& a, D& b) {
  std::swap(a, b);
}
template <typename T>
void swapQuantityBuffers(Eigen::SparseMatrix<T>& a, Eigen::SparseMatrix<T>& b) {
  a.swap(b);
}

// A node that owns the clearing of one buffer of type D.
//
// evaluate() swaps the old buffer aside (a few pointers, not a copy) while the compute function
// runs and swaps it back if that throws, so a failed compute leaves the buffer exactly as it
// was. On success the old buffer is freed when the compute returns; a recompute (after
// refreshQuantities()) therefore assembles into fresh storage rather than the old one. An input
// quantity (not clearable: the positions or lengths, whose compute function is a no-op that keeps
// the buffer) is left in place.
template <typename D>
class DependentQuantityD : public DependentQuantity {
public:
  DependentQuantityD(D* buffer, std::function<void()> evaluate, std::vector<DependentQuantity*>& registry,
                     std::recursive_mutex& mutex)
      : DependentQuantity(std::move(evaluate), [buffer]() { clearQuantityBuffer(*buffer); }, registry, mutex),
        dataBuffer(buffer) {}
  D* dataBuffer;

  void adoptFrom(const DependentQuantity& compact, const CompactMeshMaps& maps) override {
    adoptBuffer(*dataBuffer, *static_cast<const DependentQuantityD<D>&>(compact).dataBuffer, maps);
  }

  void evaluate() override {
    if (!clearable) {
      evaluateFunc();
      return;
    }
    D previous{};
    swapQuantityBuffers(previous, *dataBuffer);
    try {
      evaluateFunc();
    } catch (...) {
      swapQuantityBuffers(previous, *dataBuffer);
      throw;
    }
  }
};

// A node that computes several buffers of one type at once (the DEC operator groups); clearing
// empties them all.
template <typename D>
class DependentQuantityGroup : public DependentQuantity {
public:
  DependentQuantityGroup(std::vector<D*> buffers, std::function<void()> evaluate,
                         std::vector<DependentQuantity*>& registry, std::recursive_mutex& mutex)
      : DependentQuantity(
            std::move(evaluate),
            [this]() {
              for (D* b : members) clearQuantityBuffer(*b);
            },
            registry, mutex),
        members(std::move(buffers)) {}
  std::vector<D*> members;

  void adoptFrom(const DependentQuantity& compact, const CompactMeshMaps& maps) override {
    const auto& other = static_cast<const DependentQuantityGroup<D>&>(compact);
    for (size_t k = 0; k < members.size(); k++) adoptBuffer(*members[k], *other.members[k], maps);
  }
};

} // namespace geometrycentral

// Declares a managed quantity inside a geometry class: the public member `name`, the public
// require##Name() / unrequire##Name(), the protected node `name##Q` and the protected virtual
// compute##Name(), which fills `name` (calling ensureHave() on the nodes it depends on). On a mesh
// that is not compressed the node takes its value from the geometry's compressed copy instead
// (BaseGeometryInterface::computeOnCompactCopy).
// Type must be a single token or an alias (no commas).
#define GC_DECLARE_QUANTITY(Type, name, Name) GC_DECLARE_QUANTITY_IMPL(Type, name, Name, )
// Same, with compute##Name() pure virtual: a quantity each realization must provide.
#define GC_DECLARE_ABSTRACT_QUANTITY(Type, name, Name) GC_DECLARE_QUANTITY_IMPL(Type, name, Name, = 0)

#define GC_DECLARE_QUANTITY_IMPL(Type, name, Name, pureSpecifier)                                                      \
public:                                                                                                                \
  Type name;                                                                                                           \
  void require##Name() { name##Q.require(); }                                                                          \
  void unrequire##Name() { name##Q.unrequire(); }                                                                      \
                                                                                                                       \
protected:                                                                                                             \
  ::geometrycentral::DependentQuantityD<Type> name##Q{&name,                                                          \
                                                      [this]() {                                                       \
                                                        if (!this->computeOnCompactCopy(name##Q)) this->compute##Name(); \
                                                      },                                                               \
                                                      quantities, cacheMutex};                                         \
  virtual void compute##Name() pureSpecifier;                                                                          \
                                                                                                                       \
public:
