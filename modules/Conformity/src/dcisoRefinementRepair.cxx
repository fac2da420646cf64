// The repair of one loop: a surface of facets over its boundary, with points inside its cube.
#include "dcisoRefinement.h"

#include "dcisoCrossingTriangles.h"

#include <optional>

namespace dciso
{
/** Gives loop `i` a surface of facets over its boundary: its interior points are taken out, then
 * the facet programme (disks) or the facet surface search (tubes), then the search around new
 * points inside the cube (TryRepairs); a try is kept only if it breaks no settled loop beyond
 * mending. If nothing works, the loop is put back as it was, and its boundary edges may be asked
 * to be split in the next round. */
bool Refinement::Repair(std::size_t i)
{
  LoopState & loop = Loop(i);
  RepairState st{ i, loop, BoundaryProblem(loop), RepairCandidates(loop, Positions()) };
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
  if (loop.tube && FindSurface(st.problem, m_Delaunay, st.found))
  {
    loop.triangles = st.found;
    return true;
  }
  st.reach.assign(st.problem.boundary.size(), 0);
  const std::size_t notDelaunay = BoundaryEdgesThatAreNotDelaunay(st.problem);
  if (notDelaunay > 0 && m_Delaunay.Dimension() == 3)
  {
    CountReachOfCandidates(st, notDelaunay);
  }
  else if (TryRepairs(st))
  {
    return true;
  }
  AskForSplits(st);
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

/** The tries of a repair, in order, until one is kept: each single candidate; for a tube, rings
 * around its middle, then stacks of rings about a corner; then pairs of candidates. */
bool Refinement::TryRepairs(RepairState & st)
{
  LoopState & loop = st.loop;
  for (const Point & p : st.candidates)
  {
    if (TryRepairPoints(st, { p }))
    {
      return true;
    }
  }
  // A tube is a thin band between the corners it joins: a ring of points around its middle
  // splits it into two shorter bands.
  for (const auto & ring : loop.tube ? TubeRings(loop, Positions()) : std::vector<std::vector<Point>>{})
  {
    if (TryRepairPoints(st, ring))
    {
      return true;
    }
  }
  // A tube whose end cycle hugs a corner (C-vertices hundredths of a voxel from it) has no facet
  // from that cycle's edges to points along the diagonal: the neighbouring cubes' C-vertices
  // around the corner are in every sphere through them. Points beside the corner's edges are
  // reachable, so the cycle is grown about its corner, ring after ring. These stacks get a
  // budget of their own.
  st.budget = RefinementLimits::CornerRingBudget;
  for (const auto & stack : loop.tube ? CornerRings(loop, Positions()) : std::vector<std::vector<Point>>{})
  {
    if (TryRepairPoints(st, stack))
    {
      ++cornerRingRepairs;
      return true;
    }
  }
  // Two points, among the first candidates: for a disk only if some candidate gave a surface
  // (else its edges are split first), for a tube always.
  const bool mayBeSplit = st.problem.boundary.size() < 2 * MaximumLoopSize;
  if (loop.tube || st.surfaces > 0 || !mayBeSplit)
  {
    const std::size_t first = std::min<std::size_t>(st.candidates.size(), RefinementLimits::PairCandidates);
    for (std::size_t a = 0; a < first; ++a)
    {
      for (std::size_t b = a + 1; b < first; ++b)
      {
        if (PairMayGiveASurface(st, a, b) && TryRepairPoints(st, { st.candidates[a], st.candidates[b] }))
        {
          return true;
        }
      }
    }
  }
  return false;
}

/** A pair of candidates of which one leaves some boundary edge no edge gives no surface: points
 * added only destroy edges, so its search would fail at its first node, which is charged to the
 * budget as that search would be. A pair with a candidate on a vertex already is not tried
 * (AddPoints stops there). On uniform noise with 2.5 mm slices under (6,26), 4,266 repairs went on
 * to pairs, 205 found one, and their tries took 53 s, each inserting both points. */
bool Refinement::PairMayGiveASurface(RepairState & st, std::size_t a, std::size_t b) const
{
  if (std::max(a, b) >= st.losses.size())
  {
    return true; // not tried on a conflict zone
  }
  if (st.losses[a] < 0 || st.losses[b] < 0)
  {
    return false;
  }
  if (st.losses[a] > 0 || st.losses[b] > 0)
  {
    st.budget -= std::min<std::size_t>(st.budget, 1);
    return false;
  }
  return true;
}

/** Inserts the points, looks for a surface over the boundary and them (under refuseCrossings, one
 * that crosses no other loop of the cube), and keeps it if it breaks no settled loop beyond
 * mending, or (twice per loop at most) if it does: the loops it broke are repaired in the next
 * round, under the rule that they break nothing. Else takes them back. */
bool Refinement::TryRepairPoints(RepairState & st, const std::vector<Point> & points)
{
  LoopState & loop = st.loop;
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
      st.losses.push_back(-1);
      return false;
    }
    ids.push_back(zone->PointId());
  }
  else if (st.budget == 0)
  {
    return false; // no search: nothing could be kept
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
    if (onTrial)
    {
      st.losses.push_back(std::ptrdiff_t(CountReach(st, *zone)));
      if (st.losses.back() > 0)
      {
        // Its search would fail at its first node, on an edge with no facet.
        st.budget -= std::min<std::size_t>(st.budget, 1);
        return false;
      }
    }
    for (std::size_t e = 0; ids.size() == 1 && !onTrial && e < st.problem.boundary.size(); ++e)
    {
      st.reach[e] += facets.IsFacet(st.problem.boundary[e].first, st.problem.boundary[e].second, ids[0]) ? 1 : 0;
    }
    FacetSurfaceProblem withPoints = st.problem;
    withPoints.vertices.insert(withPoints.vertices.end(), ids.begin(), ids.end());
    withPoints.faces.resize(withPoints.vertices.size(), 0);
    std::size_t nodes = 0;
    // A stack of rings has a larger search than one or two points.
    const std::size_t perTry =
      points.size() > 8 ? RefinementLimits::NodesPerRingStackTry : RefinementLimits::NodesPerPointTry;
    const bool found = st.budget > 0 && FindSurface(withPoints, facets, st.found, std::min(st.budget, perTry), &nodes);
    st.budget -= std::min(st.budget, nodes);
    st.surfaces += found ? 1 : 0;
    // Under refuseCrossings, a surface that crosses another loop of the cube counts as found (no
    // splits are asked for), but is not kept.
    const bool surface =
      found && !(refuseCrossings && CrossesOtherLoopsOfItsCube(st.i, st.found, onTrial ? &points[0] : nullptr));
    if (onTrial && !surface)
    {
      return false; // nothing was inserted
    }
    if (onTrial && AddPoint(points[0], near) != zone->PointId())
    {
      throw std::logic_error("a Steiner point got another id than its conflict zone said");
    }
    const bool mendable = surface && Mendable(ids, st.i, st.mended, st.unmended);
    kept = surface && (mendable || loop.forced < 2);
    if (kept)
    {
      loop.forced += mendable ? 0 : 1;
      loop.interior = ids;
      loop.triangles = st.found;
      for (auto & [j, triangles] : st.mended)
      {
        Loop(j).triangles = std::move(triangles);
        Register(j);
      }
      for (const std::uint32_t j : st.unmended)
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
}

/** Adds to st.reach the boundary edges that make a facet with the point of `zone`. The cells
 * around each edge are walked once for all the candidates (the tries on a conflict zone leave the
 * triangulation as it is): one walk per candidate and edge was 18 % of the time on the bone with
 * 2.5 mm slices under (18,6). Returns how many boundary edges the point would leave no edge of the
 * triangulation. */
std::size_t Refinement::CountReach(RepairState & st, const ConflictZone & zone) const
{
  if (!st.rings.has_value())
  {
    std::vector<std::array<std::uint32_t, 2>> edges;
    for (const auto & [a, b] : st.problem.boundary)
    {
      edges.push_back({ a, b });
    }
    st.rings.emplace(m_Delaunay, std::move(edges));
  }
  return st.rings->CountFacetsWithPoint(zone, st.reach);
}

/** How many boundary edges are not Delaunay edges. Such an edge is the edge of no facet, and points
 * added cannot make it one (an insertion only destroys Delaunay edges): no try of the repair can
 * succeed. On the noise with 2.5 mm slices under (6,18), 44,933 of the first 65,000 repairs had
 * one, and took 25.9 s of those repairs' 35.1 s of tries: the split points of a round destroy
 * their neighbours' boundary edges. */
std::size_t Refinement::BoundaryEdgesThatAreNotDelaunay(const FacetSurfaceProblem & problem) const
{
  std::size_t count = 0;
  for (const auto & [a, b] : problem.boundary)
  {
    count += m_Delaunay.IsEdge(a, b) ? 0 : 1;
  }
  return count;
}

/** What the failed tries of a repair tell AskForSplits, without the tries: which boundary edges no
 * single candidate reaches. Those that are not Delaunay edges have no reach, so AskForSplits splits
 * the edges with none; the candidates are counted on their conflict zones (no search, no
 * insertion) until every other edge has some (`notDelaunay`: how many are not). */
void Refinement::CountReachOfCandidates(RepairState & st, std::size_t notDelaunay) const
{
  const std::uint32_t near = st.loop.cycles[0][0];
  for (const Point & p : st.candidates)
  {
    const Point q = ToPhysical(p);
    const ConflictZone zone = m_Delaunay.Conflicts(q[0], q[1], q[2], near);
    if (!zone.OnVertex())
    {
      CountReach(st, zone);
    }
    if (std::size_t(std::count(st.reach.begin(), st.reach.end(), std::size_t(0))) == notDelaunay)
    {
      return;
    }
  }
}

/** If no try gave a surface at all, the boundary edges that the fewest single candidates reach are
 * split in the next round: shorter edges on the cube faces leave room for facets with points
 * inside the cube. (If surfaces were found but broke other loops, splits do not help. The boundary
 * is not split beyond twice the largest loop.) */
void Refinement::AskForSplits(const RepairState & st)
{
  const bool mayBeSplit = st.problem.boundary.size() < 2 * MaximumLoopSize;
  if (st.surfaces != 0 || !mayBeSplit)
  {
    return;
  }
  const std::size_t fewest = *std::min_element(st.reach.begin(), st.reach.end());
  for (std::size_t e = 0; e < st.reach.size(); ++e)
  {
    if (st.reach[e] == fewest)
    {
      const auto [u, v] = st.problem.boundary[e];
      toSplit.emplace(std::min(u, v), std::max(u, v));
      retry = true;
    }
  }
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
      if (!copy.Local() || !FindSurface(problem, m_Delaunay, found))
      {
        unmended.push_back(j);
        continue;
      }
    }
    mended.emplace_back(j, std::move(found));
  }
  return unmended.empty();
}

std::vector<std::uint32_t> Refinement::OtherLoopsOfItsCube(std::size_t self) const
{
  const std::uint32_t cube = m_CubeOfLoop[self], mine = Absorber(std::uint32_t(self));
  std::vector<std::uint32_t> others;
  for (std::uint64_t j = m_LoopStart[cube]; j < m_LoopStart[cube + 1]; ++j)
  {
    const std::uint32_t k = Absorber(std::uint32_t(j));
    if (k != mine && std::find(others.begin(), others.end(), k) == others.end())
    {
      others.push_back(k);
    }
  }
  return others;
}

bool Refinement::CrossesOtherLoopsOfItsCube(std::size_t self,
                                            const std::vector<Triangle> & triangles,
                                            const Point * trial)
{
  if (trial == nullptr)
  {
    return CrossesOtherLoopsOfItsCube(self, triangles);
  }
  // The point on trial is not in m_Points yet: its id is the next one. Before, its place in the
  // array held whatever point was dropped there last, so that the test, and the second attempt
  // of a surface, depended on the candidates tried and taken back before it.
  m_Points.insert(m_Points.end(), trial->begin(), trial->end());
  const bool crosses = CrossesOtherLoopsOfItsCube(self, triangles);
  m_Points.resize(m_Points.size() - 3);
  return crosses;
}

bool Refinement::CrossesOtherLoopsOfItsCube(std::size_t self, const std::vector<Triangle> & triangles) const
{
  const std::size_t known = m_Points.size() / 3;
  for (const Triangle & t : triangles)
  {
    if (std::max({ t[0], t[1], t[2] }) >= known)
    {
      throw std::logic_error("a crossing test on a point that is not in the refinement's points");
    }
  }
  const std::vector<std::uint32_t> others = OtherLoopsOfItsCube(self);
  bool crosses = false;
  for (std::size_t m = 0; !crosses && m < others.size(); ++m)
  {
    ForTriangles(others[m],
                 [&](const Triangle & t)
                 {
                   for (std::size_t n = 0; !crosses && n < triangles.size(); ++n)
                   {
                     crosses = TrianglesCross(m_Points.data(), triangles[n], t);
                   }
                 });
  }
  return crosses;
}
} // namespace dciso
