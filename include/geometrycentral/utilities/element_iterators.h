#pragma once
// Ranges over mesh elements:
//  - RangeSetBase<F>: every live element of one kind, by increasing raw index. F provides
//    `Etype`, `ParentMeshT` and `static bool elementOkay(const ParentMeshT&, size_t rawIndex)`.
//  - NavigationSetBase<N>: a walk around one element (a vertex's outgoing halfedges, a face's
//    sides, ...). N provides `Etype` (the yielded type), `bool advance()` (step; false once the
//    walk has closed), `bool isValid() const` (yield the current state?), `Etype getCurrent()
//    const` and `bool sameState(const N&) const`. Walks are forward-only, not STL-compliant.

#include <cstddef>

namespace geometrycentral {

template <typename F>
class RangeIteratorBase {
  using Etype = typename F::Etype;
  using ParentMeshT = typename F::ParentMeshT;

public:
  RangeIteratorBase(ParentMeshT* mesh_, size_t iStart_, size_t iEnd_) : mesh(mesh_), iCurr(iStart_), iEnd(iEnd_) {
    skipDead();
  }
  RangeIteratorBase& operator++() {
    iCurr++;
    skipDead();
    return *this;
  }
  bool operator==(const RangeIteratorBase& other) const { return iCurr == other.iCurr; }
  bool operator!=(const RangeIteratorBase& other) const { return iCurr != other.iCurr; }
  Etype operator*() const { return Etype(mesh, iCurr); }

private:
  void skipDead() {
    while (iCurr != iEnd && !F::elementOkay(*mesh, iCurr)) iCurr++;
  }
  ParentMeshT* mesh;
  size_t iCurr;
  size_t iEnd;
};

template <typename F>
class RangeSetBase {
  using ParentMeshT = typename F::ParentMeshT;

public:
  RangeSetBase(ParentMeshT* mesh_, size_t iStart_, size_t iEnd_) : mesh(mesh_), iStart(iStart_), iEnd(iEnd_) {}
  RangeIteratorBase<F> begin() const { return RangeIteratorBase<F>(mesh, iStart, iEnd); }
  RangeIteratorBase<F> end() const { return RangeIteratorBase<F>(mesh, iEnd, iEnd); }

private:
  ParentMeshT* mesh;
  size_t iStart;
  size_t iEnd;
};

template <typename N>
class NavigationIteratorBase {
  using Etype = typename N::Etype;

public:
  // An iterator at the start of the walk, or the end sentinel.
  NavigationIteratorBase(N state_, bool atEnd) : state(state_), done(atEnd) {
    if (!done && !state.isValid()) ++(*this);
  }
  NavigationIteratorBase& operator++() {
    do {
      if (!state.advance()) {
        done = true;
        break;
      }
    } while (!state.isValid());
    return *this;
  }
  bool operator==(const NavigationIteratorBase& other) const {
    if (done || other.done) return done == other.done;
    return state.sameState(other.state);
  }
  bool operator!=(const NavigationIteratorBase& other) const { return !(*this == other); }
  Etype operator*() const { return state.getCurrent(); }

private:
  N state;
  bool done;
};

template <typename N>
class NavigationSetBase {
public:
  // `empty`: the walk has nothing to visit (e.g. an element without a halfedge).
  NavigationSetBase(N start_, bool empty_) : start(start_), empty(empty_) {}
  NavigationIteratorBase<N> begin() const { return NavigationIteratorBase<N>(start, empty); }
  NavigationIteratorBase<N> end() const { return NavigationIteratorBase<N>(start, true); }

private:
  N start;
  bool empty;
};

} // namespace geometrycentral
