#include "bare/bare_cases.h"

#include "quantity_cases.h"
#include "quantity_members.h"

#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>

namespace bench {

BareKernel bareKernel(const std::string& caseName) {
  static const std::map<std::string, BareKernel> kernels{
      {"vertexIndices", bareVertexIndices},
      {"interiorVertexIndices", bareInteriorVertexIndices},
      {"halfedgeIndices", bareHalfedgeIndices},
      {"cornerIndices", bareCornerIndices},
      {"edgeIndices", bareEdgeIndices},
      {"faceIndices", bareFaceIndices},
      {"boundaryLoopIndices", bareBoundaryLoopIndices},
      {"edgeLengths", bareEdgeLengths},
      {"faceAreas", bareFaceAreas},
      {"vertexDualAreas", bareVertexDualAreas},
      {"cornerAngles", bareCornerAngles},
      {"vertexAngleSums", bareVertexAngleSums},
      {"cornerScaledAngles", bareCornerScaledAngles},
      {"halfedgeCotanWeights", bareHalfedgeCotanWeights},
      {"edgeCotanWeights", bareEdgeCotanWeights},
      {"shapeLengthScale", bareShapeLengthScale},
      {"meshLengthScale", bareMeshLengthScale},
      {"vertexGaussianCurvatures", bareVertexGaussianCurvatures},
      {"faceGaussianCurvatures", bareFaceGaussianCurvatures},
      {"halfedgeVectorsInFace", bareHalfedgeVectorsInFace},
      {"transportVectorsAcrossHalfedge", bareTransportVectorsAcrossHalfedge},
      {"halfedgeVectorsInVertex", bareHalfedgeVectorsInVertex},
      {"transportVectorsAlongHalfedge", bareTransportVectorsAlongHalfedge},
      {"cotanLaplacian", bareCotanLaplacian},
      {"vertexLumpedMassMatrix", bareVertexLumpedMassMatrix},
      {"vertexGalerkinMassMatrix", bareVertexGalerkinMassMatrix},
      {"vertexConnectionLaplacian", bareVertexConnectionLaplacian},
      {"faceGalerkinMassMatrix", bareFaceGalerkinMassMatrix},
      {"faceConnectionLaplacian", bareFaceConnectionLaplacian},
      {"crouzeixRaviartLaplacian", bareCrouzeixRaviartLaplacian},
      {"crouzeixRaviartMassMatrix", bareCrouzeixRaviartMassMatrix},
      {"crouzeixRaviartConnectionLaplacian", bareCrouzeixRaviartConnectionLaplacian},
      {"DECOperators", bareDECOperators},
      {"edgeDihedralAngles", bareEdgeDihedralAngles},
      {"vertexMeanCurvatures", bareVertexMeanCurvatures},
      {"vertexMinPrincipalCurvatures", bareVertexMinPrincipalCurvatures},
      {"vertexMaxPrincipalCurvatures", bareVertexMaxPrincipalCurvatures},
      {"vertexPrincipalCurvatureDirections", bareVertexPrincipalCurvatureDirections},
      {"facePrincipalCurvatureDirections", bareFacePrincipalCurvatureDirections},
      {"faceNormals", bareFaceNormals},
      {"vertexNormals", bareVertexNormals},
      {"faceTangentBasis", bareFaceTangentBasis},
      {"vertexTangentBasis", bareVertexTangentBasis},
      {"vertexDualMeanCurvatureNormals", bareVertexDualMeanCurvatureNormals},
      {"simplePolygonLaplacian", bareSimplePolygonLaplacian},
      {"simplePolygonVertexGalerkinMassMatrix", bareSimplePolygonVertexGalerkinMassMatrix},
      {"simplePolygonVertexLumpedMassMatrix", bareSimplePolygonVertexLumpedMassMatrix},
      {"polygonLaplacian", barePolygonLaplacian},
      {"polygonGradientMatrix", barePolygonGradientMatrix},
      {"polygonDivergenceMatrix", barePolygonDivergenceMatrix},
      {"polygonVertexLumpedMassMatrix", barePolygonVertexLumpedMassMatrix},
      {"polygonDECOperators", barePolygonDECOperators},
  };
  auto found = kernels.find(caseName);
  return found == kernels.end() ? nullptr : found->second;
}

// A bare kernel reads the same direct dependencies as the library's (the case's list).
void computeBareDependencies(const BareMesh& mesh, const std::string& caseName, BareInputs& inputs) {
  for (const std::string& dependency : quantityCase(caseName).dependencies) {
    if (inputs.count(dependency)) continue;
    computeBareDependencies(mesh, dependency, inputs);
    inputs[dependency] = bareKernel(dependency)(mesh, inputs);
  }
}

namespace {

// ---- meshq values in the bare layout: each buffer slot as its components.
void appendComponents(std::vector<double>& out, double x) { out.push_back(x); }
void appendComponents(std::vector<double>& out, size_t x) { out.push_back(static_cast<double>(x)); }
void appendComponents(std::vector<double>& out, Vector2 z) { out.insert(out.end(), {z.x, z.y}); }
void appendComponents(std::vector<double>& out, Vector3 v) { out.insert(out.end(), {v.x, v.y, v.z}); }
void appendComponents(std::vector<double>& out, const std::array<Vector3, 2>& b) {
  appendComponents(out, b[0]);
  appendComponents(out, b[1]);
}

struct MeshqValue {
  std::vector<double> dense;
  std::vector<const Eigen::SparseMatrix<double>*> real;
  std::vector<const Eigen::SparseMatrix<std::complex<double>>*> complex;
};

template <typename E, typename T>
MeshqValue flatten(const MeshData<E, T>& data) {
  MeshqValue out;
  for (Eigen::Index i = 0; i < data.raw().size(); i++) appendComponents(out.dense, data.raw()[i]);
  return out;
}
MeshqValue flatten(double x) { return MeshqValue{{x}, {}, {}}; }
MeshqValue flatten(const Eigen::SparseMatrix<double>& A) { return MeshqValue{{}, {&A}, {}}; }
MeshqValue flatten(const Eigen::SparseMatrix<std::complex<double>>& A) { return MeshqValue{{}, {}, {&A}}; }

MeshqValue meshqValue(const std::string& caseName, VertexPositionGeometry& g) {
  if (caseName == "DECOperators") {
    return MeshqValue{{}, {&g.hodge0, &g.hodge0Inverse, &g.hodge1, &g.hodge1Inverse, &g.hodge2, &g.hodge2Inverse, &g.d0, &g.d1}, {}};
  }
  if (caseName == "polygonDECOperators") {
    return MeshqValue{{},
                      {&g.polygonD0, &g.polygonD1, &g.polygonHodge0, &g.polygonHodge0Inverse, &g.polygonHodge1,
                       &g.polygonHodge2, &g.polygonHodge2Inverse},
                      {}};
  }
#define MEMBER(name) {#name, [](VertexPositionGeometry& geometry) { return flatten(geometry.name); }},
  static const std::map<std::string, std::function<MeshqValue(VertexPositionGeometry&)>> members{
      MESHQ_BENCH_MEMBERS(MEMBER)};
#undef MEMBER
  return members.at(caseName)(g);
}

// ---- comparison with NaN = NaN and inf = inf.
struct Difference {
  double maxDifference = 0., maxMagnitude = 0.;
  bool nonFiniteMismatch = false;

  void add(std::complex<double> bare, std::complex<double> meshq) {
    for (auto [b, q] : {std::pair{bare.real(), meshq.real()}, std::pair{bare.imag(), meshq.imag()}}) {
      if (std::isfinite(b) && std::isfinite(q)) {
        maxDifference = std::max(maxDifference, std::abs(b - q));
        maxMagnitude = std::max(maxMagnitude, std::abs(q));
      } else if (!(std::isnan(b) && std::isnan(q)) && b != q) {
        nonFiniteMismatch = true;
      }
    }
  }
  double relative() const {
    if (nonFiniteMismatch) return std::numeric_limits<double>::infinity();
    return maxMagnitude > 0. ? maxDifference / maxMagnitude : maxDifference;
  }
};

// Walks both matrices column by column; an entry missing from one side counts as 0.
template <typename T>
void addMatrix(Difference& d, const BareCsc<T>& bare, const Eigen::SparseMatrix<T>& meshqInput) {
  Eigen::SparseMatrix<T> meshq = meshqInput;
  meshq.makeCompressed();
  if (meshq.rows() != bare.rows || meshq.cols() != bare.cols) {
    d.nonFiniteMismatch = true;
    return;
  }
  for (int c = 0; c < bare.cols; c++) {
    int i = bare.outer[c], iEnd = bare.outer[c + 1];
    int j = meshq.outerIndexPtr()[c], jEnd = meshq.outerIndexPtr()[c + 1];
    while (i < iEnd || j < jEnd) {
      int rowBare = i < iEnd ? bare.inner[i] : std::numeric_limits<int>::max();
      int rowMeshq = j < jEnd ? meshq.innerIndexPtr()[j] : std::numeric_limits<int>::max();
      T b = rowBare <= rowMeshq ? bare.values[i++] : T(0);
      T q = rowMeshq <= rowBare ? meshq.valuePtr()[j++] : T(0);
      d.add(b, q);
    }
  }
}

} // namespace

double relativeDifferenceToMeshq(const std::string& caseName, VertexPositionGeometry& geometry, const BareMesh& mesh,
                                 const BareValue& bare) {
  MeshqValue meshq = meshqValue(caseName, geometry);
  if (meshq.dense.size() < bare.dense.size() || meshq.real.size() != bare.real.size() ||
      meshq.complex.size() != bare.complex.size()) {
    return std::numeric_limits<double>::infinity();
  }
  Difference dense;
  size_t perElement = bare.cornerLayout ? bare.dense.size() / mesh.nHalfedges : 1;
  for (size_t i = 0; i < bare.dense.size(); i++) {
    if (bare.cornerLayout && !mesh.isInterior(static_cast<int>(i / perElement))) continue;
    dense.add(bare.dense[i], meshq.dense[i]);
  }
  double worst = dense.relative(); // each matrix relative to its own magnitude
  for (size_t k = 0; k < bare.real.size(); k++) {
    Difference d;
    addMatrix(d, bare.real[k], *meshq.real[k]);
    worst = std::max(worst, d.relative());
  }
  for (size_t k = 0; k < bare.complex.size(); k++) {
    Difference d;
    addMatrix(d, bare.complex[k], *meshq.complex[k]);
    worst = std::max(worst, d.relative());
  }
  return worst;
}

} // namespace bench
