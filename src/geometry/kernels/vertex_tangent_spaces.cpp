#include "geometry/kernels/unit_rotation.h"
#include "geometry/kernels/vertex_tangent_spaces.h"
#include "utilities/parallel_for.h"
#include "utilities/vector_math.h"

#include <algorithm>
#include <vector>

namespace geometrycentral {
namespace surface {

namespace {

size_t previousHalfedge(const MeshView& m, size_t h) {
  size_t g = h;
  while (m.heNext[g] != h) g = m.heNext[g];
  return g;
}

enum class FanStep { Next, End, Broken };

// Counter-clockwise about v = tail(h): the outgoing halfedge on the other side of h's corner, the
// twin of the halfedge entering v in h's face. At a fan end on a manifold mesh `next` receives
// the exterior outgoing halfedge. Broken: the edge crossed is non-manifold or its halfedges do not
// point opposite ways (general meshes only).
FanStep stepCounterClockwise(const MeshView& m, size_t h, size_t& next) {
  size_t entering = previousHalfedge(m, h);
  if (m.implicitTwin) {
    next = entering ^ 1;
    return m.isInterior(next) ? FanStep::Next : FanStep::End;
  }
  next = m.heSibling[entering];
  if (next == entering) return FanStep::End;
  bool manifoldAndOriented = m.heSibling[next] == entering && m.tail(next) == m.tail(h);
  return manifoldAndOriented ? FanStep::Next : FanStep::Broken;
}

// Clockwise about v = tail(h): the halfedge after twin(h), in the face across h's edge.
FanStep stepClockwise(const MeshView& m, size_t h, size_t& next) {
  size_t across = m.twin(h);
  if (m.implicitTwin) {
    if (!m.isInterior(across)) return FanStep::End;
  } else {
    if (across == h) return FanStep::End;
    if (m.heSibling[across] != h || m.tip(across) != m.tail(h)) return FanStep::Broken;
  }
  next = m.heNext[across];
  return FanStep::Next;
}

// General meshes: whether v's corners (cornerCount of them) form one manifold oriented fan
// around v.halfedge(), closed or bounded by two boundary edges.
bool hasOrientedFan(const MeshView& m, size_t v, size_t cornerCount) {
  size_t first = m.vHalfedge[v];
  size_t visited = 1;
  size_t h = first, next = first;
  for (;;) {
    FanStep step = stepCounterClockwise(m, h, next);
    if (step == FanStep::Broken) return false;
    if (step == FanStep::End) break;
    if (next == first) return visited == cornerCount; // closed fan
    if (++visited > cornerCount) return false;
    h = next;
  }
  h = first;
  for (;;) {
    FanStep step = stepClockwise(m, h, next);
    if (step == FanStep::Broken) return false;
    if (step == FanStep::End) break;
    if (++visited > cornerCount) return false;
    h = next;
  }
  return visited == cornerCount;
}

// Halfedge vectors r · e^{iφ} waiting for their sines and cosines, which are computed a batch at a
// time (vector_math.h). Holds one thread's pending writes; flush() before it goes out of scope.
class PolarWrites {
public:
  explicit PolarWrites(Vector2* out_) : out(out_) {}
  void add(size_t h, double angle, double radius) {
    halfedge[count] = h;
    angles[count] = angle;
    radii[count] = radius;
    if (++count == kCapacity) flush();
  }
  void flush() {
    double sines[kCapacity], cosines[kCapacity];
    sinCosArray(angles, sines, cosines, count);
    for (size_t i = 0; i < count; i++) out[halfedge[i]] = Vector2{cosines[i], sines[i]} * radii[i];
    count = 0;
  }

private:
  static constexpr size_t kCapacity = 512;
  Vector2* out;
  size_t count = 0;
  size_t halfedge[kCapacity];
  double angles[kCapacity], radii[kCapacity];
};

// Writes the polar frame of v's (valid) fan: φ = 0 at v.halfedge(), +θ̃ per corner left behind
// counter-clockwise, −θ̃ per corner entered clockwise.
void writeVertexFrame(const MeshView& m, size_t v, const double* edgeLength, const double* scaledAngle,
                      PolarWrites& writes) {
  size_t first = m.vHalfedge[v];
  double angle = 0.;
  size_t h = first, next = first;
  for (;;) {
    writes.add(h, angle, edgeLength[m.edge(h)]);
    angle += scaledAngle[h];
    if (stepCounterClockwise(m, h, next) != FanStep::Next) break;
    if (next == first) return; // closed fan
    h = next;
  }
  if (m.implicitTwin) writes.add(next, angle, edgeLength[m.edge(next)]); // exterior

  angle = 0.;
  h = first;
  while (stepClockwise(m, h, next) == FanStep::Next) {
    angle -= scaledAngle[next];
    writes.add(next, angle, edgeLength[m.edge(next)]);
    h = next;
  }
}

} // namespace

void halfedgeVectorsInVertexFromScaledAngles(const MeshView& m, const double* edgeLength, const double* scaledAngle,
                                             Vector2* halfedgeVector) {
  // Every vertex of a manifold mesh has a frame; a general mesh's vertices are checked first,
  // which needs each vertex's corner count.
  std::vector<size_t> cornerCount;
  if (!m.implicitTwin) {
    cornerCount.assign(m.nVertices, 0);
    for (size_t h = 0; h < m.nHalfedges; h++) cornerCount[m.tail(h)]++;
  }

  // Each vertex writes only its own outgoing halfedges.
  constexpr size_t kBlock = 256;
  const size_t nBlocks = (m.nVertices + kBlock - 1) / kBlock;
  MESHQ_PARALLEL_FOR_BLOCKS(m.nVertices, kBlock)
  for (size_t b = 0; b < nBlocks; b++) {
    PolarWrites writes(halfedgeVector);
    for (size_t v = b * kBlock; v < std::min(m.nVertices, (b + 1) * kBlock); v++) {
      if (m.implicitTwin || hasOrientedFan(m, v, cornerCount[v])) writeVertexFrame(m, v, edgeLength, scaledAngle, writes);
    }
    writes.flush();
  }
}

void transportAlongHalfedgesFromVertexVectors(const MeshView& m, const Vector2* halfedgeVector,
                                              const double* scaledAngle, Vector2* transport) {
  MESHQ_PARALLEL_FOR(m.nEdges)
  for (size_t e = 0; e < m.nEdges; e++) {
    size_t a = m.edgeHalfedge(e);
    size_t b = m.twin(a);
    if (b != a) {
      Vector2 rotation = unitRotationBetween(halfedgeVector[a], -halfedgeVector[b]);
      transport[a] = rotation;
      transport[b] = rotation.conj();
    } else {
      // Boundary edge of a general mesh: at the tip, e lies one corner counter-clockwise of next(a).
      size_t atTip = m.heNext[a];
      Vector2 edgeAtTip = halfedgeVector[atTip] * Vector2::fromAngle(scaledAngle[atTip]);
      transport[a] = unitRotationBetween(halfedgeVector[a], -edgeAtTip);
    }
  }
}

} // namespace surface
} // namespace geometrycentral
