// The repair of one loop: a surface of facets over its boundary, with points inside its cube.
#include "dcisoRefinement.h"

#include <optional>

namespace dciso
{
/** Gives loop `i` a surface of facets over its boundary: its interior points are taken out, then
 * the facet programme (disks) or the facet surface search (tubes), then the search around one new
 * point inside the cube, taken from a list of candidates; a candidate is kept only if it breaks
 * no settled loop. If nothing works, the loop is put back as it was. */
bool Refinement::Repair(std::size_t i)
{
  LoopState & loop = Loop(i);
  FacetSurfaceProblem problem = BoundaryProblem(loop);
  const std::vector<Point> candidates = RepairCandidates(loop, Positions());
  const std::vector<Triangle> savedTriangles = loop.triangles;
  const std::vector<std::uint32_t> savedInterior = loop.interior;
  for (const std::uint32_t id : loop.interior)
  {
    m_Delaunay.Remove(id);
    m_Removed.push_back(id);
  }
  loop.interior.clear();
  if (!loop.tube && TriangulateCycleWithFacets(loop, m_Delaunay))
  {
    return true;
  }
  std::vector<Triangle> found;
  if (loop.tube && FindFacetSurface(problem, m_Delaunay, found))
  {
    loop.triangles = found;
    return true;
  }
  // How many candidates make a facet with each boundary edge.
  std::vector<std::size_t> reach(problem.boundary.size(), 0);
  std::vector<std::pair<std::size_t, std::vector<Triangle>>> mended;
  std::size_t surfaces = 0;
  std::vector<std::uint32_t> unmended;
  // The search's work on one repair is bounded: a loop that needs more is left for the splits.
  std::size_t budget = RefinementLimits::RepairBudget;
  // Inserts the points, looks for a surface over the boundary and them, and keeps it if it breaks
  // no settled loop beyond mending, or (twice per loop at most) if it does: the loops it broke are
  // repaired in the next round, under the rule that they break nothing. Else takes them back.
  auto attempt = [&](const std::vector<Point> & points)
  {
    // One point is tried on its conflict zone first and inserted only if it gives a surface (a
    // removal costs far more than an insertion); several are inserted.
    const std::uint32_t near = loop.cycles[0][0];
    std::optional<ConflictZone> zone;
    std::vector<std::uint32_t> ids;
    if (points.size() == 1 && m_Delaunay.Dimension() == 3)
    {
      const Point q = ToPhysical(points[0]);
      zone.emplace(m_Delaunay.Conflicts(q[0], q[1], q[2], near));
      if (zone->OnVertex())
      {
        return false;
      }
      ids.push_back(zone->PointId());
    }
    else
    {
      ids = AddPoints(points, near);
    }
    // On its conflict zone, the point is not in the triangulation until a surface is found.
    const bool onTrial = zone.has_value();
    const FacetQuery & facets = onTrial ? static_cast<const FacetQuery &>(*zone) : m_Delaunay;
    bool kept = false;
    if (ids.size() == points.size())
    {
      for (std::size_t e = 0; ids.size() == 1 && e < problem.boundary.size(); ++e)
      {
        reach[e] += facets.IsFacet(problem.boundary[e].first, problem.boundary[e].second, ids[0]) ? 1 : 0;
      }
      FacetSurfaceProblem withPoints = problem;
      withPoints.vertices.insert(withPoints.vertices.end(), ids.begin(), ids.end());
      withPoints.faces.resize(withPoints.vertices.size(), 0);
      std::size_t nodes = 0;
      // A stack of rings has a larger search than one or two points.
      const std::size_t perTry =
        points.size() > 8 ? RefinementLimits::NodesPerRingStackTry : RefinementLimits::NodesPerPointTry;
      const bool surface = budget > 0 && FindFacetSurface(withPoints, facets, found, std::min(budget, perTry), &nodes);
      budget -= std::min(budget, nodes);
      surfaces += surface ? 1 : 0;
      if (onTrial && !surface)
      {
        return false; // nothing was inserted
      }
      if (onTrial && AddPoint(points[0], near) != zone->PointId())
      {
        throw std::logic_error("a Steiner point got another id than its conflict zone said");
      }
      const bool mendable = surface && Mendable(ids, i, mended, unmended);
      kept = surface && (mendable || loop.forced < 2);
      if (kept)
      {
        loop.forced += mendable ? 0 : 1;
        loop.interior = ids;
        loop.triangles = found;
        for (auto & [j, triangles] : mended)
        {
          Loop(j).triangles = std::move(triangles);
          Register(j);
        }
        for (const std::uint32_t j : unmended)
        {
          settled[j] = 0;
        }
      }
    }
    if (!kept)
    {
      DropLast(ids);
    }
    return kept;
  };
  for (const Point & p : candidates)
  {
    if (attempt({ p }))
    {
      return true;
    }
  }
  // A tube is a thin band between the corners it joins: a ring of points around its middle
  // splits it into two shorter bands.
  for (const auto & ring : loop.tube ? TubeRings(loop, Positions()) : std::vector<std::vector<Point>>{})
  {
    if (attempt(ring))
    {
      return true;
    }
  }
  // A tube whose end cycle hugs a corner (C-vertices hundredths of a voxel from it) has no facet
  // from that cycle's edges to points along the diagonal: the neighbouring cubes' C-vertices
  // around the corner are in every sphere through them. Points beside the corner's edges are
  // reachable, so the cycle is grown about its corner, ring after ring. These stacks get a
  // budget of their own.
  budget = RefinementLimits::CornerRingBudget;
  for (const auto & stack : loop.tube ? CornerRings(loop, Positions()) : std::vector<std::vector<Point>>{})
  {
    if (attempt(stack))
    {
      ++cornerRingRepairs;
      return true;
    }
  }
  // Two points, among the first candidates: for a disk only if some candidate gave a surface
  // (else its edges are split first), for a tube always.
  const std::size_t fewest = *std::min_element(reach.begin(), reach.end());
  const bool mayBeSplit = problem.boundary.size() < 2 * MaximumLoopSize;
  if (loop.tube || surfaces > 0 || !mayBeSplit)
  {
    const std::size_t first = std::min<std::size_t>(candidates.size(), RefinementLimits::PairCandidates);
    for (std::size_t a = 0; a < first; ++a)
    {
      for (std::size_t b = a + 1; b < first; ++b)
      {
        if (attempt({ candidates[a], candidates[b] }))
        {
          return true;
        }
      }
    }
  }
  // If no candidate gave a surface at all, the boundary edges that the fewest candidates reach
  // are split in the next round: shorter edges on the cube faces leave room for facets with
  // points inside the cube. (If surfaces were found but broke other loops, splits do not help.
  // The boundary is not split beyond twice the largest loop.)
  if (surfaces == 0 && mayBeSplit)
  {
    for (std::size_t e = 0; e < reach.size(); ++e)
    {
      if (reach[e] == fewest)
      {
        const auto [u, v] = problem.boundary[e];
        toSplit.emplace(std::min(u, v), std::max(u, v));
        retry = true;
      }
    }
  }
  // Put the loop back: the same points give the same triangulation (it is unique), under new ids.
  const auto renamed = Reinsert(savedInterior, loop.cycles[0][0]);
  for (const std::uint32_t old : savedInterior)
  {
    loop.interior.push_back(renamed.at(old));
  }
  loop.triangles = savedTriangles;
  Rename(loop.triangles, renamed);
  return false;
}

/** Did inserting `ids` for loop `self` keep every settled loop made of facets, or can those they
 * broke be triangulated again with facets on the points they have? An insertion only destroys
 * facets between the new point's neighbours. The new triangulations go to `mended`. */
bool Refinement::Mendable(const std::vector<std::uint32_t> & ids,
                          std::size_t self,
                          std::vector<std::pair<std::size_t, std::vector<Triangle>>> & mended,
                          std::vector<std::uint32_t> & unmended)
{
  mended.clear();
  unmended.clear();
  std::vector<std::uint32_t> broken;
  for (const std::uint32_t id : ids)
  {
    ForLoopsAround(id,
                   [&](std::uint32_t j)
                   {
                     if (j != self && settled[j] && std::find(broken.begin(), broken.end(), j) == broken.end() &&
                         !AllFacets(std::size_t(j)))
                     {
                       broken.push_back(j);
                     }
                   });
  }
  for (const std::uint32_t j : broken)
  {
    LoopState copy = Loop(j);
    std::vector<Triangle> found;
    if (!copy.Local() && TriangulateCycleWithFacets(copy, m_Delaunay))
    {
      found = copy.triangles;
    }
    else
    {
      FacetSurfaceProblem problem = BoundaryProblem(copy);
      problem.vertices.insert(problem.vertices.end(), copy.interior.begin(), copy.interior.end());
      problem.faces.resize(problem.vertices.size(), 0);
      if (!copy.Local() || !FindFacetSurface(problem, m_Delaunay, found))
      {
        unmended.push_back(j);
        continue;
      }
    }
    mended.emplace_back(j, std::move(found));
  }
  return unmended.empty();
}
} // namespace dciso
