#include "dcisoLoopTriangulation.h"
#include "dcisoPolygonTriangulationDP.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>

#include <cmath>

namespace dciso
{
namespace
{
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = Kernel::Point_3;

Point ToPoint(const LocalPoint & p)
{
  return Point(p[0], p[1], p[2]);
}

/** CGAL's orientation(a, b, c, d), exact: a floating-point determinant whose sign is certified by
 * Shewchuk's error bound for orient3d (stage A), and CGAL's exact predicate where it is not. */
int ExactOrientation(const Point & a, const Point & b, const Point & c, const Point & d)
{
  // Shewchuk's orient3d(a, b, c, d) = det[a - d; b - d; c - d] = -CGAL::orientation(a, b, c, d).
  const double adx = a.x() - d.x(), bdx = b.x() - d.x(), cdx = c.x() - d.x();
  const double ady = a.y() - d.y(), bdy = b.y() - d.y(), cdy = c.y() - d.y();
  const double adz = a.z() - d.z(), bdz = b.z() - d.z(), cdz = c.z() - d.z();
  const double bdxcdy = bdx * cdy, cdxbdy = cdx * bdy;
  const double cdxady = cdx * ady, adxcdy = adx * cdy;
  const double adxbdy = adx * bdy, bdxady = bdx * ady;
  const double det = adz * (bdxcdy - cdxbdy) + bdz * (cdxady - adxcdy) + cdz * (adxbdy - bdxady);
  const double permanent = (std::abs(bdxcdy) + std::abs(cdxbdy)) * std::abs(adz) +
                           (std::abs(cdxady) + std::abs(adxcdy)) * std::abs(bdz) +
                           (std::abs(adxbdy) + std::abs(bdxady)) * std::abs(cdz);
  constexpr double epsilon = 1.1102230246251565e-16; // 2^-53
  constexpr double boundA = (7.0 + 56.0 * epsilon) * epsilon;
  const double bound = boundA * permanent;
  if (det > bound)
  {
    return -1;
  }
  if (-det > bound)
  {
    return 1;
  }
  return static_cast<int>(CGAL::orientation(a, b, c, d));
}

/** +1 when `other` lies on the fat side of the outward triangle (a, b, c), 0 on its plane, -1 otherwise. */
int FatSide(const Point & a, const Point & b, const Point & c, const Point & other, bool innerIsFat)
{
  const int o = ExactOrientation(a, b, c, other);
  return innerIsFat ? -o : o;
}
} // namespace

int Orientation(const LocalPoint & a, const LocalPoint & b, const LocalPoint & c, const LocalPoint & d)
{
  return ExactOrientation(ToPoint(a), ToPoint(b), ToPoint(c), ToPoint(d));
}

LoopTriangulationOutcome TriangulateLoopOnHull(const LocalPoint * points,
                                               int size,
                                               bool innerIsFat,
                                               LoopTriangle * triangles)
{
  LoopTriangulationOutcome outcome;
  outcome.numberOfTriangles = size - 2;
  if (size == 3)
  {
    triangles[0] = { 0, 1, 2 };
    return outcome;
  }
  std::array<Point, MaximumLoopSize> p;
  for (int i = 0; i < size; ++i)
  {
    p[i] = ToPoint(points[i]);
  }
  if (size == 4)
  {
    // Lemma 1 for a quadrilateral: one orientation decides the diagonal.
    const int side = FatSide(p[0], p[1], p[2], p[3], innerIsFat);
    if (side >= 0)
    {
      triangles[0] = { 0, 1, 2 };
      triangles[1] = { 0, 2, 3 };
    }
    else
    {
      triangles[0] = { 0, 1, 3 };
      triangles[1] = { 1, 2, 3 };
    }
    outcome.ties = side == 0 ? 2 : 0;
    return outcome;
  }
  auto verdict = [&](int i, int j, int m)
  {
    bool tie = false;
    for (int x = 0; x < size; ++x)
    {
      if (x == i || x == j || x == m)
      {
        continue;
      }
      const int side = FatSide(p[i], p[j], p[m], p[x], innerIsFat);
      if (side < 0)
      {
        return TriangleVerdict::Invalid;
      }
      tie = tie || side == 0;
    }
    return tie ? TriangleVerdict::Tie : TriangleVerdict::Strict;
  };
  if (!TriangulatePolygonByChords(size, verdict, triangles, outcome.ties))
  {
    outcome.failed = true;
    for (int i = 1; i + 1 < size; ++i)
    {
      triangles[i - 1] = { 0, static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(i + 1) };
    }
  }
  return outcome;
}

LoopTriangulationOutcome TriangulateTubeOnHull(const LocalPoint * loopA,
                                               const LocalPoint * loopB,
                                               const LocalPoint & fatCornerA,
                                               const LocalPoint & fatCornerB,
                                               bool innerIsFat,
                                               LoopTriangle * triangles)
{
  // Vertices 0-2: loop A, 3-5: loop B, 6-7: the two fat corners.
  std::array<Point, 8> p;
  for (int i = 0; i < 3; ++i)
  {
    p[i] = ToPoint(loopA[i]);
    p[3 + i] = ToPoint(loopB[i]);
  }
  p[6] = ToPoint(fatCornerA);
  p[7] = ToPoint(fatCornerB);
  auto verdict = [&](const LoopTriangle & t)
  {
    bool tie = false;
    for (int x = 0; x < 8; ++x)
    {
      if (x == t[0] || x == t[1] || x == t[2])
      {
        continue;
      }
      const int side = FatSide(p[t[0]], p[t[1]], p[t[2]], p[x], innerIsFat);
      if (side < 0)
      {
        return TriangleVerdict::Invalid;
      }
      tie = tie || side == 0;
    }
    return tie ? TriangleVerdict::Tie : TriangleVerdict::Strict;
  };
  LoopTriangulationOutcome best;
  best.numberOfTriangles = 6;
  if (!TriangulateBand(verdict, triangles, best.ties))
  {
    // Never observed: fall back to the alternating band (A, B, A, B, A, B steps from rung
    // (a0, b0)), which is still a closed annulus, so the surface stays a closed manifold.
    best.failed = true;
    int i = 0, j = 0;
    for (int s = 0; s < 6; ++s)
    {
      triangles[s] = BandStep(s % 2 == 0, i, j);
    }
  }
  return best;
}

CubeTriangulationOutcome TriangulateCube(unsigned configuration,
                                         const CubeConfigurationTable & table,
                                         const LocalPoint * edgePoints,
                                         LoopTriangle * triangles)
{
  const CubeConfiguration & conf = table[configuration];
  const bool innerIsFat = InnerIsFat(table.Pair());
  CubeTriangulationOutcome outcome;
  std::array<std::array<LocalPoint, MaximumLoopSize>, MaximumLoopsPerCube> local;
  for (int l = 0; l < conf.numberOfLoops; ++l)
  {
    for (int i = 0; i < conf.loops[l].size; ++i)
    {
      local[l][i] = edgePoints[conf.loops[l].edges[i]];
    }
  }
  if (conf.tube)
  {
    // Each edge of a tube loop joins the fat corner it surrounds to a thin corner.
    auto fatCorner = [&](int edgeId)
    {
      const CubeEdge & e = CubeEdges()[edgeId];
      const int c = (((configuration >> e.corner0) & 1u) != 0) == innerIsFat ? e.corner0 : e.corner1;
      return LocalPoint{ double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1) };
    };
    const LoopTriangulationOutcome o = TriangulateTubeOnHull(local[0].data(),
                                                             local[1].data(),
                                                             fatCorner(conf.loops[0].edges[0]),
                                                             fatCorner(conf.loops[1].edges[0]),
                                                             innerIsFat,
                                                             triangles);
    for (int t = 0; t < 6; ++t)
    {
      for (auto & v : triangles[t])
      {
        v = v < 3 ? conf.loops[0].edges[v] : conf.loops[1].edges[v - 3];
      }
    }
    outcome.numberOfTriangles = 6;
    outcome.ties = o.ties;
    outcome.failures = o.failed;
    return outcome;
  }
  for (int l = 0; l < conf.numberOfLoops; ++l)
  {
    const int k = conf.loops[l].size;
    LoopTriangle * out = triangles + outcome.numberOfTriangles;
    const LoopTriangulationOutcome o = TriangulateLoopOnHull(local[l].data(), k, innerIsFat, out);
    for (int t = 0; t < o.numberOfTriangles; ++t)
    {
      for (auto & v : out[t])
      {
        v = conf.loops[l].edges[v];
      }
    }
    outcome.numberOfTriangles += o.numberOfTriangles;
    outcome.ties += o.ties;
    outcome.failures += o.failed;
    outcome.loopsOfFourOrMore += k >= 4;
  }
  return outcome;
}

} // namespace dciso
