// The driver of the Steiner-point refinement: rounds of edge splits and repairs over the loops
// that are not made of facets, then the merge and the subdivision for what is left (the
// strategies are Refinement's, in dcisoRefinement*.cxx).
#include "dcisoRefinement.h"

#include <memory>

namespace dciso
{
namespace
{
/** The rounds of the refinement over Refinement's loops: which loops are checked, the edge
 * splits, and each changed loop's facet programme or repair; then the merges and subdivisions. */
class Rounds
{
public:
  Rounds(Refinement & r, const DelaunayTriangulation & delaunay)
    : r(r)
    , delaunay(delaunay)
    , candidate(r.NumberOfLoops(), 0)
    , changed(r.NumberOfLoops(), 0)
  {
    // The first round checks the loops of the cubes that are not made of facets; the others are
    // settled. From then on, the loops around new points are checked again: an insertion only
    // destroys facets between the new point's Delaunay neighbours.
    r.settled.assign(r.NumberOfLoops(), 1);
    for (std::size_t i = 0; i < r.NumberOfLoops(); ++i)
    {
      candidate[i] = r.CubeOfLoop(i).allFacets ? 0 : 1;
    }
  }

  /** One round; false when no loop was left to fix. */
  bool Run(SteinerRefinementOutcome & outcome)
  {
    const std::vector<std::size_t> defective = Defective();
    if (defective.empty())
    {
      return false;
    }
    const Split split = SplitNonDelaunayEdges(defective);
    outcome.edgeSplits += split.size();
    RetriangulateInOrder(SplitAndInsert(split, defective));
    return true;
  }

  /** After the rounds: the loops around the last round's points, checked once more (every other
   * loop's state is known). A loop still not made of facets is triangulated again with its
   * neighbours (a merge changes no loop outside its patch), else subdivided (each subdivision after
   * the loops of its cube that the loop crosses are untangled): with midpoint splits
   * (or shells, where those need fewer points), then, for the loops that leaves, on concentric
   * shells, then across flat neighbours too; and what is left, merged again over wider regions. */
  void MergeAndSubdivide(SteinerRefinementOutcome & outcome)
  {
    MarkAroundInserted();
    for (std::size_t i = 0; i < r.NumberOfLoops(); ++i)
    {
      if (candidate[i])
      {
        r.settled[i] = r.AllFacets(i);
      }
      if (!r.settled[i] &&
          r.MergeWithNeighbours(i, RefinementLimits::MergeMaximumVertices, RefinementLimits::MergeNodeLimit))
      {
        ++outcome.mergedPatches;
      }
      if (!r.settled[i] &&
          r.SubdivideUntangled(
            i, RefinementLimits::SubdivisionPoints, Refinement::SubdivisionRule::Midpoints, /*fewest=*/true))
      {
        ++outcome.subdividedPatches;
      }
    }
    // Subdivisions on concentric shells (weighed against the shells across flat neighbours where
    // they need many points), then across flat neighbours too, for what the first left: only
    // surfaces that would keep a loop otherwise see them.
    for (std::size_t i = 0; i < r.NumberOfLoops(); ++i)
    {
      if (!r.settled[i] &&
          r.SubdivideUntangled(
            i, RefinementLimits::SubdivisionPoints, Refinement::SubdivisionRule::Shells, /*fewest=*/true))
      {
        ++outcome.subdividedPatches;
      }
    }
    for (std::size_t i = 0; i < r.NumberOfLoops(); ++i)
    {
      if (!r.settled[i] && r.SubdivideUntangled(i,
                                                RefinementLimits::SubdivisionPoints,
                                                Refinement::SubdivisionRule::ShellsAndFlatNeighbours,
                                                /*fewest=*/false))
      {
        ++outcome.subdividedPatches;
      }
    }
    // The wide merge, for the loops that every subdivision left too: larger regions, larger
    // searches. Only surfaces that would keep a loop otherwise see it.
    for (std::size_t i = 0; i < r.NumberOfLoops(); ++i)
    {
      if (!r.settled[i] &&
          r.MergeWithNeighbours(i, RefinementLimits::WideMergeMaximumVertices, RefinementLimits::WideMergeNodeLimit))
      {
        ++outcome.mergedPatches;
      }
    }
  }

  /** The loops left, and their triangles that are not facets. */
  void CountResidual(SteinerRefinementOutcome & outcome) const
  {
    for (std::size_t i = 0; i < r.NumberOfLoops(); ++i)
    {
      if (!r.settled[i])
      {
        ++outcome.residualLoops;
        r.ForTriangles(
          i, [&](const Triangle & t) { outcome.nonFacetTriangles += delaunay.IsFacet(t[0], t[1], t[2]) ? 0 : 1; });
      }
    }
  }

private:
  using Split = std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t>;

  void MarkAroundInserted()
  {
    for (const std::uint32_t s : r.inserted)
    {
      r.ForLoopsAround(s, [&](std::uint32_t j) { candidate[j] = 1; });
    }
    r.inserted.clear();
  }

  /** The candidate loops checked: those not made of facets. */
  std::vector<std::size_t> Defective()
  {
    MarkAroundInserted();
    std::vector<std::size_t> defective;
    for (std::size_t i = 0; i < r.NumberOfLoops(); ++i)
    {
      if (candidate[i])
      {
        r.settled[i] = r.AllFacets(i);
        if (!r.settled[i])
        {
          defective.push_back(i);
        }
      }
      candidate[i] = 0;
    }
    return defective;
  }

  /** 1. The C-edges of the defective loops that are not Delaunay edges (or that a repair asked to
   * split), each split once at its midpoint on the face, for both cubes that share it. */
  Split SplitNonDelaunayEdges(const std::vector<std::size_t> & defective)
  {
    Split split;
    for (const std::size_t i : defective)
    {
      for (const auto & cycle : r.Loop(i).cycles)
      {
        for (std::size_t j = 0; j < cycle.size(); ++j)
        {
          const std::uint32_t u = cycle[j], v = cycle[(j + 1) % cycle.size()];
          const auto key = std::make_pair(std::min(u, v), std::max(u, v));
          if (split.count(key) == 0 && (r.toSplit.count(key) != 0 || !delaunay.IsEdge(u, v)))
          {
            const Point a = r.Position(u), b = r.Position(v);
            try
            {
              split[key] = r.AddPoint({ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) }, u);
            }
            catch (const std::invalid_argument &)
            {
              // The midpoint is a vertex already: the edge is left as it is.
            }
          }
        }
      }
    }
    r.toSplit.clear();
    return split;
  }

  /** The split points go into the cycle of every loop that has the edge (both cubes), and into
   * the triangle on that edge: a disk whose repair fails later keeps triangles that match its
   * cycle and its neighbour's, so the surface stays a closed manifold. Returns the loops to
   * triangulate again: the defective ones and those split. */
  std::vector<std::size_t> SplitAndInsert(const Split & split, const std::vector<std::size_t> & defective)
  {
    std::vector<std::size_t> changedList(defective);
    for (const std::size_t i : defective)
    {
      changed[i] = 1;
    }
    for (const auto & [key, s] : split)
    {
      std::vector<std::uint32_t> around;
      r.ForLoopsOfVertex(key.first, [&](std::uint32_t j) { around.push_back(j); });
      std::sort(around.begin(), around.end());
      around.erase(std::unique(around.begin(), around.end()), around.end());
      for (const std::uint32_t i : around)
      {
        LoopState & loop = r.Loop(i);
        for (std::size_t c = 0; c < loop.cycles.size(); ++c)
        {
          if (InsertInCycle(loop, c, key, s))
          {
            if (!changed[i])
            {
              changed[i] = 1;
              changedList.push_back(i);
            }
            r.Register(i);
          }
        }
      }
    }
    // The splits may have broken loops nearby.
    for (const auto & entry : split)
    {
      r.ForLoopsAround(entry.second,
                       [&](std::uint32_t j)
                       {
                         if (!changed[j])
                         {
                           r.settled[j] = r.AllFacets(std::size_t(j));
                         }
                       });
    }
    return changedList;
  }

  /** Puts split point s on edge `key` of the loop's cycle c (and into its triangle there), if
   * the cycle has that edge. */
  static bool InsertInCycle(LoopState & loop,
                            std::size_t c,
                            const std::pair<std::uint32_t, std::uint32_t> & key,
                            std::uint32_t s)
  {
    auto & cycle = loop.cycles[c];
    auto & faces = loop.faces[c];
    for (std::size_t j = 0; j < cycle.size(); ++j)
    {
      const std::size_t next = (j + 1) % cycle.size();
      const std::uint32_t u = cycle[j], v = cycle[next];
      if (std::make_pair(std::min(u, v), std::max(u, v)) != key)
      {
        continue;
      }
      SplitTriangleAtEdge(loop, u, v, s);
      const std::uint8_t face = faces[j] & faces[next];
      cycle.insert(cycle.begin() + static_cast<std::ptrdiff_t>(j + 1), s);
      faces.insert(faces.begin() + static_cast<std::ptrdiff_t>(j + 1), face);
      return true;
    }
    return false;
  }

  /** 2. Every loop that is defective or was split, in loop order: the facet programme on its new
   *    cycle, else a repair around points inside its cube. */
  void RetriangulateInOrder(std::vector<std::size_t> changedList)
  {
    std::sort(changedList.begin(), changedList.end());
    for (const std::size_t i : changedList)
    {
      changed[i] = 0;
      r.settled[i] = 0;
      LoopState & loop = r.Loop(i);
      bool done = loop.Local() ? r.AllFacets(loop) : TriangulateCycleWithFacets(loop, delaunay);
      if (!done)
      {
        r.retry = false;
        done = r.Repair(i);
        candidate[i] = r.retry ? 1 : 0;
      }
      r.settled[i] = done;
      r.Register(i);
    }
  }

  Refinement & r;
  const DelaunayTriangulation & delaunay;
  LargeArray<char> candidate, changed;
};

/** One attempt of the refinement: its rounds, then the merges and subdivisions, and the count of
 * what is left. */
SteinerRefinementOutcome Attempt(Refinement & r, DelaunayTriangulation & delaunay, int maximumRounds)
{
  Rounds rounds(r, delaunay);
  SteinerRefinementOutcome outcome;
  for (int round = 0; round < maximumRounds && rounds.Run(outcome); ++round)
  {
    outcome.rounds = round + 1;
  }
  rounds.MergeAndSubdivide(outcome);
  rounds.CountResidual(outcome);
  return outcome;
}

/** Puts the points of `points` from `first` on into `delaunay`, under their ids (the triangulation
 * holds the surface vertices alone): it is then the triangulation it was with them (it is
 * unique). */
template<typename TPointVector>
void PutBackPointsFrom(std::size_t first,
                       const TPointVector & points,
                       const IndexToPhysical & geometry,
                       DelaunayTriangulation & delaunay)
{
  std::uint32_t near = UINT32_MAX;
  for (std::size_t id = first; id < points.size() / 3; ++id)
  {
    const Point p = geometry.Apply({ points[3 * id], points[3 * id + 1], points[3 * id + 2] });
    near = delaunay.Insert(p[0], p[1], p[2], near);
    if (near != id)
    {
      throw std::logic_error("a Steiner point put back got another id");
    }
  }
}
} // namespace

template<typename TPointVector, typename TTriangleVector>
SteinerRefinementOutcome RefineWithSteinerPoints(const CubeConfigurationTable & table,
                                                 const SurfaceCubeRecords & cubes,
                                                 const IndexToPhysical & geometry,
                                                 DelaunayTriangulation & delaunay,
                                                 TPointVector & points,
                                                 TTriangleVector & triangles,
                                                 int maximumRounds)
{
  const std::size_t surfaceVertices = points.size() / 3;
  Refinement first(table, cubes, triangles, geometry, delaunay, points);
  SteinerRefinementOutcome outcome = Attempt(first, delaunay, maximumRounds);
  TTriangleVector rebuilt = first.Rebuild();
  const Refinement * kept = &first;
  std::unique_ptr<Refinement> second;
  if (outcome.residualLoops == 0)
  {
    first.Compact(rebuilt);
  }
  else
  {
    // Where loops are left: again from the start, refusing the repairs whose surface crosses
    // another loop of its cube (such a repair can leave that loop no surface of facets). That
    // attempt is kept if it leaves fewer loops; else the first attempt's points are put back.
    TPointVector firstPoints(points.begin(), points.end());
    first.TakeBackSteinerPoints();
    second = std::make_unique<Refinement>(table, cubes, triangles, geometry, delaunay, points);
    second->refuseCrossings = true;
    const SteinerRefinementOutcome again = Attempt(*second, delaunay, maximumRounds);
    if (again.residualLoops < outcome.residualLoops)
    {
      outcome = again;
      rebuilt = second->Rebuild();
      second->Compact(rebuilt);
      kept = second.get();
    }
    else
    {
      second->TakeBackSteinerPoints();
      points.swap(firstPoints);
      first.CompactPoints(rebuilt);
      PutBackPointsFrom(surfaceVertices, points, geometry, delaunay);
    }
  }
  triangles.swap(rebuilt);
  outcome.steinerPoints = points.size() / 3 - surfaceVertices;
  outcome.cornerRingRepairs = kept->cornerRingRepairs;
  outcome.mergesWithNewPoints = kept->mergesWithNewPoints;
  outcome.untangledLoops = kept->untangledLoops;
  outcome.subdivisionPointsTakenBack =
    first.subdivisionPointsTakenBack + (second ? second->subdivisionPointsTakenBack : 0);
  return outcome;
}

template SteinerRefinementOutcome RefineWithSteinerPoints(const CubeConfigurationTable &,
                                                          const SurfaceCubeRecords &,
                                                          const IndexToPhysical &,
                                                          DelaunayTriangulation &,
                                                          decltype(IsoSurfaceMesh::points) &,
                                                          decltype(IsoSurfaceMesh::triangles) &,
                                                          int);

} // namespace dciso
