// Invalid input to the mesh constructors: each problem gets its own message naming the elements.

#include "test_support.h"

#include <gtest/gtest.h>

using namespace geometrycentral;
using namespace geometrycentral::surface;
using namespace meshq_test;

namespace {

using Polygons = std::vector<std::vector<size_t>>;

} // namespace

TEST(MeshConstructionErrors, BothKinds) {
  for (bool manifold : {false, true}) {
    auto build = [&](const Polygons& p) {
      return [p, manifold]() {
        if (manifold) {
          ManifoldSurfaceMesh m(p);
        } else {
          SurfaceMesh m(p);
        }
      };
    };
    std::string msg = errorOf(build({{0, 1, 2}, {0, 2}}));
    EXPECT_NE(msg.find("face 1 has 2 vertices"), std::string::npos) << msg;
    msg = errorOf(build({{0, 1, 2}, {0, 2, 0}}));
    EXPECT_NE(msg.find("face 1 repeats vertex 0"), std::string::npos) << msg;
    msg = errorOf(build({{0, 1, 3}, {0, 3, 1}}));
    EXPECT_NE(msg.find("vertex 2 is not referenced"), std::string::npos) << msg;
    msg = errorOf(build({{0, 1, size_t(1) << 60}}));
    EXPECT_NE(msg.find("out of range"), std::string::npos) << msg; // no huge allocation
    msg = errorOf(build({{0, 1, INVALID_IND}}));
    EXPECT_NE(msg.find("out of range"), std::string::npos) << msg;
  }
  EXPECT_NO_THROW(SurfaceMesh(Polygons{}));
  EXPECT_NO_THROW(ManifoldSurfaceMesh(Polygons{}));
}

TEST(MeshConstructionErrors, NonManifoldEdge) {
  std::string msg = errorOf([] { ManifoldSurfaceMesh m(nonManifoldFan(3).polygons); });
  EXPECT_NE(msg.find("non-manifold edge between vertices 0 and 1"), std::string::npos) << msg;
  EXPECT_NE(msg.find("3 faces (0, 1, 2)"), std::string::npos) << msg;
}

TEST(MeshConstructionErrors, FlippedFaceIsNotCalledNonManifold) {
  std::string msg = errorOf([] { ManifoldSurfaceMesh m(flippedFaceTet().polygons); });
  EXPECT_NE(msg.find("inconsistent face orientation"), std::string::npos) << msg;
  EXPECT_NE(msg.find("flipping face 2 "), std::string::npos) << msg;
  EXPECT_EQ(msg.find("non-manifold"), std::string::npos) << msg;
}

TEST(MeshConstructionErrors, MobiusStripIsNotOrientable) {
  std::string msg = errorOf([] { ManifoldSurfaceMesh m(mobiusStrip(8, 2).polygons); });
  EXPECT_NE(msg.find("not orientable"), std::string::npos) << msg;
}

TEST(MeshConstructionErrors, BowtieAndHourglassVertices) {
  std::string msg = errorOf([] { ManifoldSurfaceMesh m(bowtie().polygons); });
  EXPECT_NE(msg.find("non-manifold vertex 0"), std::string::npos) << msg;
  msg = errorOf([] { ManifoldSurfaceMesh m(hourglass().polygons); });
  EXPECT_NE(msg.find("non-manifold vertex 0"), std::string::npos) << msg;
  EXPECT_NE(msg.find("more than one fan"), std::string::npos) << msg;
}

TEST(MeshConstructionErrors, Twins) {
  Polygons square{{0, 1, 2}, {0, 2, 3}};
  using Twins = std::vector<std::vector<std::tuple<size_t, size_t>>>;
  const size_t X = INVALID_IND;
  Twins good{{{X, X}, {X, X}, {1, 0}}, {{0, 2}, {X, X}, {X, X}}};
  ManifoldSurfaceMesh mesh(square, good);
  mesh.validateConnectivity();
  EXPECT_EQ(mesh.nEdges(), 5u);
  EXPECT_EQ(mesh.nBoundaryLoops(), 1u);
  Twins oneSided{{{X, X}, {X, X}, {1, 0}}, {{X, X}, {X, X}, {X, X}}};
  EXPECT_NE(errorOf([&] { ManifoldSurfaceMesh m(square, oneSided); }).find("not glued back"), std::string::npos);
  Twins wrongSide{{{1, 1}, {X, X}, {X, X}}, {{X, X}, {0, 0}, {X, X}}};
  EXPECT_NE(errorOf([&] { ManifoldSurfaceMesh m(square, wrongSide); }).find("opposite direction"), std::string::npos);
  EXPECT_NE(errorOf([&] { SurfaceMesh m(square, good); }).find("not implemented"), std::string::npos);
}
