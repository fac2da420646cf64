// The subdivision: the last resort, a conforming Delaunay refinement of the patch itself.
#include "dcisoRefinement.h"
#include "dcisoSubdividedPatch.h"

#include <queue>

namespace dciso
{
/** The last resort after the merge: a conforming Delaunay refinement of the surface itself. The
 * loop's triangles are subdivided (SubdividedPatch), with points on them, until each piece is a
 * facet, the largest piece that is not a facet first (SubdivisionPoint says where). The loop
 * across a split edge joins the patch, and so does every loop a new point breaks (an insertion
 * destroys facets between its Delaunay neighbours only). The surface keeps its shape and its
 * topology by construction. After `maximumPoints` points, or at a point that is a vertex already
 * (the pieces have shrunk to rounding), everything is taken back. */
bool Refinement::Subdivide(std::size_t i, std::size_t maximumPoints)
{
  SubdividedPatch patch([&](std::uint32_t v) { return Physical(v); });
  std::map<std::uint32_t, LoopState> saved;
  // Per piece: its circumradius if it is not a facet, else -1; and the pieces that are not
  // facets, largest first (lowest index among equals; entries whose piece changed are skipped).
  std::vector<double> defect;
  std::priority_queue<std::pair<double, long>> queue;
  auto check = [&](std::size_t k)
  {
    double radius = -1;
    if (!m_Delaunay.IsFacet(patch[k][0], patch[k][1], patch[k][2]))
    {
      SubdividedPatch::Circumcentre(Physical(patch[k][0]), Physical(patch[k][1]), Physical(patch[k][2]), radius);
      queue.emplace(radius, -long(k));
    }
    defect[k] = radius;
  };
  auto checkChanged = [&]()
  {
    defect.resize(patch.Size(), -1);
    for (const std::size_t k : patch.TakeChanged())
    {
      check(k);
    }
  };
  auto pull = [&](std::uint32_t j)
  {
    j = Absorber(j);
    if (saved.emplace(j, Loop(j)).second)
    {
      for (const Triangle & t : Loop(j).triangles)
      {
        patch.Add(t, j);
      }
    }
  };
  // Pulls the loop outside the patch with the half-edge b -> a.
  auto pullAcross = [&](std::uint32_t a, std::uint32_t b)
  {
    ForLoopsOfVertex(a,
                     [&](std::uint32_t j)
                     {
                       bool has = false;
                       ForTriangles(Absorber(j),
                                    [&](const Triangle & t)
                                    {
                                      for (int k = 0; k < 3; ++k)
                                      {
                                        has = has || (t[k] == b && t[(k + 1) % 3] == a);
                                      }
                                    });
                       if (has && patch.Find(b, a) < 0)
                       {
                         pull(j);
                       }
                     });
    return patch.Find(b, a) >= 0;
  };
  std::vector<std::uint32_t> added;
  bool ok = true;
  pull(std::uint32_t(i));
  checkChanged();
  for (;;)
  {
    while (!queue.empty() && defect[std::size_t(-queue.top().second)] != queue.top().first)
    {
      queue.pop();
    }
    if (queue.empty())
    {
      break;
    }
    const std::size_t k = std::size_t(-queue.top().second);
    const Triangle t = patch[k];
    int edge = -1;
    const Point at = SubdivisionPoint(t, edge);
    std::uint32_t id = 0;
    ok = added.size() < maximumPoints && (edge < 0 || pullAcross(t[edge], t[(edge + 1) % 3]));
    try
    {
      id = ok ? AddPoint(at, t[0]) : 0;
    }
    catch (const std::invalid_argument &)
    {
      ok = false;
    }
    if (!ok)
    {
      break;
    }
    added.push_back(id);
    if (edge >= 0)
    {
      patch.SplitEdge(t[edge], t[(edge + 1) % 3], id);
    }
    else
    {
      patch.SplitTriangle(k, id);
    }
    checkChanged();
    // The facets the point destroyed were between its neighbours (in id order).
    const std::vector<std::uint32_t> around = m_Delaunay.Neighbours(id);
    auto near = [&](std::uint32_t v) { return std::binary_search(around.begin(), around.end(), v); };
    for (const std::uint32_t v : around)
    {
      for (const std::uint32_t n : patch.Around(v))
      {
        if (defect[n] < 0 && near(patch[n][0]) && near(patch[n][1]) && near(patch[n][2]))
        {
          check(n);
        }
      }
    }
    ForLoopsAround(id,
                   [&](std::uint32_t j)
                   {
                     if (saved.count(Absorber(j)) == 0 && !AllFacets(std::size_t(Absorber(j))))
                     {
                       pull(j);
                     }
                   });
    checkChanged();
  }
  if (!ok)
  {
    for (auto & [j, loop] : saved)
    {
      Loop(j) = std::move(loop);
    }
    DropLast(added);
    return false;
  }
  for (auto & entry : saved)
  {
    Loop(entry.first).triangles.clear();
  }
  for (std::size_t k = 0; k < patch.Size(); ++k)
  {
    Loop(patch.Owner(k)).triangles.push_back(patch[k]);
  }
  for (const auto & entry : saved)
  {
    Register(entry.first);
    settled[entry.first] = 1;
  }
  return true;
}

/** Where a subdivision puts its next point for piece t (index coordinates); `edge` is the edge
 * split (t[edge] to t[edge + 1]), or -1 for a point inside t. The longest edge of t that is not
 * a Delaunay edge; else t's circumcentre if it lies inside t and in no edge's diametral ball
 * (else a sliver); else the edge whose ball it is in, or t's longest edge. Edges are split at
 * their midpoints. */
Point Refinement::SubdivisionPoint(const Triangle & t, int & edge) const
{
  auto length = [&](int e)
  {
    const Point p = Physical(t[e]), q = Physical(t[(e + 1) % 3]);
    return std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
  };
  int longest = 0;
  edge = -1;
  for (int e = 0; e < 3; ++e)
  {
    longest = length(e) > length(longest) ? e : longest;
    if (!m_Delaunay.IsEdge(t[e], t[(e + 1) % 3]) && (edge < 0 || length(e) > length(edge)))
    {
      edge = e;
    }
  }
  if (edge < 0)
  {
    Point centre{};
    if (!SubdividedPatch::InnerCircumcentre(Physical(t[0]), Physical(t[1]), Physical(t[2]), centre))
    {
      edge = longest;
    }
    for (int e = 0; edge < 0 && e < 3; ++e)
    {
      const Point p = Physical(t[e]), q = Physical(t[(e + 1) % 3]);
      const Point mid{ 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) };
      if (std::hypot(centre[0] - mid[0], centre[1] - mid[1], centre[2] - mid[2]) < 0.5 * length(e))
      {
        edge = e;
      }
    }
    if (edge < 0)
    {
      return m_Geometry.Inverse(centre);
    }
  }
  const Point p = Position(t[edge]), q = Position(t[(edge + 1) % 3]);
  return { 0.5 * (p[0] + q[0]), 0.5 * (p[1] + q[1]), 0.5 * (p[2] + q[2]) };
}
} // namespace dciso
