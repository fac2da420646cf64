#include "dcisoCrossingTriangles.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/box_intersection_d.h>
#include <CGAL/intersections.h>

#include <algorithm>
#include <array>

namespace dciso
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;
using Box = CGAL::Box_intersection_d::Box_with_info_d<double, 3, std::uint32_t>;

/** Point `id` of `points` (x, y, z per point). */
Point PointAt(const double * points, std::uint32_t id)
{
  return Point(points[3 * id], points[3 * id + 1], points[3 * id + 2]);
}

/** Are the corners of triangle c collinear (a degenerate triangle)? */
bool Collinear(const double * points, const std::array<std::uint32_t, 3> & c)
{
  return CGAL::collinear(PointAt(points, c[0]), PointAt(points, c[1]), PointAt(points, c[2]));
}

/** Do the triangles with corners a and b (point ids into `points`: x, y, z per point) meet other
 * than in their common vertices? */
bool CornersCross(const double * points, const std::array<std::uint32_t, 3> & a, const std::array<std::uint32_t, 3> & b)
{
  const auto at = [&](std::uint32_t id) { return PointAt(points, id); };
  const auto triangle = [&](const std::array<std::uint32_t, 3> & c)
  { return Kernel::Triangle_3(at(c[0]), at(c[1]), at(c[2])); };
  std::array<int, 3> inB{ -1, -1, -1 }; // per corner of a, its corner in b
  int shared = 0;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      if (a[i] == b[j])
      {
        inB[i] = j;
        ++shared;
      }
    }
  }
  if (shared == 0)
  {
    return CGAL::do_intersect(triangle(a), triangle(b));
  }
  if (shared == 1)
  {
    // They meet beyond the common vertex v iff the edge opposite v of one meets the other.
    const int i = int(std::find_if(inB.begin(), inB.end(), [](int j) { return j >= 0; }) - inB.begin());
    const int j = inB[i];
    const Kernel::Segment_3 oppositeInA(at(a[(i + 1) % 3]), at(a[(i + 2) % 3]));
    const Kernel::Segment_3 oppositeInB(at(b[(j + 1) % 3]), at(b[(j + 2) % 3]));
    return CGAL::do_intersect(oppositeInA, triangle(b)) || CGAL::do_intersect(oppositeInB, triangle(a));
  }
  if (shared == 2)
  {
    // Across their common edge (p, q) they meet only if they lie in one plane on one side of it.
    const int r = int(std::find(inB.begin(), inB.end(), -1) - inB.begin());
    const std::uint32_t p = a[(r + 1) % 3], q = a[(r + 2) % 3];
    std::uint32_t other = b[0];
    for (const std::uint32_t x : b)
    {
      other = (x != p && x != q) ? x : other;
    }
    const Point pp = at(p), pq = at(q), pr = at(a[r]), ps = at(other);
    return CGAL::coplanar(pp, pq, pr, ps) && CGAL::coplanar_orientation(pp, pq, pr, ps) == CGAL::POSITIVE;
  }
  return true; // the same three vertices twice
}

class Crossings
{
public:
  Crossings(const std::vector<double> & points, const std::vector<std::uint32_t> & triangles)
    : m_Points(points)
    , m_Triangles(triangles)
  {
  }

  Point At(std::uint32_t id) const { return PointAt(m_Points.data(), id); }
  std::array<std::uint32_t, 3> Corners(std::uint32_t t) const
  {
    return { m_Triangles[3 * t], m_Triangles[3 * t + 1], m_Triangles[3 * t + 2] };
  }
  bool Degenerate(std::uint32_t t) const { return Collinear(m_Points.data(), Corners(t)); }
  Box BoxOf(std::uint32_t t) const
  {
    const auto c = Corners(t);
    return Box(At(c[0]).bbox() + At(c[1]).bbox() + At(c[2]).bbox(), t);
  }

  /** Do triangles s and t meet other than in their common vertices? */
  bool Cross(std::uint32_t s, std::uint32_t t) const { return CornersCross(m_Points.data(), Corners(s), Corners(t)); }

private:
  const std::vector<double> & m_Points;
  const std::vector<std::uint32_t> & m_Triangles;
};
} // namespace

bool TrianglesCross(const double * points,
                    const std::array<std::uint32_t, 3> & a,
                    const std::array<std::uint32_t, 3> & b)
{
  return !Collinear(points, a) && !Collinear(points, b) && CornersCross(points, a, b);
}

std::size_t CountCrossingTrianglePairs(const std::vector<double> & points,
                                       const std::vector<std::uint32_t> & triangles,
                                       const std::vector<std::uint32_t> & suspects)
{
  const Crossings crossings(points, triangles);
  const std::size_t n = triangles.size() / 3;
  std::vector<char> suspect(n, 0);
  std::vector<Box> suspectBoxes, allBoxes;
  for (const std::uint32_t s : suspects)
  {
    if (s < n && !suspect[s] && !crossings.Degenerate(s))
    {
      suspect[s] = 1;
      suspectBoxes.push_back(crossings.BoxOf(s));
    }
  }
  if (suspectBoxes.empty())
  {
    return 0;
  }
  allBoxes.reserve(n);
  for (std::uint32_t t = 0; t < n; ++t)
  {
    if (!crossings.Degenerate(t))
    {
      allBoxes.push_back(crossings.BoxOf(t));
    }
  }
  std::size_t count = 0;
  CGAL::box_intersection_d(suspectBoxes.begin(),
                           suspectBoxes.end(),
                           allBoxes.begin(),
                           allBoxes.end(),
                           [&](const Box & a, const Box & b)
                           {
                             const std::uint32_t s = a.info(), t = b.info();
                             // A pair of two suspects is met twice: counted from its smaller one.
                             if (s != t && (!suspect[t] || s < t) && crossings.Cross(s, t))
                             {
                               ++count;
                             }
                           });
  return count;
}
} // namespace dciso
