// meshq_bench's cases where libigl has the operation (header-only libigl over Eigen matrices: V is
// #V x 3 positions, F is #F x 3 vertex indices; libigl has no halfedge mesh, so there is no
// construct or read-into-a-mesh case). Several of these functions run igl::parallel_for loops; main
// sets libigl's thread count to 1, as every peer runs single-threaded here. Conventions, as
// check_peers.py checks them against meshq:
//   parse/obj                   igl::readOBJ into V, F (meshq: SimplePolygonMesh from the file)
//   faceAreas                   igl::doublearea: twice the area (factor 2 on the sum)
//   edgeLengths                 igl::edge_lengths: #F x 3, per face side, so every interior edge
//                               appears twice (factor 2 on a closed mesh)
//   cornerAngles                igl::internal_angles: #F x 3 corner angles, the same values
//   faceNormals                 igl::per_face_normals: unit normals, the same
//   vertexNormals               igl::per_vertex_normals, angle-weighted (computing the face normals
//                               itself): the same
//   vertexGaussianCurvatures    igl::gaussian_curvature: angle defect 2 pi - sum of angles, the same
//   cotanLaplacian              igl::cotmatrix: negative semi-definite, -L (factor -1 on the trace)
//   vertexLumpedMassMatrix      igl::massmatrix, MASSMATRIX_TYPE_BARYCENTRIC: the same
//   vertexGalerkinMassMatrix    igl::massmatrix, MASSMATRIX_TYPE_FULL: the same

#include "peer_harness.h"

#include <igl/cotmatrix.h>
#include <igl/default_num_threads.h>
#include <igl/doublearea.h>
#include <igl/edge_lengths.h>
#include <igl/gaussian_curvature.h>
#include <igl/internal_angles.h>
#include <igl/massmatrix.h>
#include <igl/per_face_normals.h>
#include <igl/per_vertex_normals.h>
#include <igl/readOBJ.h>

#include <Eigen/Core>
#include <Eigen/Sparse>

#include <stdexcept>

namespace {

using peers::addCase;
using peers::measure;

struct Matrices {
  Eigen::MatrixXd V;
  Eigen::MatrixXi F;
};

// V and F from the suite's soup (the same vertices and faces meshq_bench builds from).
const Matrices& matrices() {
  static const Matrices m = [] {
    const bench::PlainSoup& soup = peers::peerMesh().soup;
    Matrices out;
    out.V.resize(static_cast<Eigen::Index>(soup.nVertices()), 3);
    out.F.resize(static_cast<Eigen::Index>(soup.nFaces()), 3);
    for (size_t v = 0; v < soup.nVertices(); v++) {
      for (int i = 0; i < 3; i++) out.V(static_cast<Eigen::Index>(v), i) = soup.xyz[3 * v + i];
    }
    for (size_t f = 0; f < soup.nFaces(); f++) {
      if (soup.faceStart[f + 1] - soup.faceStart[f] != 3) {
        throw std::runtime_error(peers::peerMesh().path + ": face " + std::to_string(f) + " is not a triangle");
      }
      for (int i = 0; i < 3; i++) out.F(static_cast<Eigen::Index>(f), i) = soup.faceVertex[soup.faceStart[f] + i];
    }
    return out;
  }();
  return m;
}

void recordEntries(benchmark::State& state, const Eigen::MatrixXd& values) {
  peers::Sums sums;
  for (Eigen::Index k = 0; k < values.size(); k++) sums.add(values.data()[k]);
  sums.record(state);
}

void registerCases() {
  addCase("parse/obj", [](benchmark::State& state) {
    measure(
        state,
        [] {
          Matrices m;
          if (!igl::readOBJ(peers::peerMesh().path, m.V, m.F)) throw std::runtime_error("igl::readOBJ failed");
          return m;
        },
        [](benchmark::State& s, const Matrices& m) {
          peers::check(s, "vertices", static_cast<double>(m.V.rows()));
          peers::check(s, "faces", static_cast<double>(m.F.rows()));
        });
  });
  addCase("quantity/faceAreas", [](benchmark::State& state) {
    const Matrices& m = matrices();
    measure(
        state,
        [&] {
          Eigen::MatrixXd doubleAreas;
          igl::doublearea(m.V, m.F, doubleAreas);
          return doubleAreas;
        },
        recordEntries);
  });
  addCase("quantity/edgeLengths", [](benchmark::State& state) {
    const Matrices& m = matrices();
    measure(
        state,
        [&] {
          Eigen::MatrixXd lengths;
          igl::edge_lengths(m.V, m.F, lengths);
          return lengths;
        },
        recordEntries);
  });
  addCase("quantity/cornerAngles", [](benchmark::State& state) {
    const Matrices& m = matrices();
    measure(
        state,
        [&] {
          Eigen::MatrixXd angles;
          igl::internal_angles(m.V, m.F, angles);
          return angles;
        },
        recordEntries);
  });
  addCase("quantity/faceNormals", [](benchmark::State& state) {
    const Matrices& m = matrices();
    measure(
        state,
        [&] {
          Eigen::MatrixXd normals;
          igl::per_face_normals(m.V, m.F, normals);
          return normals;
        },
        [](benchmark::State& s, const Eigen::MatrixXd& n) {
          double dotCentroid = 0;
          for (Eigen::Index f = 0; f < n.rows(); f++) {
            dotCentroid += peers::dot(peers::soupCentroid(static_cast<size_t>(f)), n(f, 0), n(f, 1), n(f, 2));
          }
          peers::check(s, "dot_centroid", dotCentroid);
          peers::check(s, "sum_sq", n.squaredNorm());
        });
  });
  addCase("quantity/vertexNormals", [](benchmark::State& state) {
    const Matrices& m = matrices();
    measure(
        state,
        [&] {
          Eigen::MatrixXd normals;
          igl::per_vertex_normals(m.V, m.F, igl::PER_VERTEX_NORMALS_WEIGHTING_TYPE_ANGLE, normals);
          return normals;
        },
        [](benchmark::State& s, const Eigen::MatrixXd& n) {
          double dotPosition = 0;
          for (Eigen::Index v = 0; v < n.rows(); v++) {
            dotPosition += peers::dot(peers::soupPosition(static_cast<size_t>(v)), n(v, 0), n(v, 1), n(v, 2));
          }
          peers::check(s, "dot_position", dotPosition);
        });
  });
  addCase("quantity/vertexGaussianCurvatures", [](benchmark::State& state) {
    const Matrices& m = matrices();
    measure(
        state,
        [&] {
          Eigen::MatrixXd curvatures;
          igl::gaussian_curvature(m.V, m.F, curvatures);
          return curvatures;
        },
        recordEntries);
  });
  addCase("quantity/cotanLaplacian", [](benchmark::State& state) {
    const Matrices& m = matrices();
    measure(
        state,
        [&] {
          Eigen::SparseMatrix<double> L;
          igl::cotmatrix(m.V, m.F, L);
          return L;
        },
        peers::checkSparse<Eigen::SparseMatrix<double>>);
  });
  for (auto [name, type] : {std::pair{"quantity/vertexLumpedMassMatrix", igl::MASSMATRIX_TYPE_BARYCENTRIC},
                            std::pair{"quantity/vertexGalerkinMassMatrix", igl::MASSMATRIX_TYPE_FULL}}) {
    addCase(name, [type = type](benchmark::State& state) {
      const Matrices& m = matrices();
      measure(
          state,
          [&] {
            Eigen::SparseMatrix<double> M;
            igl::massmatrix(m.V, m.F, type, M);
            return M;
          },
          peers::checkSparse<Eigen::SparseMatrix<double>>);
    });
  }
}

} // namespace

int main(int argc, char** argv) {
  igl::default_num_threads(1); // the first call fixes the count igl::parallel_for uses
  return peers::peerMain(argc, argv, "libigl", registerCases);
}
