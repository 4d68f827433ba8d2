#include "bare/bare_construction.h"

#include <vector>

namespace bench {

// Sides are first numbered face by face (slot s = faceStart[f] + k, from vertex k to k+1). An
// outgoing-slot list per vertex (counting sort by tail) finds each slot's reverse. Edges are
// numbered at first encounter: the encountering slot becomes halfedge 2e, its reverse 2e+1, or a
// new exterior halfedge 2e+1 when it has none.
BareMesh bareConstructManifold(const PlainSoup& soup) {
  BareMesh m;
  const int nV = static_cast<int>(soup.nVertices()), nF = static_cast<int>(soup.nFaces());
  const int nSlots = static_cast<int>(soup.faceVertex.size());
  const int* start = soup.faceStart.data();
  const int* fv = soup.faceVertex.data();
  std::vector<int> slotFace(nSlots), slotNext(nSlots);
  for (int f = 0; f < nF; f++) {
    for (int s = start[f]; s < start[f + 1]; s++) {
      slotFace[s] = f;
      slotNext[s] = s + 1 < start[f + 1] ? s + 1 : start[f];
    }
  }
  auto tail = [&](int s) { return fv[s]; };
  auto tip = [&](int s) { return fv[slotNext[s]]; };

  std::vector<int> outStart(nV + 1, 0), outSlots(nSlots);
  for (int s = 0; s < nSlots; s++) outStart[tail(s) + 1]++;
  for (int v = 0; v < nV; v++) outStart[v + 1] += outStart[v];
  {
    std::vector<int> fill(outStart.begin(), outStart.end() - 1);
    for (int s = 0; s < nSlots; s++) outSlots[fill[tail(s)]++] = s;
  }

  std::vector<int> slotHalfedge(nSlots, -1);
  int nEdges = 0;
  for (int s = 0; s < nSlots; s++) {
    if (slotHalfedge[s] >= 0) continue;
    int e = nEdges++;
    slotHalfedge[s] = 2 * e;
    int a = tail(s), b = tip(s);
    for (int k = outStart[b]; k < outStart[b + 1]; k++) {
      if (tip(outSlots[k]) == a) {
        slotHalfedge[outSlots[k]] = 2 * e + 1;
        break;
      }
    }
  }

  m.nVertices = nV;
  m.nFaces = nF;
  m.nEdges = nEdges;
  m.nHalfedges = 2 * nEdges;
  m.next.assign(m.nHalfedges, -1);
  m.vertex.assign(m.nHalfedges, -1);
  m.face.assign(m.nHalfedges, -1);
  m.vertexHalfedge.assign(nV, -1);
  for (int s = 0; s < nSlots; s++) {
    int h = slotHalfedge[s];
    m.next[h] = slotHalfedge[slotNext[s]];
    m.vertex[h] = tail(s);
    m.face[h] = slotFace[s];
    m.vertexHalfedge[tail(s)] = h; // the last corner in input order wins
  }
  // Exterior halfedges: reverse of their interior twin; around a hole, the next one leaves the
  // tip. A boundary vertex's v.halfedge() is the interior halfedge leaving it along the boundary.
  std::vector<int> exteriorLeaving(nV, -1);
  for (int h = 1; h < m.nHalfedges; h += 2) {
    if (m.vertex[h] >= 0) continue;
    m.vertex[h] = m.vertex[m.next[h - 1]];
    exteriorLeaving[m.vertex[h]] = h;
    m.vertexHalfedge[m.vertex[h - 1]] = h - 1;
  }
  for (int h = 1; h < m.nHalfedges; h += 2) {
    if (m.face[h] < 0) m.next[h] = exteriorLeaving[m.vertex[h - 1]];
  }
  return m;
}

} // namespace bench
