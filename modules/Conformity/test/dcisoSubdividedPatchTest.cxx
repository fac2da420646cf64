#include "dcisoSubdividedPatch.h"
#include "dcisoVector3.h"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>

namespace
{
using dciso::Cross;
using dciso::SubdividedPatch;
using dciso::Subtract;
using Point = SubdividedPatch::Point;
using Triangle = SubdividedPatch::Triangle;

double Norm(const Point & a)
{
  return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]);
}

struct Surface
{
  std::vector<Point> points;
  SubdividedPatch patch{ [this](std::uint32_t v) { return points[v]; } };

  std::uint32_t Add(const Point & p)
  {
    points.push_back(p);
    return std::uint32_t(points.size() - 1);
  }

  double Area() const
  {
    double area = 0;
    for (std::size_t k = 0; k < patch.Size(); ++k)
    {
      const Triangle & t = patch[k];
      area += 0.5 * Norm(Cross(Subtract(points[t[1]], points[t[0]]), Subtract(points[t[2]], points[t[0]])));
    }
    return area;
  }

  /** Six times the enclosed volume (the divergence theorem): the orientation's check. */
  double SixVolume() const
  {
    double volume = 0;
    for (std::size_t k = 0; k < patch.Size(); ++k)
    {
      const Triangle & t = patch[k];
      const Point c = Cross(points[t[1]], points[t[2]]);
      volume += points[t[0]][0] * c[0] + points[t[0]][1] * c[1] + points[t[0]][2] * c[2];
    }
    return volume;
  }

  /** Every half-edge once, and its twin present; V - E + F. */
  int ClosedEulerCharacteristic() const
  {
    std::set<std::pair<std::uint32_t, std::uint32_t>> halfEdges;
    std::set<std::uint32_t> vertices;
    for (std::size_t k = 0; k < patch.Size(); ++k)
    {
      const Triangle & t = patch[k];
      for (int e = 0; e < 3; ++e)
      {
        EXPECT_TRUE(halfEdges.emplace(t[e], t[(e + 1) % 3]).second);
        vertices.insert(t[e]);
      }
    }
    for (const auto & [a, b] : halfEdges)
    {
      EXPECT_EQ(halfEdges.count({ b, a }), 1u) << "edge " << a << "-" << b << " has no twin";
    }
    return int(vertices.size()) - int(halfEdges.size() / 2) + int(patch.Size());
  }
};

/** An octahedron, its faces outwards. */
void Octahedron(Surface & s)
{
  const std::uint32_t px = s.Add({ 1, 0, 0 }), nx = s.Add({ -1, 0, 0 }), py = s.Add({ 0, 1, 0 }),
                      ny = s.Add({ 0, -1, 0 }), pz = s.Add({ 0, 0, 1 }), nz = s.Add({ 0, 0, -1 });
  for (const Triangle & t : std::vector<Triangle>{ { px, py, pz },
                                                   { py, nx, pz },
                                                   { nx, ny, pz },
                                                   { ny, px, pz },
                                                   { py, px, nz },
                                                   { nx, py, nz },
                                                   { ny, nx, nz },
                                                   { px, ny, nz } })
  {
    s.patch.Add(t, 7);
  }
}

TEST(SubdividedPatch, SplitsKeepAClosedOrientedSurfaceWithItsAreaAndVolume)
{
  Surface s;
  Octahedron(s);
  const double area = s.Area(), volume = s.SixVolume();
  ASSERT_EQ(s.ClosedEulerCharacteristic(), 2);
  std::mt19937 random(3);
  std::uniform_real_distribution<double> unit(0.1, 0.9);
  for (int n = 0; n < 200; ++n)
  {
    const std::size_t k = random() % s.patch.Size();
    const Triangle t = s.patch[k];
    const Point a = s.points[t[0]], b = s.points[t[1]], c = s.points[t[2]];
    if (n % 2 == 0)
    {
      const double f = unit(random);
      const std::uint32_t p = s.Add({ a[0] + f * (b[0] - a[0]), a[1] + f * (b[1] - a[1]), a[2] + f * (b[2] - a[2]) });
      s.patch.SplitEdge(t[0], t[1], p);
    }
    else
    {
      double u = unit(random), v = unit(random);
      if (u + v > 0.95)
      {
        u = 1 - u;
        v = 1 - v;
      }
      u *= 0.9;
      v *= 0.9;
      const std::uint32_t p = s.Add({ a[0] + u * (b[0] - a[0]) + v * (c[0] - a[0]),
                                      a[1] + u * (b[1] - a[1]) + v * (c[1] - a[1]),
                                      a[2] + u * (b[2] - a[2]) + v * (c[2] - a[2]) });
      s.patch.SplitTriangle(k, p);
    }
  }
  EXPECT_EQ(s.patch.Size(), 8u + 2 * 100 + 2 * 100); // an edge split adds two pieces, a point inside two
  EXPECT_EQ(s.ClosedEulerCharacteristic(), 2);
  EXPECT_NEAR(s.Area(), area, 1e-12 * area);
  EXPECT_NEAR(s.SixVolume(), volume, 1e-12 * volume);
  // Every piece keeps its owner's tag and faces out like the face it lies in.
  for (std::size_t k = 0; k < s.patch.Size(); ++k)
  {
    const Triangle & t = s.patch[k];
    EXPECT_EQ(s.patch.Owner(k), 7u);
    const Point normal = Cross(Subtract(s.points[t[1]], s.points[t[0]]), Subtract(s.points[t[2]], s.points[t[0]]));
    const Point centroid{ s.points[t[0]][0] + s.points[t[1]][0] + s.points[t[2]][0],
                          s.points[t[0]][1] + s.points[t[1]][1] + s.points[t[2]][1],
                          s.points[t[0]][2] + s.points[t[1]][2] + s.points[t[2]][2] };
    EXPECT_GT(normal[0] * centroid[0] + normal[1] * centroid[1] + normal[2] * centroid[2], 0);
  }
}

TEST(SubdividedPatch, KeepsThePiecesOfOneTriangleDelaunayAndNeverFlipsAnEdgeBetweenTwo)
{
  // Two coplanar triangles whose shared edge is not a Delaunay edge of the square they make (a
  // long thin rhombus): the subdivision may not flip that edge, but inside each triangle the
  // pieces are the 2D Delaunay triangulation of its points (checked against all of them).
  Surface s;
  const std::uint32_t a = s.Add({ 0, 0, 0 }), b = s.Add({ 4, 0, 0 }), c = s.Add({ 2, 0.5, 0 }),
                      d = s.Add({ 2, -0.5, 0 });
  s.patch.Add({ a, b, c }, 0);
  s.patch.Add({ b, a, d }, 1);
  std::mt19937 random(5);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  for (int tries = 0; tries < 1000 && s.points.size() < 44; ++tries)
  {
    const Point p{ 0.2 + 3.6 * unit(random), (unit(random) - 0.5) * 0.8, 0 };
    // The piece that holds p strictly.
    for (std::size_t k = 0; k < s.patch.Size(); ++k)
    {
      const Triangle & t = s.patch[k];
      bool inside = true;
      for (int e = 0; e < 3; ++e)
      {
        const Point & u = s.points[t[e]];
        const Point & v = s.points[t[(e + 1) % 3]];
        inside = inside && Cross(Subtract(v, u), Subtract(p, u))[2] > 1e-3;
      }
      if (inside)
      {
        s.patch.SplitTriangle(k, s.Add(p));
        break;
      }
    }
  }
  ASSERT_EQ(s.points.size(), 44u);
  std::map<std::uint32_t, std::set<std::uint32_t>> pointsOf;
  for (std::size_t k = 0; k < s.patch.Size(); ++k)
  {
    for (const std::uint32_t v : s.patch[k])
    {
      pointsOf[s.patch.Owner(k)].insert(v);
    }
  }
  EXPECT_GE(s.patch.Find(a, b), 0); // the edge between the two triangles is there, both ways
  EXPECT_GE(s.patch.Find(b, a), 0);
  for (std::size_t k = 0; k < s.patch.Size(); ++k)
  {
    const Triangle & t = s.patch[k];
    double radius = 0;
    const Point centre = SubdividedPatch::Circumcentre(s.points[t[0]], s.points[t[1]], s.points[t[2]], radius);
    for (const std::uint32_t v : pointsOf[s.patch.Owner(k)])
    {
      if (v != t[0] && v != t[1] && v != t[2])
      {
        EXPECT_GE(Norm(Subtract(s.points[v], centre)), radius * (1 - 1e-9)) << "piece " << k << ", point " << v;
      }
    }
  }
}

TEST(SubdividedPatch, FindsTheCircumcentreAndTellsWhetherItIsInside)
{
  double radius = 0;
  const Point centre = SubdividedPatch::Circumcentre({ 0, 0, 1 }, { 2, 0, 1 }, { 0, 2, 1 }, radius);
  EXPECT_NEAR(centre[0], 1, 1e-15);
  EXPECT_NEAR(centre[1], 1, 1e-15);
  EXPECT_NEAR(centre[2], 1, 1e-15);
  EXPECT_NEAR(radius, std::sqrt(2.0), 1e-15);
  Point inner{};
  // A right triangle's circumcentre is on its hypotenuse: not inside.
  EXPECT_FALSE(SubdividedPatch::InnerCircumcentre({ 0, 0, 1 }, { 2, 0, 1 }, { 0, 2, 1 }, inner));
  EXPECT_TRUE(SubdividedPatch::InnerCircumcentre({ 0, 0, 0 }, { 2, 0, 0 }, { 1, 1.5, 0 }, inner));
  EXPECT_NEAR(inner[0], 1, 1e-15);
  EXPECT_FALSE(SubdividedPatch::InnerCircumcentre({ 0, 0, 0 }, { 2, 0, 0 }, { 1, 0.2, 0 }, inner));
  // A degenerate triangle has none.
  EXPECT_FALSE(SubdividedPatch::InnerCircumcentre({ 0, 0, 0 }, { 1, 0, 0 }, { 2, 0, 0 }, inner));
}

TEST(SubdividedPatch, RefusesAHalfEdgeTwice)
{
  Surface s;
  const std::uint32_t a = s.Add({ 0, 0, 0 }), b = s.Add({ 1, 0, 0 }), c = s.Add({ 0, 1, 0 }), d = s.Add({ 1, 1, 0 });
  s.patch.Add({ a, b, c }, 0);
  // Its own type: a subdivision that meets it is taken back (the refinement catches just this).
  EXPECT_THROW(s.patch.Add({ a, b, d }, 0), SubdividedPatch::SharedHalfEdge);
  EXPECT_EQ(s.patch.Size(), 1u);                              // the patch as before
  EXPECT_THROW(s.patch.SplitEdge(a, b, d), std::logic_error); // no triangle across a-b
}
TEST(SubdividedPatch, JoinsNeighboursInOnePlaneSoThatItsFlipsUndoAFanOfNeedles)
{
  // A fan of needles in the plane z = 0, as repeated edge splits leave one: an apex 10 away from a
  // chain of 11 points 0.01 apart on a slight arc. With its flat neighbours joined, the patch flips
  // across the needles' edges until the pieces are the 2D Delaunay triangulation of all 12 points
  // (its area, boundary and owner unchanged); without, the needles stay, every one.
  for (const bool join : { false, true })
  {
    SCOPED_TRACE(join ? "joined" : "not joined");
    std::vector<Point> points;
    SubdividedPatch patch([&](std::uint32_t v) { return points[v]; }, join);
    for (int i = 0; i <= 10; ++i)
    {
      const double x = 0.01 * (i - 5);
      points.push_back({ x, -(0.0025 - x * x) * 4.0, 0 });
    }
    points.push_back({ 0, 10, 0 });
    for (std::uint32_t i = 0; i < 10; ++i)
    {
      patch.Add({ i, i + 1, 11 }, 3);
    }
    ASSERT_EQ(patch.Size(), 10u);
    double area = 0;
    int needles = 0;
    for (std::size_t k = 0; k < patch.Size(); ++k)
    {
      const Triangle & t = patch[k];
      EXPECT_EQ(patch.Owner(k), 3u);
      const Point n = Cross(Subtract(points[t[1]], points[t[0]]), Subtract(points[t[2]], points[t[0]]));
      EXPECT_GT(n[2], 0); // all still face +z
      area += 0.5 * n[2];
      needles += t[0] == 11 || t[1] == 11 || t[2] == 11 ? 1 : 0;
      double radius = 0;
      const Point centre = SubdividedPatch::Circumcentre(points[t[0]], points[t[1]], points[t[2]], radius);
      bool empty = true;
      for (std::uint32_t v = 0; v < points.size(); ++v)
      {
        empty =
          empty && (v == t[0] || v == t[1] || v == t[2] || Norm(Subtract(points[v], centre)) >= radius * (1 - 1e-9));
      }
      EXPECT_EQ(empty, join) << "piece " << k;
    }
    // The boundary: the chain and the two long edges.
    for (std::uint32_t i = 0; i < 10; ++i)
    {
      EXPECT_GE(patch.Find(i, i + 1), 0);
    }
    EXPECT_GE(patch.Find(10, 11), 0);
    EXPECT_GE(patch.Find(11, 0), 0);
    double fan = 0;
    for (std::uint32_t i = 0; i < 10; ++i)
    {
      fan += 0.5 * Cross(Subtract(points[i + 1], points[i]), Subtract(points[11], points[i]))[2];
    }
    EXPECT_NEAR(area, fan, 1e-12);
    EXPECT_EQ(needles, join ? 1 : 10); // joined: one triangle from the apex to the chain's two ends
  }
}
} // namespace
