// The subdivision: the last resort, a conforming Delaunay refinement of the patch itself.
#include "dcisoRefinement.h"
#include "dcisoSubdividedPatch.h"

#include "dcisoVector3.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <queue>
#include <set>

namespace dciso
{
/** One subdivision of a loop's patch: the patch's pieces, the loops it took in (as they were),
 * the pieces that are not facets, largest first, and the points it added. */
class Refinement::Subdivision
{
public:
  Subdivision(Refinement & refinement, SubdivisionRule rule)
    : r(refinement)
    , patch([&](std::uint32_t v) { return r.Physical(v); }, rule == SubdivisionRule::ShellsAndFlatNeighbours)
    , rule(rule)
    , firstNew(std::uint32_t(refinement.m_Points.size() / 3))
  {
  }

  /** Takes loop j into the patch (its absorber, once). */
  void Pull(std::uint32_t j)
  {
    j = r.Absorber(j);
    if (saved.emplace(j, r.Loop(j)).second)
    {
      for (const Triangle & t : r.Loop(j).triangles)
      {
        patch.Add(t, j);
      }
    }
  }

  /** Checks the pieces the patch changed. */
  void CheckChanged()
  {
    defect.resize(patch.Size(), -1);
    for (const std::size_t k : patch.TakeChanged())
    {
      Check(k);
    }
  }

  /** Puts one point on the largest piece that is not a facet. Returns false when none is left
   * (ok) or when the point cannot be placed (not ok: over `maximumPoints`, an edge whose other
   * side is not in the patch, or a point that is a vertex already). */
  bool Step(std::size_t maximumPoints, bool & ok)
  {
    while (!queue.empty() && defect[std::size_t(-queue.top().second)] != queue.top().first)
    {
      queue.pop();
    }
    if (queue.empty())
    {
      return false;
    }
    const std::size_t k = std::size_t(-queue.top().second);
    const Triangle t = patch[k];
    int edge = -1;
    Point at = r.SubdivisionPoint(t, edge);
    if (edge >= 0 && rule != SubdivisionRule::Midpoints)
    {
      at = OnShell(t[edge], t[(edge + 1) % 3], at);
    }
    std::uint32_t id = 0;
    ok = added.size() < maximumPoints && (edge < 0 || PullAcross(t[edge], t[(edge + 1) % 3]));
    try
    {
      id = ok ? r.AddPoint(at, t[0]) : 0;
    }
    catch (const std::invalid_argument &)
    {
      ok = false;
    }
    if (!ok)
    {
      return false;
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
    CheckChanged();
    CheckAround(id);
    CheckChanged();
    return true;
  }

  /** Subdivides loop i's patch until every piece is a facet (true), or until a point cannot be
   * placed (false: see Step), or a loop to take in has a half-edge the patch has already (false:
   * SubdividedPatch::Add refuses it; TakeBack puts everything back). */
  bool Run(std::size_t i, std::size_t maximumPoints)
  {
    try
    {
      Pull(std::uint32_t(i));
      for (const std::uint32_t j : r.subdivideAlso)
      {
        Pull(j);
      }
      CheckChanged();
      bool ok = true;
      while (Step(maximumPoints, ok))
      {
      }
      return ok;
    }
    catch (const SubdividedPatch::SharedHalfEdge &)
    {
      return false;
    }
  }

  std::size_t PointsAdded() const { return added.size(); }

  /** Puts every loop back as it was, and takes the points out. */
  void TakeBack()
  {
    for (auto & [j, loop] : saved)
    {
      r.Loop(j) = std::move(loop);
    }
    r.subdivisionPointsTakenBack += added.size();
    r.DropLast(added);
  }

  /** Hands the pieces to the loops that own them. */
  void Keep()
  {
    for (auto & entry : saved)
    {
      r.Loop(entry.first).triangles.clear();
    }
    for (std::size_t k = 0; k < patch.Size(); ++k)
    {
      r.Loop(patch.Owner(k)).triangles.push_back(patch[k]);
    }
    for (const auto & entry : saved)
    {
      r.Register(entry.first);
      r.settled[entry.first] = 1;
    }
  }

private:
  /** Piece k: its circumradius queued if it is not a facet, else -1. */
  void Check(std::size_t k)
  {
    double radius = -1;
    if (!r.m_Delaunay.IsFacet(patch[k][0], patch[k][1], patch[k][2]))
    {
      SubdividedPatch::Circumcentre(r.Physical(patch[k][0]), r.Physical(patch[k][1]), r.Physical(patch[k][2]), radius);
      queue.emplace(radius, -long(k));
    }
    defect[k] = radius;
  }

  /** The point on edge {u, v} on a concentric shell about the one of them that is old (from
   * before this subdivision), if the other is new; else `midpoint`. */
  Point OnShell(std::uint32_t u, std::uint32_t v, const Point & midpoint) const
  {
    if ((u < firstNew) == (v < firstNew))
    {
      return midpoint;
    }
    if (u >= firstNew)
    {
      std::swap(u, v);
    }
    const Point d = Subtract(r.Physical(v), r.Physical(u));
    const double length = std::sqrt(Dot(d, d));
    // 2^k nearest half the length: a fraction of 0.35 to 0.71 of the edge.
    const double f = std::exp2(std::round(std::log2(0.5 * length))) / length;
    const Point p = r.Position(u), q = r.Position(v);
    return { p[0] + f * (q[0] - p[0]), p[1] + f * (q[1] - p[1]), p[2] + f * (q[2] - p[2]) };
  }

  /** Pulls the loop outside the patch with the half-edge b -> a; true if the patch has it now. */
  bool PullAcross(std::uint32_t a, std::uint32_t b)
  {
    r.ForLoopsOfVertex(a,
                       [&](std::uint32_t j)
                       {
                         bool has = false;
                         r.ForTriangles(r.Absorber(j),
                                        [&](const Triangle & t)
                                        {
                                          for (int k = 0; k < 3; ++k)
                                          {
                                            has = has || (t[k] == b && t[(k + 1) % 3] == a);
                                          }
                                        });
                         if (has && patch.Find(b, a) < 0)
                         {
                           Pull(j);
                         }
                       });
    return patch.Find(b, a) >= 0;
  }

  /** After point id: the pieces whose facets it may have destroyed (those between its Delaunay
   * neighbours, in id order) are checked again, and the loops it broke join the patch. */
  void CheckAround(std::uint32_t id)
  {
    const std::vector<std::uint32_t> around = r.m_Delaunay.Neighbours(id);
    auto near = [&](std::uint32_t v) { return std::binary_search(around.begin(), around.end(), v); };
    for (const std::uint32_t v : around)
    {
      for (const std::uint32_t n : patch.Around(v))
      {
        if (defect[n] < 0 && near(patch[n][0]) && near(patch[n][1]) && near(patch[n][2]))
        {
          Check(n);
        }
      }
    }
    // A loop shows up once per cube of each neighbour it has a vertex at: each absorber outside
    // the patch is asked once. One known to be all facets since an earlier point can only have
    // lost those between this point's neighbours.
    std::vector<std::uint32_t> asked;
    r.ForLoopsAround(id,
                     [&](std::uint32_t j)
                     {
                       const std::uint32_t a = r.Absorber(j);
                       if (saved.count(a) != 0 || std::find(asked.begin(), asked.end(), a) != asked.end())
                       {
                         return;
                       }
                       asked.push_back(a);
                       if (!(whole.count(a) != 0 ? FacetsAmong(a, near) : r.AllFacets(std::size_t(a))))
                       {
                         Pull(a);
                       }
                       else
                       {
                         whole.insert(a);
                       }
                     });
  }

  /** Are loop a's triangles between vertices that `near` accepts all facets? */
  template<typename TNear>
  bool FacetsAmong(std::uint32_t a, TNear && near) const
  {
    bool all = true;
    r.ForTriangles(a,
                   [&](const Triangle & t) {
                     all = all && (!(near(t[0]) && near(t[1]) && near(t[2])) || r.m_Delaunay.IsFacet(t[0], t[1], t[2]));
                   });
    return all;
  }

  Refinement & r;
  SubdividedPatch patch;
  const SubdivisionRule rule;
  /** The first point id this subdivision adds: vertices below it are old. */
  const std::uint32_t firstNew;
  std::map<std::uint32_t, LoopState> saved;
  /** The loops outside the patch found all facets after an earlier point of this subdivision. */
  std::set<std::uint32_t> whole;
  /** Per piece: its circumradius if it is not a facet, else -1; and the pieces that are not
   * facets, largest first (lowest index among equals; entries whose piece changed are skipped). */
  std::vector<double> defect;
  std::priority_queue<std::pair<double, long>> queue;
  std::vector<std::uint32_t> added;
};

/** The last resort after the merge: a conforming Delaunay refinement of the surface itself. The
 * loop's triangles are subdivided (SubdividedPatch), with points on them, until each piece is a
 * facet, the largest piece that is not a facet first (SubdivisionPoint says where). The loop
 * across a split edge joins the patch, and so does every loop a new point breaks (an insertion
 * destroys facets between its Delaunay neighbours only). The surface keeps its shape and its
 * topology by construction. After `maximumPoints` points, or at a point that is a vertex already
 * (the pieces have shrunk to rounding), everything is taken back. */
bool Refinement::Subdivide(std::size_t i, std::size_t maximumPoints, SubdivisionRule rule)
{
  Subdivision subdivision(*this, rule);
  if (!subdivision.Run(i, maximumPoints))
  {
    subdivision.TakeBack();
    return false;
  }
  subdivision.Keep();
  return true;
}

bool Refinement::SubdivideWithFewestPoints(std::size_t i, std::size_t maximumPoints, SubdivisionRule first)
{
  {
    Subdivision subdivision(*this, first);
    if (subdivision.Run(i, std::min(maximumPoints, RefinementLimits::WeighedSubdivisionPoints)))
    {
      subdivision.Keep();
      return true;
    }
    subdivision.TakeBack(); // the triangulation and the loops are as they were
  }
  // The rules from `first` on, the last first: the shells across flat neighbours, which where the
  // others need thousands of points or give up, mostly need tens. Each gets fewer points than the
  // best so far (`first`, more than it had above); the best runs again, the same, since a
  // subdivision taken back leaves the triangulation as it was.
  std::optional<SubdivisionRule> best;
  std::size_t fewest = maximumPoints + 1;
  for (const SubdivisionRule rule :
       { SubdivisionRule::ShellsAndFlatNeighbours, SubdivisionRule::Shells, SubdivisionRule::Midpoints })
  {
    if (rule < first || (rule == first && fewest <= RefinementLimits::WeighedSubdivisionPoints + 1))
    {
      continue;
    }
    Subdivision other(*this, rule);
    if (other.Run(i, fewest - 1))
    {
      fewest = other.PointsAdded();
      best = rule;
    }
    other.TakeBack();
  }
  return best.has_value() && Subdivide(i, maximumPoints, *best);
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
