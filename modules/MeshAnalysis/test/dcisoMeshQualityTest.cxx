#include "dcisoMeshQuality.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace
{
constexpr double Degrees = 57.295779513082320876798154814105;
} // namespace

// The unit cube's 12 triangles are right isosceles triangles: angles 45, 45 and 90 degrees, edges
// 1 and sqrt 2.
TEST(MeshQuality, TrianglesOfTheUnitCubeHaveTheirAnalyticAngles)
{
  std::vector<double> p;
  for (int i = 0; i < 8; ++i)
    p.insert(p.end(), { double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1) });
  const std::vector<std::uint32_t> t{ 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                                      2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5 };
  const auto q = dciso::TriangleQuality(p, t);
  EXPECT_EQ(q.elements, 12u);
  EXPECT_NEAR(q.shortestEdge, 1.0, 1e-15);
  EXPECT_NEAR(q.longestEdge, std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(q.smallestAngle, 45.0, 1e-12);
  EXPECT_NEAR(q.largestAngle, 90.0, 1e-12);
  ASSERT_EQ(q.smallestAngleHistogram.size(), 12u);
  EXPECT_EQ(q.smallestAngleHistogram[9], 12u); // 45 degrees: the bin from 45 to 50
  EXPECT_EQ(q.largestRadiusRatio, 0.0);
}

// A needle: angles atan(1e-3) (two of them, almost) and almost 180.
TEST(MeshQuality, ANeedleTriangleHasItsSmallAngle)
{
  const std::vector<double> p{ 0, 0, 0, 2, 0, 0, 1, 1e-3, 0 };
  const auto q = dciso::TriangleQuality(p, { 0, 1, 2 });
  EXPECT_NEAR(q.smallestAngle, std::atan(1e-3) * Degrees, 1e-12);
  EXPECT_NEAR(q.largestAngle, 180.0 - 2 * std::atan(1e-3) * Degrees, 1e-10);
  EXPECT_EQ(q.smallestAngleHistogram[0], 1u);
}

// The regular tetrahedron: every dihedral angle acos(1/3), radius ratio 1. The corner of the unit
// cube: right angles at the three edges from the corner, acos(1/sqrt 3) at the other three, and
// R / (3 r) = (1 + sqrt 3) / 2.
TEST(MeshQuality, TetrahedraHaveTheirAnalyticDihedralAnglesAndRadiusRatio)
{
  const std::vector<double> regular{ 1, 1, 1, 1, -1, -1, -1, 1, -1, -1, -1, 1 };
  const std::vector<std::uint32_t> one{ 0, 1, 2, 3 };
  const auto r = dciso::TetrahedronQuality(regular.data(), one.data(), 1);
  EXPECT_EQ(r.elements, 1u);
  EXPECT_NEAR(r.smallestAngle, std::acos(1.0 / 3) * Degrees, 1e-12);
  EXPECT_NEAR(r.largestAngle, std::acos(1.0 / 3) * Degrees, 1e-12);
  EXPECT_NEAR(r.largestRadiusRatio, 1.0, 1e-14);
  EXPECT_NEAR(r.shortestEdge, std::sqrt(8.0), 1e-14);
  ASSERT_EQ(r.smallestAngleHistogram.size(), 15u);
  EXPECT_EQ(r.smallestAngleHistogram[14], 1u);

  const std::vector<double> corner{ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const auto c = dciso::TetrahedronQuality(corner.data(), one.data(), 1);
  EXPECT_NEAR(c.smallestAngle, std::acos(1 / std::sqrt(3.0)) * Degrees, 1e-12);
  EXPECT_NEAR(c.largestAngle, 90.0, 1e-12);
  EXPECT_NEAR(c.largestRadiusRatio, (1 + std::sqrt(3.0)) / 2, 1e-14);
  EXPECT_NEAR(c.shortestEdge, 1.0, 1e-15);
  EXPECT_NEAR(c.longestEdge, std::sqrt(2.0), 1e-15);
}

// A sliver, four points near a square's corners lifted alternately by +-h: two dihedral angles
// near 180 degrees and four small ones; only the selected tetrahedra count.
TEST(MeshQuality, ASliverIsFoundAndOnlySelectedTetrahedraCount)
{
  const double h = 1e-3;
  const std::vector<double> p{ 1, 0, h, -1, 0, h, 0, 1, -h, 0, -1, -h, 1, 1, 1, -1, 1, 1, 0, -1, 1, 0, 0, 3 };
  const std::vector<std::uint32_t> tets{ 0, 2, 1, 3, 4, 5, 6, 7 };
  const std::vector<std::uint8_t> second{ 0, 1 };
  const auto both = dciso::TetrahedronQuality(p.data(), tets.data(), 2);
  const auto secondOnly = dciso::TetrahedronQuality(p.data(), tets.data(), 2, second.data());
  EXPECT_EQ(both.elements, 2u);
  EXPECT_EQ(secondOnly.elements, 1u);
  // The sliver's dihedral angle at edge (0, 1): between the planes through it and (0, 1, +-h) ...
  // the faces (0, 1, 2) and (0, 1, 3) meet at 2 atan(2h) from flat: their angle is 180 - that.
  EXPECT_NEAR(both.largestAngle, 180.0 - 2 * std::atan(2 * h) * Degrees, 1e-9);
  EXPECT_LT(both.smallestAngle, 1.0);
  EXPECT_GT(secondOnly.smallestAngle, 10.0);
  EXPECT_GT(both.largestRadiusRatio, 100.0);
  EXPECT_LT(secondOnly.largestRadiusRatio, 10.0);
}

// A degenerate triangle (three points on a line) has angles 0, 0 and 180 degrees.
TEST(MeshQuality, ADegenerateTriangleHasAnglesZeroAndOneHundredEighty)
{
  const std::vector<double> p{ 0, 0, 0, 2, 0, 0, 1, 0, 0 };
  for (const std::vector<std::uint32_t> & t : { std::vector<std::uint32_t>{ 0, 1, 2 }, { 2, 0, 1 } })
  {
    const auto q = dciso::TriangleQuality(p, t);
    EXPECT_EQ(q.smallestAngle, 0.0);
    EXPECT_DOUBLE_EQ(q.largestAngle, 180.0);
  }
}

// A mesh without elements (an empty surface, or no tetrahedron selected) reports its edges and
// angles as 0, not as the infinity the minima start from: the reports write them to JSON, which
// has no infinity.
TEST(MeshQuality, AMeshWithoutElementsReportsZeroEdgesAndAngles)
{
  const auto triangles = dciso::TriangleQuality({}, {});
  const std::vector<double> p{ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1 };
  const std::vector<std::uint32_t> t{ 0, 1, 2, 3 };
  const std::vector<std::uint8_t> none{ 0 };
  const auto tetrahedra = dciso::TetrahedronQuality(p.data(), t.data(), 1, none.data());
  for (const auto & q : { triangles, tetrahedra })
  {
    EXPECT_EQ(q.elements, 0u);
    EXPECT_EQ(q.shortestEdge, 0.0);
    EXPECT_EQ(q.longestEdge, 0.0);
    EXPECT_EQ(q.smallestAngle, 0.0);
    EXPECT_EQ(q.largestAngle, 0.0);
  }
}
