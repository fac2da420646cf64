#include "dcisoRepairCandidates.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace dciso
{
namespace
{
/** The mean of the points' positions. */
Point Centroid(const std::vector<std::uint32_t> & ids, const PointPositions & at)
{
  Point c{ 0, 0, 0 };
  for (const std::uint32_t v : ids)
  {
    const Point q = at(v);
    for (int a = 0; a < 3; ++a)
    {
      c[a] += q[a] / double(ids.size());
    }
  }
  return c;
}

/** Strictly inside the loop's cube, RefinementLimits::InsideCubeMargin from every face. */
bool InsideCube(const LoopState & loop, const Point & p)
{
  bool in = true;
  for (int a = 0; a < 3; ++a)
  {
    in = in && p[a] > loop.origin[a] + RefinementLimits::InsideCubeMargin &&
         p[a] < loop.origin[a] + 1 - RefinementLimits::InsideCubeMargin;
  }
  return in;
}

} // namespace

/** Rings of points around a tube, one point per vertex q of either cycle C (the other one is
 * D): at a fraction t of the way from C's centroid to D's, pushed out by `factor` times the
 * blend (1 - t) (q - centroid C) + t (q' - centroid D), q' the vertex of D nearest to q. One
 * ring at t = 1/2, 1/3 or 2/3, then stacks of 2 to 4 evenly spaced rings; only rings strictly
 * inside the cube. */
std::vector<std::vector<Point>> TubeRings(const LoopState & loop, const PointPositions & at)
{
  const std::array<Point, 2> centre{ Centroid(loop.cycles[0], at), Centroid(loop.cycles[1], at) };
  auto ring = [&](int c, double t, double factor)
  {
    std::vector<Point> points;
    for (const std::uint32_t v : loop.cycles[c])
    {
      const Point q = at(v);
      Point nearest{};
      double best = 1e300;
      for (const std::uint32_t w : loop.cycles[1 - c])
      {
        const Point r = at(w);
        const double d = std::hypot(q[0] - r[0], q[1] - r[1], q[2] - r[2]);
        if (d < best)
        {
          best = d;
          nearest = r;
        }
      }
      Point p;
      for (int a = 0; a < 3; ++a)
      {
        const double middle = centre[c][a] + t * (centre[1 - c][a] - centre[c][a]);
        p[a] = middle + factor * ((1 - t) * (q[a] - centre[c][a]) + t * (nearest[a] - centre[1 - c][a]));
      }
      if (!InsideCube(loop, p))
      {
        return std::vector<Point>{};
      }
      points.push_back(p);
    }
    return points;
  };
  std::vector<std::vector<Point>> rings;
  for (const double t : { 0.5, 1.0 / 3, 2.0 / 3 })
  {
    for (const double factor : { 1.0, 0.7, 0.4, 1.5 })
    {
      for (int c = 0; c < 2; ++c)
      {
        if (auto r = ring(c, t, factor); !r.empty())
        {
          rings.push_back(std::move(r));
        }
      }
    }
  }
  // Stacks of 2, 3 and 4 rings, evenly spaced.
  for (int stack = 2; stack <= 4; ++stack)
  {
    for (const double factor : { 1.0, 0.7, 1.5 })
    {
      for (int c = 0; c < 2; ++c)
      {
        std::vector<Point> all;
        for (int k = 1; k <= stack; ++k)
        {
          const auto r = ring(c, double(k) / (stack + 1), factor);
          if (r.empty())
          {
            all.clear();
            break;
          }
          all.insert(all.end(), r.begin(), r.end());
        }
        if (!all.empty())
        {
          rings.push_back(std::move(all));
        }
      }
    }
  }
  return rings;
}

/** Stacks of rings growing from the cube corner each cycle of a tube surrounds (the corner
 * nearest its centroid): copies of the cycle scaled about that corner by g, g^2, ... (g = 2 or
 * 1.5; each vertex until it is CornerRingReach from the corner), pushed into the cube along the corner's
 * diagonal by a fifth of their distance to it. One stack per cycle, then both. */
std::vector<std::vector<Point>> CornerRings(const LoopState & loop, const PointPositions & at)
{
  std::array<std::vector<std::vector<Point>>, 2> stacks; // per cycle, per growth factor
  const std::array<double, 2> growth{ 2.0, 1.5 };
  for (int c = 0; c < 2; ++c)
  {
    const Point centroid = Centroid(loop.cycles[c], at);
    Point corner, inward;
    for (int a = 0; a < 3; ++a)
    {
      corner[a] = loop.origin[a] + (centroid[a] - loop.origin[a] < 0.5 ? 0 : 1);
      inward[a] = (corner[a] == loop.origin[a] ? 1 : -1) / std::sqrt(3.0);
    }
    double smallest = 1e300;
    for (const std::uint32_t v : loop.cycles[c])
    {
      const Point q = at(v);
      smallest = std::min(smallest, std::hypot(q[0] - corner[0], q[1] - corner[1], q[2] - corner[2]));
    }
    for (const double g : growth)
    {
      std::vector<Point> stack;
      for (double scale = g; scale * smallest < RefinementLimits::CornerRingReach; scale *= g)
      {
        for (const std::uint32_t v : loop.cycles[c])
        {
          const Point q = at(v);
          const double d = std::hypot(q[0] - corner[0], q[1] - corner[1], q[2] - corner[2]);
          if (scale * d / g >= RefinementLimits::CornerRingReach)
          {
            continue; // reached the cap in an earlier ring
          }
          const double k = std::min(scale, RefinementLimits::CornerRingReach / d);
          Point p;
          for (int a = 0; a < 3; ++a)
          {
            p[a] = corner[a] + k * (q[a] - corner[a]) + 0.2 * k * d * inward[a];
          }
          if (InsideCube(loop, p))
          {
            stack.push_back(p);
          }
        }
      }
      stacks[c].push_back(std::move(stack));
    }
  }
  std::vector<std::vector<Point>> out;
  for (std::size_t k = 0; k < growth.size(); ++k)
  {
    const auto & a = stacks[0][k];
    const auto & b = stacks[1][k];
    for (const auto & one : { a, b })
    {
      if (!one.empty())
      {
        out.push_back(one);
      }
    }
    if (!a.empty() && !b.empty())
    {
      std::vector<Point> both = a;
      both.insert(both.end(), b.begin(), b.end());
      out.push_back(both);
    }
  }
  return out;
}

/** Where a point inside the cube may make the loop's disk (or annulus) of facets: the centroid
 * of the boundary, points shifted from it along the loop's normal and towards each boundary
 * vertex, the centroids of the present triangles, the midpoints of the tube's rungs, then a
 * 5 x 5 x 5 grid over the cube by distance to the centroid. All strictly inside the cube. */
std::vector<Point> RepairCandidates(const LoopState & loop, const PointPositions & at)
{
  std::vector<std::uint32_t> boundary;
  for (const auto & cycle : loop.cycles)
  {
    boundary.insert(boundary.end(), cycle.begin(), cycle.end());
  }
  const Point c = Centroid(boundary, at);
  std::vector<Point> list{ c };
  auto along = [&](const Point & from, const Point & to, double t) {
    return Point{ from[0] + t * (to[0] - from[0]), from[1] + t * (to[1] - from[1]), from[2] + t * (to[2] - from[2]) };
  };
  if (!loop.tube)
  {
    // Newell's normal of the cycle.
    const auto & cycle = loop.cycles[0];
    Point normal{ 0, 0, 0 };
    double perimeter = 0;
    for (std::size_t j = 0; j < cycle.size(); ++j)
    {
      const Point a = at(cycle[j]), b = at(cycle[(j + 1) % cycle.size()]);
      normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
      normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
      normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
      perimeter += std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
    }
    const double length = std::hypot(normal[0], normal[1], normal[2]);
    if (length > 0)
    {
      for (const double shift : { 1.0, -1.0, 2.0, -2.0, 3.0, -3.0 })
      {
        const double s = shift * 0.05 * perimeter / length;
        list.push_back({ c[0] + s * normal[0], c[1] + s * normal[1], c[2] + s * normal[2] });
      }
    }
  }
  else
  {
    for (const std::uint32_t a : loop.cycles[0])
    {
      for (const std::uint32_t b : loop.cycles[1])
      {
        list.push_back(along(at(a), at(b), 0.5));
      }
    }
  }
  for (const std::uint32_t v : boundary)
  {
    list.push_back(along(c, at(v), 0.3));
  }
  for (const auto & t : loop.triangles)
  {
    const Point a = at(t[0]), b = at(t[1]), d = at(t[2]);
    list.push_back({ (a[0] + b[0] + d[0]) / 3, (a[1] + b[1] + d[1]) / 3, (a[2] + b[2] + d[2]) / 3 });
  }
  std::vector<Point> grid;
  for (int i = 0; i < 5; ++i)
  {
    for (int j = 0; j < 5; ++j)
    {
      for (int k = 0; k < 5; ++k)
      {
        grid.push_back(
          { loop.origin[0] + (i + 0.5) / 5, loop.origin[1] + (j + 0.5) / 5, loop.origin[2] + (k + 0.5) / 5 });
      }
    }
  }
  auto distance = [&](const Point & p) { return std::hypot(p[0] - c[0], p[1] - c[1], p[2] - c[2]); };
  std::stable_sort(
    grid.begin(), grid.end(), [&](const Point & p, const Point & q) { return distance(p) < distance(q); });
  list.insert(list.end(), grid.begin(), grid.end());
  std::vector<Point> inside;
  std::set<Point> seen;
  for (const Point & p : list)
  {
    if (InsideCube(loop, p) && seen.insert(p).second)
    {
      inside.push_back(p);
    }
  }
  return inside;
}
} // namespace dciso
