// Vector2 / Vector3 semantics (docs/CONVENTIONS.md).
#include "geometrycentral/utilities/utilities.h"
#include "geometrycentral/utilities/vector2.h"
#include "geometrycentral/utilities/vector3.h"

#include <gtest/gtest.h>

#include <type_traits>
#include <unordered_set>

using namespace geometrycentral;

TEST(Vector2, IsPodAndComplex) {
  static_assert(std::is_pod<Vector2>::value, "Vector2 must be POD");
  Vector2 a{1., 2.}, b{3., -1.};
  Vector2 p = a * b; // (1+2i)(3−i) = 5 + 5i
  EXPECT_DOUBLE_EQ(p.x, 5.);
  EXPECT_DOUBLE_EQ(p.y, 5.);
  Vector2 q = p / b;
  EXPECT_NEAR(q.x, 1., 1e-15);
  EXPECT_NEAR(q.y, 2., 1e-15);
  EXPECT_DOUBLE_EQ(Vector2::fromAngle(PI / 2).y, 1.);
  EXPECT_NEAR((Vector2{0., 1.}.arg()), PI / 2, 1e-15);
  EXPECT_EQ(Vector2({1., 0.}).rotate90(), (Vector2{0., 1.}));
  Vector2 cw = (Vector2{1., 0.}).rotateCW(PI / 2);
  EXPECT_NEAR(cw.y, -1., 1e-15);
  EXPECT_NEAR((Vector2{1., 0.}.rotate(PI / 2).y), -1., 1e-15); // deprecated rotate() is clockwise
  EXPECT_NEAR(cross(Vector2{1., 0.}, (Vector2{0., 1.})), 1., 0.);
  EXPECT_NEAR((orientedAngle(Vector2{1., 0.}, Vector2{0., -1.})), -PI / 2, 1e-15);
  Vector2 inv = Vector2{0., 2.}.inv(); // 1/(2i) = −i/2
  EXPECT_NEAR(inv.y, -0.5, 1e-15);
  EXPECT_NEAR((Vector2{0., 1.}.pow(2.).x), -1., 1e-15);
  EXPECT_FALSE(Vector2::undefined().isDefined());
  EXPECT_FALSE(Vector2::infinity().isFinite());
  Vector2 z{3., 4.};
  EXPECT_EQ(z.normalizeCutoff(10.), z);
  EXPECT_NEAR(z.normalizeCutoff(1.).norm(), 1., 1e-15);
  std::complex<double> c = z;
  EXPECT_EQ(c, std::complex<double>(3., 4.));
  EXPECT_EQ(std::to_string(Vector2{1., 2.}), "<1, 2>");
  Vector2 s = 2. * z;
  s *= Vector2{0., 1.}; // complex: (6+8i)·i = −8 + 6i
  EXPECT_EQ(s, (Vector2{-8., 6.}));
}

TEST(Vector3, IsPodAndGeometry) {
  static_assert(std::is_pod<Vector3>::value, "Vector3 must be POD");
  Vector3 x{1., 0., 0.}, y{0., 1., 0.}, z{0., 0., 1.};
  EXPECT_EQ(cross(x, y), z);
  EXPECT_DOUBLE_EQ(dot(x + y, y), 1.);
  Vector3 r = x.rotateAround(z, PI / 2);
  EXPECT_NEAR(r.x, 0., 1e-15);
  EXPECT_NEAR(r.y, 1., 1e-15);
  EXPECT_EQ(z.rotateAround(z, 1.), z); // parallel part only
  EXPECT_NEAR(angleInPlane(x, y, z), PI / 2, 1e-15);
  EXPECT_NEAR(angleInPlane(x, -1. * y, z), -PI / 2, 1e-15);
  for (Vector3 n : {z, Vector3{1., 2., 3.}, x, Vector3{0.95, 0.1, 0.}}) {
    auto basis = n.buildTangentBasis();
    EXPECT_NEAR(basis[0].norm(), 1., 1e-14);
    EXPECT_NEAR(basis[1].norm(), 1., 1e-14);
    EXPECT_NEAR(dot(basis[0], basis[1]), 0., 1e-14);
    Vector3 c = cross(basis[0], basis[1]);
    EXPECT_NEAR((c - unit(n)).norm(), 0., 1e-14); // right-handed
  }
  EXPECT_NEAR((Vector3{1., 1., 0.}.removeComponent(x).x), 0., 0.);
  EXPECT_NEAR((angle(x, Vector3{1., 1., 0.})), PI / 4, 1e-15);
  EXPECT_EQ(std::to_string(Vector3{1., 2., 3.}), "<1, 2, 3>");
  std::unordered_set<Vector3> set{x, y, x};
  EXPECT_EQ(set.size(), 2u);
  EXPECT_EQ(componentwiseMax(x, y), (Vector3{1., 1., 0.}));
}
