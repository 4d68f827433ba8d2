#pragma once
// Element<T, M>: a lightweight handle (mesh pointer + raw index) shared by all mesh element types.
// Comparisons and hashing use the index only. Handles survive insertions and deletions but not
// compress().

#include "geometrycentral/utilities/utilities.h"

#include <cstddef>
#include <functional>

namespace geometrycentral {

template <typename T, typename M>
class Element {
public:
  using ParentMeshT = M;

  Element() {}
  Element(M* mesh_, size_t ind_) : mesh(mesh_), ind(ind_) {}

  bool operator==(const Element<T, M>& other) const { return ind == other.ind; }
  bool operator!=(const Element<T, M>& other) const { return ind != other.ind; }
  bool operator<(const Element<T, M>& other) const { return ind < other.ind; }
  bool operator<=(const Element<T, M>& other) const { return ind <= other.ind; }
  bool operator>(const Element<T, M>& other) const { return ind > other.ind; }
  bool operator>=(const Element<T, M>& other) const { return ind >= other.ind; }

  // The raw index: a slot in the mesh's buffers (dense only on a compressed mesh).
  size_t getIndex() const { return ind; }
  M* getMesh() const { return mesh; }

protected:
  M* mesh = nullptr;
  size_t ind = INVALID_IND;
};

} // namespace geometrycentral
