#pragma once
// Bare single-pass readers into flat arrays, with no mesh library involved. They load the
// benchmark inputs (identically for both builds) and are the baselines the library readers are
// measured against: a std::from_chars OBJ parse and a straight binary PLY copy.

#include <string>
#include <vector>

namespace bench {

// A polygon soup in flat arrays: polygon f has the vertices faceVertex[faceStart[f] .. faceStart[f+1]).
struct PlainSoup {
  std::vector<double> xyz; // 3 per vertex
  std::vector<int> faceStart{0};
  std::vector<int> faceVertex;

  size_t nVertices() const { return xyz.size() / 3; }
  size_t nFaces() const { return faceStart.size() - 1; }
};

// The whole file in memory (one read call).
std::string readWholeFile(const std::string& path);

// OBJ: `v x y z` and `f` records (tokens i, i/t, i/t/n, i//n; negative indices relative), other
// lines skipped. One pass over the buffer with std::from_chars. Throws on a malformed number.
PlainSoup parseObjPlain(const std::string& path);

// Binary little-endian PLY with vertex x, y, z (float or double, first three properties) and one
// face list `property list uchar int vertex_indices`, as bench/obj_to_binary_ply.py writes.
PlainSoup readBinaryPlyPlain(const std::string& path);

// Drops the vertices no face uses (as the readers do) and renumbers the rest in order, so mesh
// constructors that reject unreferenced vertices accept every benchmark mesh.
void dropUnreferencedVertices(PlainSoup& soup);

} // namespace bench
