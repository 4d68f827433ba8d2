// Linear-algebra helpers (numerical/linear_algebra_utilities.h) and Eigen views of mesh data
// (utilities/eigen_interop_helpers.h).

#include "operators_test_helpers.h"

#include "geometrycentral/numerical/linear_algebra_utilities.h"
#include "geometrycentral/utilities/eigen_interop_helpers.h"

#include <cstdio>
#include <limits>
#include <sstream>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

// A small complex test matrix: the vertex connection Laplacian of an icosahedron.
ComplexSparse connectionLaplacianOfIcosahedron() {
  auto [mesh, geometry] = makeManifold(icosahedron());
  geometry->requireVertexConnectionLaplacian();
  return geometry->vertexConnectionLaplacian;
}

RealSparse sparseFromDense(const Eigen::MatrixXd& m) { return m.sparseView(); }

} // namespace

TEST(OperatorsLinearAlgebra, IdentityAndDiagonalShift) {
  RealSparse eye = identityMatrix<double>(4);
  EXPECT_EQ(eye.nonZeros(), 4);
  EXPECT_EQ(dense(eye), Eigen::MatrixXd::Identity(4, 4));
  // The shift also creates diagonal entries that were not stored.
  Eigen::MatrixXd a(3, 3);
  a << 1, 2, 0, 0, 0, 3, 4, 0, 5;
  RealSparse m = sparseFromDense(a);
  shiftDiagonal(m, 0.5);
  EXPECT_EQ(dense(m), Eigen::MatrixXd(a + 0.5 * Eigen::MatrixXd::Identity(3, 3)));
  RealSparse defaultShift = sparseFromDense(a);
  shiftDiagonal(defaultShift);
  EXPECT_EQ(defaultShift.coeff(1, 1), 1e-4);
  RealSparse wide(2, 3);
  EXPECT_THROW(shiftDiagonal(wide, 1.), std::logic_error);
}

TEST(OperatorsLinearAlgebra, StackingConcatenatesBlocks) {
  Eigen::MatrixXd a(2, 3), b(1, 3), c(2, 1);
  a << 1, 0, 2, 0, 3, 0;
  b << 0, 4, 5;
  c << 6, 0;
  std::vector<RealSparse, Eigen::aligned_allocator<RealSparse>> vertical{sparseFromDense(a), sparseFromDense(b)};
  Eigen::MatrixXd expectedVertical(3, 3);
  expectedVertical << a, b;
  EXPECT_EQ(dense(verticalStack(vertical)), expectedVertical);
  std::vector<RealSparse, Eigen::aligned_allocator<RealSparse>> horizontal{sparseFromDense(a), sparseFromDense(c)};
  Eigen::MatrixXd expectedHorizontal(2, 4);
  expectedHorizontal << a, c;
  RealSparse stacked = horizontalStack(horizontal);
  EXPECT_EQ(dense(stacked), expectedHorizontal);
  EXPECT_EQ(stacked.nonZeros(), 4);
  EXPECT_THROW(verticalStack(horizontal), std::logic_error);
  EXPECT_THROW(horizontalStack(vertical), std::logic_error);
  EXPECT_THROW(verticalStack(std::vector<RealSparse, Eigen::aligned_allocator<RealSparse>>{}), std::logic_error);
}

TEST(OperatorsLinearAlgebra, ComplexSystemsExpandToRealOnes) {
  // Entry a+ib becomes [[a, −b], [b, a]], vectors interleave (re, im): the expansion commutes with
  // products, and a Hermitian matrix becomes a symmetric one with each eigenvalue twice.
  ComplexSparse L = connectionLaplacianOfIcosahedron();
  RealSparse R = complexToReal(L);
  EXPECT_EQ(R.rows(), 2 * L.rows());
  EXPECT_EQ(R.nonZeros(), 4 * L.nonZeros());
  Eigen::VectorXcd x = Eigen::VectorXcd::Random(L.cols());
  Eigen::VectorXd product = R * complexToReal(x);
  EXPECT_LE((product - complexToReal(Eigen::VectorXcd(L * x))).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_EQ(realToComplex(complexToReal(x)), x);
  EXPECT_TRUE(exactlyHermitian(R));
  Eigen::VectorXd complexSpectrum = hermitianEigenvalues(L), realSpectrum = hermitianEigenvalues(R);
  for (Eigen::Index k = 0; k < complexSpectrum.size(); k++) {
    EXPECT_NEAR(realSpectrum[2 * k], complexSpectrum[k], 1e-12);
    EXPECT_NEAR(realSpectrum[2 * k + 1], complexSpectrum[k], 1e-12);
  }
  Complex z(1.5, -2.);
  ComplexSparse one(1, 1);
  one.insert(0, 0) = z;
  Eigen::MatrixXd block(2, 2);
  block << 1.5, 2., -2., 1.5;
  EXPECT_EQ(dense(complexToReal(one)), block);
}

TEST(OperatorsLinearAlgebra, UnpackMatrixToStdVectorGivesRows) {
  Eigen::MatrixXd m(2, 3);
  m << 1, 2, 3, 4, 5, 6;
  std::vector<std::vector<double>> rows = unpackMatrixToStdVector<double>(m);
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1], (std::vector<double>{4, 5, 6}));
}

TEST(OperatorsLinearAlgebra, SanityChecksNameTheOffendingEntry) {
  auto [mesh, geometry] = makeManifold(icosahedron());
  geometry->requireCotanLaplacian();
  geometry->requireVertexConnectionLaplacian();
  RealSparse L = geometry->cotanLaplacian;
  EXPECT_NO_THROW(checkFinite(L));
  EXPECT_NO_THROW(checkSymmetric(L));
  EXPECT_NO_THROW(checkHermitian(L));
  EXPECT_NO_THROW(checkHermitian(geometry->vertexConnectionLaplacian));
  EXPECT_THROW(checkSymmetric(geometry->vertexConnectionLaplacian), std::logic_error); // rotations are complex

  L.coeffRef(3, 0) += 1e-3;
  EXPECT_NE(errorOf([&] { checkSymmetric(L); }).find("[3,0]"), std::string::npos);
  EXPECT_NO_THROW(checkSymmetric(L, 1e-2)); // an absolute tolerance
  L.coeffRef(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(errorOf([&] { checkFinite(L); }).find("[2,2]"), std::string::npos);
  Eigen::VectorXd v = Eigen::VectorXd::Ones(4);
  EXPECT_NO_THROW(checkFinite(v));
  v[3] = std::numeric_limits<double>::infinity();
  EXPECT_THROW(checkFinite(v), std::logic_error);
  Eigen::RowVectorXcd row = Eigen::RowVectorXcd::Ones(3);
  row[2] = Complex(0., std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(errorOf([&] { checkFinite(row); }).find("[0,2]"), std::string::npos);
}

TEST(OperatorsLinearAlgebra, BlockDecompositionSplitsAndReassembles) {
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(6, 6);
  a(1, 4) = 0;
  RealSparse m = sparseFromDense(a);
  Vector<bool> inA(6);
  inA << true, false, true, true, false, false;
  BlockDecompositionResult<double> r = blockDecomposeSquare(m, inA);
  std::vector<int> idxA{0, 2, 3}, idxB{1, 4, 5};
  ASSERT_EQ(r.AA.rows(), 3);
  ASSERT_EQ(r.BB.rows(), 3);
  for (int i = 0; i < 3; i++) {
    EXPECT_EQ(r.origIndsA[i], size_t(idxA[i]));
    EXPECT_EQ(r.origIndsB[i], size_t(idxB[i]));
    EXPECT_EQ(r.newInds[idxA[i]], size_t(i));
    for (int j = 0; j < 3; j++) {
      EXPECT_EQ(r.AA.coeff(i, j), a(idxA[i], idxA[j]));
      EXPECT_EQ(r.AB.coeff(i, j), a(idxA[i], idxB[j]));
      EXPECT_EQ(r.BA.coeff(i, j), a(idxB[i], idxA[j]));
      EXPECT_EQ(r.BB.coeff(i, j), a(idxB[i], idxB[j]));
    }
  }
  EXPECT_EQ(r.AA.nonZeros() + r.AB.nonZeros() + r.BA.nonZeros() + r.BB.nonZeros(), m.nonZeros());
  Eigen::VectorXd x = Eigen::VectorXd::LinSpaced(6, 1., 6.), xA, xB;
  decomposeVector(r, x, xA, xB);
  EXPECT_EQ(xA, Eigen::Vector3d(1., 3., 4.));
  EXPECT_EQ(reassembleVector(r, xA, xB), x);
  BlockDecompositionResult<double> topOnly = blockDecomposeSquare(m, inA, false);
  EXPECT_EQ(topOnly.BB.rows(), 0);
  EXPECT_EQ(dense(topOnly.AB), dense(r.AB));
  EXPECT_THROW(blockDecomposeSquare(RealSparse(2, 3), Vector<bool>(2)), std::logic_error);
}

TEST(OperatorsLinearAlgebra, SparseAndDenseTextRoundTripsAreExact) {
  ComplexSparse c = connectionLaplacianOfIcosahedron();
  std::stringstream complexText;
  saveSparseMatrix(complexText, c);
  EXPECT_EQ(relativeDifference(loadSparseMatrix<Complex>(complexText), c), 0.);

  RealSparse r(3, 4);
  r.insert(0, 0) = 1. / 3.;
  r.insert(2, 1) = -std::numeric_limits<double>::infinity();
  r.insert(1, 3) = 1e-300;
  std::stringstream realText;
  saveSparseMatrix(realText, r);
  EXPECT_EQ(realText.str().substr(0, 13), "# sparse 3 4\n");
  EXPECT_NE(realText.str().find("3 2 -inf"), std::string::npos); // 1-based
  RealSparse back = loadSparseMatrix<double>(realText);
  EXPECT_EQ(dense(back), dense(r));

  // Without the comment the size is the largest index; malformed lines name their line.
  std::stringstream bare("2 3 1.5\n\n1 1 -2\n");
  RealSparse inferred = loadSparseMatrix<double>(bare);
  EXPECT_EQ(inferred.rows(), 2);
  EXPECT_EQ(inferred.cols(), 3);
  EXPECT_EQ(inferred.coeff(1, 2), 1.5);
  std::stringstream broken("# sparse 2 2\n1 1 3\n2 x 4\n");
  EXPECT_NE(errorOf([&] { loadSparseMatrix<double>(broken); }).find("line 3"), std::string::npos);
  std::stringstream tooBig("# sparse 2 2\n3 1 1\n");
  EXPECT_THROW(loadSparseMatrix<double>(tooBig), std::runtime_error);

  Eigen::MatrixXd d(2, 3);
  d << 1. / 7., -2., 3e100, 0., std::numeric_limits<double>::quiet_NaN(), 6.;
  std::stringstream denseText;
  saveDenseMatrix(denseText, d);
  Eigen::MatrixXd denseBack = loadDenseMatrix<double>(denseText);
  EXPECT_EQ(denseBack(0, 0), d(0, 0));
  EXPECT_TRUE(std::isnan(denseBack(1, 1)));
  EXPECT_EQ(denseBack.row(0), d.row(0));
  std::stringstream shortDense("# dense 2 2\n1 2\n3\n");
  EXPECT_THROW(loadDenseMatrix<double>(shortDense), std::runtime_error);

  // Through files, with the file named in errors.
  std::string path = testing::TempDir() + "operators_matrix.txt";
  saveSparseMatrix(path, r);
  EXPECT_EQ(dense(loadSparseMatrix<double>(path)), dense(r));
  std::remove(path.c_str());
  EXPECT_NE(errorOf([&] { loadSparseMatrix<double>(path); }).find(path), std::string::npos);
}

TEST(OperatorsEigenInterop, MapsAliasTheWholeBuffer) {
  auto [mesh, geometry] = makeManifold(icosahedron());
  VertexData<Vector3>& positions = geometry->vertexPositions;
  auto rows = EigenMap<double, 3>(positions);
  auto flat = FlattenedEigenMap<double, 3>(positions);
  ASSERT_EQ(size_t(rows.rows()), positions.size());
  ASSERT_EQ(rows.cols(), 3);
  ASSERT_EQ(size_t(flat.rows()), 3 * positions.size());
  for (size_t i = 0; i < mesh->nVertices(); i++) {
    for (int k = 0; k < 3; k++) {
      EXPECT_EQ(rows(i, k), positions[i][k]);
      EXPECT_EQ(flat(3 * i + k), positions[i][k]);
    }
  }
  // Writes go both ways.
  rows(2, 1) = 7.;
  EXPECT_EQ(positions[size_t(2)].y, 7.);
  positions[size_t(3)].z = -4.;
  EXPECT_EQ(flat(3 * 3 + 2), -4.);

  const VertexData<Vector3>& constPositions = positions;
  auto constRows = EigenMap<double, 3>(constPositions);
  auto constFlat = FlattenedEigenMap<double, 3>(constPositions);
  EXPECT_EQ(constRows(2, 1), 7.);
  EXPECT_EQ(constFlat(3 * 2 + 1), 7.);

  // One column (a scalar per element), column-major; and column-major k = 3.
  geometry->requireVertexDualAreas();
  auto areas = EigenMap<double, 1>(geometry->vertexDualAreas);
  EXPECT_EQ(areas(5, 0), geometry->vertexDualAreas[size_t(5)]);
  auto colMajor = EigenMap<double, 3, Eigen::ColMajor>(positions);
  EXPECT_EQ(colMajor.rows(), rows.rows());

  // Raw buffers.
  std::vector<double> buffer = {1, 2, 3, 4, 5, 6};
  auto raw = EigenMap<double, 2>(buffer.data(), 3);
  EXPECT_EQ(raw(1, 0), 3.);
  raw(2, 1) = 9.;
  EXPECT_EQ(buffer[5], 9.);
}

TEST(OperatorsEigenInterop, SurfaceNamesAreVisibleInGeometrycentral) {
  // eigen_interop_helpers.h puts `using namespace surface;` inside geometrycentral (as the reference).
  static_assert(std::is_same<geometrycentral::VertexData<double>, geometrycentral::surface::VertexData<double>>::value,
                "surface names must be reachable from geometrycentral");
  SUCCEED();
}
