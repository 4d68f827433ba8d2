#pragma once
// Registration of the benchmarks of one mesh. Names are family/case/mesh:
//   construct/{general,manifold}   SurfaceMesh / ManifoldSurfaceMesh from the polygon list
//   parse/{obj,ply}                SimplePolygonMesh(file): the parser alone
//   read/{obj,ply}-{general,manifold}  readSurfaceMesh / readManifoldSurfaceMesh (parse + build)
//   quantity/<name>, quantity-general/<name>  one cold require on a fresh geometry (manifold /
//                                  general mesh), dependencies required beforehand, untimed
//   everything/{manifold,general}  every require on a fresh geometry
// The meshq build adds the same names under bare-<family> (bare/bare_benchmarks.h).

#include <string>

namespace bench {

void registerMeshBenchmarks(const std::string& meshName);

} // namespace bench
