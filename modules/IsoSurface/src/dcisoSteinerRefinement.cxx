#include "dcisoConformingTriangulation.h"
#include "dcisoFacetSurfaceSearch.h"
#include "dcisoIsoSurfaceExtractor.h"
#include "dcisoRefinementPatch.h"
#include "dcisoRepairCandidates.h"
#include "dcisoSubdividedPatch.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <queue>
#include <set>
#include <unordered_map>
#include <stdexcept>

namespace dciso
{
namespace
{
/** The refinement's state: the loops, the points, and which loops use which vertex.
 *
 * Loops are numbered cube after cube (a tube is one loop). Only the loops the refinement touches
 * are held as LoopState; the others are read from the cube records and the triangle array. */
template<typename TPointVector, typename TTriangleVector>
class Refinement
{
public:
  Refinement(const CubeConfigurationTable & table,
             const SurfaceCubeRecords & cubes,
             const TTriangleVector & triangles,
             const IndexToPhysical & geometry,
             DelaunayTriangulation & delaunay,
             TPointVector & points)
    : m_Table(table)
    , m_Cubes(cubes)
    , m_Triangles(triangles)
    , m_Geometry(geometry)
    , m_Delaunay(delaunay)
    , m_Points(points)
    , m_SurfaceVertices(points.size() / 3)
  {
    // Loop numbers, and the cubes of every C-vertex (a counting sort over the cube records).
    m_LoopStart.reserve(cubes.size() + 1);
    m_LoopStart.push_back(0);
    m_CubesOfVertexStart.assign(m_SurfaceVertices + 1, 0);
    std::uint64_t total = 0;
    auto forVertices = [&](const SurfaceCubeRecord & cube, auto && f)
    {
      const CubeConfiguration & conf = table[cube.configuration];
      for (int l = 0; l < conf.numberOfLoops; ++l)
      {
        for (int k = 0; k < conf.loops[l].size; ++k)
        {
          f(cube.ids[conf.loops[l].edges[k]]);
        }
      }
    };
    for (const SurfaceCubeRecord & cube : cubes)
    {
      const CubeConfiguration & conf = table[cube.configuration];
      m_LoopStart.push_back(m_LoopStart.back() + (conf.tube ? 1 : conf.numberOfLoops));
      total += conf.numberOfTriangles;
      forVertices(cube, [&](std::uint32_t v) { ++m_CubesOfVertexStart[v + 1]; });
    }
    if (total != triangles.size() / 3)
    {
      throw std::logic_error("surface cube records do not cover the surface");
    }
    for (std::size_t v = 0; v < m_SurfaceVertices; ++v)
    {
      m_CubesOfVertexStart[v + 1] += m_CubesOfVertexStart[v];
    }
    m_CubesOfVertex.resize(m_CubesOfVertexStart.back());
    LargeArray<std::uint64_t> next(m_CubesOfVertexStart.begin(), m_CubesOfVertexStart.end() - 1);
    for (std::size_t c = 0; c < cubes.size(); ++c)
    {
      forVertices(cubes[c], [&](std::uint32_t v) { m_CubesOfVertex[next[v]++] = std::uint32_t(c); });
    }
    m_CubeOfLoop.resize(m_LoopStart.back());
    for (std::size_t c = 0; c < cubes.size(); ++c)
    {
      std::fill(m_CubeOfLoop.begin() + std::ptrdiff_t(m_LoopStart[c]),
                m_CubeOfLoop.begin() + std::ptrdiff_t(m_LoopStart[c + 1]),
                std::uint32_t(c));
    }
  }

  std::size_t NumberOfLoops() const { return m_CubeOfLoop.size(); }
  const SurfaceCubeRecord & CubeOfLoop(std::size_t i) const { return m_Cubes[m_CubeOfLoop[i]]; }

  /** Points inserted in the current round: the loops around them are checked again. */
  std::vector<std::uint32_t> inserted;
  /** Loops known to be made of facets. */
  LargeArray<char> settled;
  /** C-edges to split in the next round although they are Delaunay edges: no point inside the
   * cube of a loop that failed its repair made a facet with them. */
  std::set<std::pair<std::uint32_t, std::uint32_t>> toSplit;
  /** Set by a repair that asked for splits: its loop is checked again in the next round. */
  bool retry{ false };
  /** See SteinerRefinementOutcome. */
  std::uint64_t cornerRingRepairs{ 0 }, mergesWithNewPoints{ 0 };

  /** Loop i, held from now on. */
  LoopState & Loop(std::size_t i)
  {
    const auto found = m_Held.find(std::uint32_t(i));
    if (found != m_Held.end())
    {
      return found->second;
    }
    const std::uint32_t c = m_CubeOfLoop[i];
    const SurfaceCubeRecord & cube = m_Cubes[c];
    const CubeConfiguration & conf = m_Table[cube.configuration];
    LoopState loop;
    loop.tube = conf.tube;
    const int which = int(i - m_LoopStart[c]);
    Point low{ 1e300, 1e300, 1e300 };
    for (int l = 0; l < conf.numberOfLoops; ++l)
    {
      const bool mine = conf.tube || l == which;
      if (mine)
      {
        loop.cycles.emplace_back();
        loop.faces.emplace_back();
      }
      for (int k = 0; k < conf.loops[l].size; ++k)
      {
        const std::uint32_t id = cube.ids[conf.loops[l].edges[k]];
        if (mine)
        {
          loop.cycles.back().push_back(id);
          loop.faces.back().push_back(FaceMask(conf.loops[l].edges[k]));
        }
        for (int a = 0; a < 3; ++a)
        {
          low[a] = std::min(low[a], m_Points[3 * id + a]);
        }
      }
    }
    // Every C-vertex lies on an edge of the cube and some lies below its far corner on each axis.
    loop.origin = { std::floor(low[0]), std::floor(low[1]), std::floor(low[2]) };
    ForWrittenTriangles(i, [&](const Triangle & t) { loop.triangles.push_back(t); });
    return m_Held.emplace(std::uint32_t(i), std::move(loop)).first->second;
  }

  /** Calls f(t) for each triangle of loop i. */
  template<typename TFunction>
  void ForTriangles(std::size_t i, TFunction && f) const
  {
    const auto found = m_Held.find(std::uint32_t(i));
    if (found != m_Held.end())
    {
      for (const auto & t : found->second.triangles)
      {
        f(t);
      }
      return;
    }
    ForWrittenTriangles(i, f);
  }

  /** Calls f(t) for each triangle the extractor wrote for loop i (its cube's triangles, loop after
   * loop). */
  template<typename TFunction>
  void ForWrittenTriangles(std::size_t i, TFunction && f) const
  {
    const std::uint32_t c = m_CubeOfLoop[i];
    const CubeConfiguration & conf = m_Table[m_Cubes[c].configuration];
    std::uint64_t t = m_Cubes[c].firstTriangle;
    const int which = int(i - m_LoopStart[c]);
    for (int l = 0; l < which; ++l)
    {
      t += conf.loops[l].size - 2;
    }
    const int count = conf.tube ? 6 : conf.loops[which].size - 2;
    for (int k = 0; k < count; ++k, ++t)
    {
      f(Triangle{ m_Triangles[3 * t], m_Triangles[3 * t + 1], m_Triangles[3 * t + 2] });
    }
  }

  /** Adds a Steiner point; `near` is a vertex close to it (where the point location starts). */
  std::uint32_t AddPoint(const Point & p, std::uint32_t near)
  {
    const Point q = ToPhysical(p);
    const std::uint32_t id = m_Delaunay.Insert(q[0], q[1], q[2], near);
    if (id != m_Points.size() / 3)
    {
      throw std::logic_error("Steiner point ids out of step");
    }
    m_Points.insert(m_Points.end(), p.begin(), p.end());
    inserted.push_back(id);
    return id;
  }

  /** Adds the points in turn; stops at one that is a vertex already (fewer ids than points). */
  std::vector<std::uint32_t> AddPoints(const std::vector<Point> & points, std::uint32_t near)
  {
    std::vector<std::uint32_t> ids;
    for (const Point & p : points)
    {
      try
      {
        ids.push_back(AddPoint(p, near));
      }
      catch (const std::invalid_argument &)
      {
        break; // on a vertex already
      }
    }
    return ids;
  }

  /** Takes back the points `ids`, which were added last, and empties it. */
  void DropLast(std::vector<std::uint32_t> & ids)
  {
    for (; !ids.empty(); ids.pop_back())
    {
      DropLast();
    }
  }

  /** Takes back the point added last (a rejected candidate). */
  void DropLast()
  {
    m_Delaunay.RemoveLast();
    m_Points.resize(m_Points.size() - 3);
    inserted.pop_back();
  }

  Point Position(std::uint32_t id) const { return Positions()(id); }
  /** The points' index coordinates now (the array moves as points are added). */
  PointPositions Positions() const { return { m_Points.data() }; }

  bool AllFacets(const LoopState & loop) const
  {
    for (const auto & t : loop.triangles)
    {
      if (!m_Delaunay.IsFacet(t[0], t[1], t[2]))
      {
        return false;
      }
    }
    return true;
  }

  bool AllFacets(std::size_t i) const
  {
    bool all = true;
    ForTriangles(i, [&](const Triangle & t) { all = all && m_Delaunay.IsFacet(t[0], t[1], t[2]); });
    return all;
  }

  /** Records which loops use the Steiner points of loop i (C-vertices are found through their
   * cubes). */
  void Register(std::size_t i)
  {
    const LoopState & loop = Loop(i);
    auto add = [&](std::uint32_t v)
    {
      if (v >= m_SurfaceVertices)
      {
        auto & list = m_LoopsOfSteinerPoint[v];
        if (std::find(list.begin(), list.end(), std::uint32_t(i)) == list.end())
        {
          list.push_back(std::uint32_t(i));
        }
      }
    };
    for (const auto & t : loop.triangles)
    {
      for (const std::uint32_t v : t)
      {
        add(v);
      }
    }
    for (const auto & cycle : loop.cycles)
    {
      for (const std::uint32_t v : cycle)
      {
        add(v);
      }
    }
  }

  /** Calls f(j) for every loop j that may use vertex v (some more than once). */
  template<typename TFunction>
  void ForLoopsOfVertex(std::uint32_t v, TFunction && f) const
  {
    if (v < m_SurfaceVertices)
    {
      for (std::uint64_t k = m_CubesOfVertexStart[v]; k < m_CubesOfVertexStart[v + 1]; ++k)
      {
        const std::uint32_t c = m_CubesOfVertex[k];
        for (std::uint64_t j = m_LoopStart[c]; j < m_LoopStart[c + 1]; ++j)
        {
          f(std::uint32_t(j));
        }
      }
      return;
    }
    const auto found = m_LoopsOfSteinerPoint.find(v);
    if (found != m_LoopsOfSteinerPoint.end())
    {
      for (const std::uint32_t j : found->second)
      {
        f(j);
      }
    }
  }

  /** The loops around vertex `id`'s Delaunay neighbours. */
  template<typename TFunction>
  void ForLoopsAround(std::uint32_t id, TFunction && f) const
  {
    for (const std::uint32_t v : m_Delaunay.Neighbours(id))
    {
      ForLoopsOfVertex(v, f);
    }
  }

  /** The triangles, loop after loop. */
  TTriangleVector Rebuild() const
  {
    // The cubes of the held loops, in output order; the triangles between them are copied as the
    // extractor wrote them.
    std::vector<std::uint32_t> heldCubes;
    heldCubes.reserve(m_Held.size());
    for (const auto & entry : m_Held)
    {
      heldCubes.push_back(m_CubeOfLoop[entry.first]);
    }
    std::sort(heldCubes.begin(), heldCubes.end());
    heldCubes.erase(std::unique(heldCubes.begin(), heldCubes.end()), heldCubes.end());
    TTriangleVector rebuilt;
    rebuilt.reserve(m_Triangles.size() + 16 * m_Held.size());
    std::uint64_t copied = 0; // triangles of the extractor copied so far
    for (const std::uint32_t c : heldCubes)
    {
      const SurfaceCubeRecord & cube = m_Cubes[c];
      rebuilt.insert(rebuilt.end(),
                     m_Triangles.begin() + std::ptrdiff_t(3 * copied),
                     m_Triangles.begin() + std::ptrdiff_t(3 * cube.firstTriangle));
      for (std::uint64_t i = m_LoopStart[c]; i < m_LoopStart[c + 1]; ++i)
      {
        ForTriangles(i, [&](const Triangle & t) { rebuilt.insert(rebuilt.end(), t.begin(), t.end()); });
      }
      copied = cube.firstTriangle + m_Table[cube.configuration].numberOfTriangles;
    }
    rebuilt.insert(rebuilt.end(), m_Triangles.begin() + std::ptrdiff_t(3 * copied), m_Triangles.end());
    return rebuilt;
  }

  /** Did inserting `ids` for loop `self` keep every settled loop made of facets, or can those they
   * broke be triangulated again with facets on the points they have? An insertion only destroys
   * facets between the new point's neighbours. The new triangulations go to `mended`. */
  bool Mendable(const std::vector<std::uint32_t> & ids,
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

  /** Gives loop `i` a surface of facets over its boundary: its interior points are taken out, then
   * the facet programme (disks) or the facet surface search (tubes), then the search around one new
   * point inside the cube, taken from a list of candidates; a candidate is kept only if it breaks
   * no settled loop. If nothing works, the loop is put back as it was. */
  bool Repair(std::size_t i)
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
        const bool surface =
          budget > 0 && FindFacetSurface(withPoints, facets, found, std::min(budget, perTry), &nodes);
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

  /** The last resort for a loop left with triangles that are not facets: the patch of it and the
   * loops around it, grown one loop at a time across its boundary edges (across a triangle that is
   * not a facet first), is triangulated again with facets: on the patch's own vertices, else
   * without its inner Steiner points (a removal destroys no facet elsewhere), and while the patch
   * has at most 3 loops, with new points in the first loop's cube, the loops they break joining the
   * patch. The new patch has the same boundary and Euler characteristic and is one piece, so the
   * surface keeps its topology; it uses no edge of the surface around it. No loop outside the patch
   * changes. The patch's triangles go to the first loop of the region, the others are left empty. */
  bool MergeWithNeighbours(std::size_t i, std::size_t maximumVertices, std::size_t nodeLimit)
  {
    std::vector<std::uint32_t> region{ Absorber(std::uint32_t(i)) };
    for (;;)
    {
      FacetSurfaceProblem problem;
      std::vector<std::uint32_t> next;
      std::vector<std::uint32_t> inner;
      if (!PatchProblem(region, problem, inner, next) || problem.vertices.size() > maximumVertices)
      {
        return false;
      }
      std::vector<Triangle> found;
      bool ok = FindFacetSurface(problem, m_Delaunay, found, nodeLimit);
      if (!ok && !inner.empty())
      {
        FacetSurfaceProblem without = problem;
        without.vertices.erase(std::remove_if(without.vertices.begin(),
                                              without.vertices.end(),
                                              [&](std::uint32_t v)
                                              { return std::find(inner.begin(), inner.end(), v) != inner.end(); }),
                               without.vertices.end());
        without.faces.resize(without.vertices.size());
        for (const std::uint32_t v : inner)
        {
          m_Delaunay.Remove(v);
        }
        ok = FindFacetSurface(without, m_Delaunay, found, nodeLimit);
        if (ok)
        {
          m_Removed.insert(m_Removed.end(), inner.begin(), inner.end());
        }
        else
        {
          PutBack(region, inner, problem.boundary[0].first);
        }
      }
      if (!ok && region.size() <= 3 && region[0] == i)
      {
        ok = MergeWithPoints(region, found, nodeLimit / 10, maximumVertices);
        mergesWithNewPoints += ok ? 1 : 0;
      }
      if (ok)
      {
        Loop(region[0]).triangles = found;
        Register(region[0]);
        for (const std::uint32_t j : region)
        {
          settled[j] = 1;
        }
        for (std::size_t k = 1; k < region.size(); ++k)
        {
          Loop(region[k]).triangles.clear();
          m_AbsorbedInto[region[k]] = region[0];
        }
        return true;
      }
      if (next.empty())
      {
        return false;
      }
      region.push_back(next[0]);
    }
  }

  /** New points inside the cube of the region's first loop: the first 40 places a repair tries one
   * point at, then for a tube its rings and corner stacks. The loops outside the region that a set
   * of points breaks join the region (at most 8 loops in all), and the search looks for the surface
   * over the grown patch and the points; else the points are taken back. On success `region` is
   * the grown one and the points stay. */
  bool MergeWithPoints(std::vector<std::uint32_t> & region,
                       std::vector<Triangle> & found,
                       std::size_t nodeLimit,
                       std::size_t maximumVertices)
  {
    const LoopState loop = Loop(region[0]);
    std::vector<std::vector<Point>> sets;
    const std::vector<Point> single = RepairCandidates(loop, Positions());
    for (std::size_t k = 0; k < std::min<std::size_t>(single.size(), 40); ++k)
    {
      sets.push_back({ single[k] });
    }
    if (loop.tube)
    {
      for (auto & ring : TubeRings(loop, Positions()))
      {
        sets.push_back(std::move(ring));
      }
      for (auto & stack : CornerRings(loop, Positions()))
      {
        sets.push_back(std::move(stack));
      }
    }
    const std::uint32_t near = loop.cycles[0][0];
    for (const auto & points : sets)
    {
      std::vector<std::uint32_t> ids = AddPoints(points, near);
      std::vector<std::uint32_t> grown = region;
      for (std::size_t k = 0; ids.size() == points.size() && k < ids.size(); ++k)
      {
        ForLoopsAround(ids[k],
                       [&](std::uint32_t j)
                       {
                         j = Absorber(j);
                         if (std::find(grown.begin(), grown.end(), j) == grown.end() && !AllFacets(std::size_t(j)))
                         {
                           grown.push_back(j);
                         }
                       });
      }
      FacetSurfaceProblem problem;
      std::vector<std::uint32_t> inner, next;
      if (ids.size() == points.size() && grown.size() <= 8 && PatchProblem(grown, problem, inner, next) &&
          problem.vertices.size() + ids.size() <= maximumVertices)
      {
        problem.vertices.insert(problem.vertices.end(), ids.begin(), ids.end());
        problem.faces.resize(problem.vertices.size(), 0);
        if (FindFacetSurface(problem, m_Delaunay, found, nodeLimit))
        {
          region = grown;
          return true;
        }
      }
      DropLast(ids);
    }
    return false;
  }

  /** The last resort after the merge: a conforming Delaunay refinement of the surface itself. The
   * loop's triangles are subdivided (SubdividedPatch), with points on them, until each piece is a
   * facet, the largest piece that is not a facet first (SubdivisionPoint says where). The loop
   * across a split edge joins the patch, and so does every loop a new point breaks (an insertion
   * destroys facets between its Delaunay neighbours only). The surface keeps its shape and its
   * topology by construction. After `maximumPoints` points, or at a point that is a vertex already
   * (the pieces have shrunk to rounding), everything is taken back. */
  bool Subdivide(std::size_t i, std::size_t maximumPoints)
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
  Point SubdivisionPoint(const Triangle & t, int & edge) const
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

  /** Vertex v in physical coordinates, as the triangulation holds it. */
  Point Physical(std::uint32_t v) const { return ToPhysical(Position(v)); }

  /** A point in index coordinates where the triangulation puts it, and the output will: the one
   * index-to-physical function. */
  Point ToPhysical(const Point & p) const { return m_Geometry.Apply(p); }

  /** The surface problem of the patch made of the region's loops: its boundary (false if it is not
   * simple, or if there is none: a closed component is left to the subdivision), its vertices,
   * its Euler characteristic, and the edges of the surface around it. Also the patch's Steiner
   * points off its boundary, and the loops across its boundary edges, those across a triangle
   * that is not a facet first. */
  bool PatchProblem(const std::vector<std::uint32_t> & region,
                    FacetSurfaceProblem & problem,
                    std::vector<std::uint32_t> & inner,
                    std::vector<std::uint32_t> & next) const
  {
    std::vector<Triangle> patch;
    for (const std::uint32_t j : region)
    {
      ForTriangles(j, [&](const Triangle & t) { patch.push_back(t); });
    }
    std::set<std::pair<std::uint32_t, std::uint32_t>> halfEdges, defectEdges;
    // The Delaunay neighbours of the triangles that are not facets: some of them stand in the way.
    std::set<std::uint32_t> near;
    std::vector<char> facet(patch.size());
    for (std::size_t n = 0; n < patch.size(); ++n)
    {
      const Triangle & t = patch[n];
      facet[n] = m_Delaunay.IsFacet(t[0], t[1], t[2]) ? 1 : 0;
      for (int k = 0; k < 3; ++k)
      {
        halfEdges.emplace(t[k], t[(k + 1) % 3]);
        if (!facet[n])
        {
          defectEdges.emplace(t[(k + 1) % 3], t[k]);
          for (const std::uint32_t w : m_Delaunay.Neighbours(t[k]))
          {
            near.insert(w);
          }
        }
      }
    }
    problem.boundary = BoundaryHalfEdges(patch);
    std::set<std::uint32_t> starts;
    for (const auto & [u, v] : problem.boundary)
    {
      if (!starts.insert(u).second)
      {
        return false; // a vertex where the boundary passes twice
      }
    }
    if (problem.boundary.empty())
    {
      return false; // the region is a whole component of the surface, with nothing around it
    }
    for (std::size_t n = 0; n < patch.size(); ++n)
    {
      problem.vertices.insert(problem.vertices.end(), patch[n].begin(), patch[n].end());
      if (facet[n])
      {
        problem.preferred.push_back(patch[n]);
      }
    }
    std::sort(problem.vertices.begin(), problem.vertices.end());
    problem.vertices.erase(std::unique(problem.vertices.begin(), problem.vertices.end()), problem.vertices.end());
    problem.faces.assign(problem.vertices.size(), 0);
    const std::size_t edges = (halfEdges.size() + problem.boundary.size()) / 2;
    problem.eulerCharacteristic = int(long(problem.vertices.size()) - long(edges) + long(patch.size()));
    for (const std::uint32_t v : problem.vertices)
    {
      if (v >= m_SurfaceVertices && starts.count(v) == 0)
      {
        inner.push_back(v);
      }
    }
    std::vector<std::uint32_t> urgent, other;
    for (const std::uint32_t v : starts)
    {
      ForLoopsOfVertex(v,
                       [&](std::uint32_t j)
                       {
                         j = Absorber(j);
                         if (std::find(region.begin(), region.end(), j) != region.end())
                         {
                           return;
                         }
                         bool across = false, inTheWay = false, defect = false;
                         ForTriangles(j,
                                      [&](const Triangle & t)
                                      {
                                        for (int k = 0; k < 3; ++k)
                                        {
                                          const std::uint32_t a = t[k], b = t[(k + 1) % 3];
                                          problem.forbidden.emplace_back(a, b);
                                          across = across || halfEdges.count({ b, a }) != 0;
                                          defect = defect || defectEdges.count({ a, b }) != 0;
                                          inTheWay =
                                            inTheWay ||
                                            (near.count(a) != 0 &&
                                             !std::binary_search(problem.vertices.begin(), problem.vertices.end(), a));
                                        }
                                      });
                         auto & list = defect || (across && inTheWay) ? urgent : other;
                         if (across && std::find(list.begin(), list.end(), j) == list.end())
                         {
                           list.push_back(j);
                         }
                       });
    }
    std::sort(urgent.begin(), urgent.end());
    std::sort(other.begin(), other.end());
    next = urgent;
    for (const std::uint32_t j : other)
    {
      if (std::find(next.begin(), next.end(), j) == next.end())
      {
        next.push_back(j);
      }
    }
    return true;
  }

  /** Inserts the removed points again (under new ids) and renames them in the region's loops: the
   * same points give the same triangulation. */
  void PutBack(const std::vector<std::uint32_t> & region,
               const std::vector<std::uint32_t> & removed,
               std::uint32_t near)
  {
    m_Removed.insert(m_Removed.end(), removed.begin(), removed.end());
    const auto renamed = Reinsert(removed, near);
    for (const std::uint32_t j : region)
    {
      Rename(Loop(j).triangles, renamed);
      Register(j);
    }
  }

  /** Inserts the points `removed` (taken out of the triangulation, still in m_Points) again, in
   * order, under new ids: old id to new. They change nothing around them, so the loops near them
   * are not checked again. */
  std::map<std::uint32_t, std::uint32_t> Reinsert(const std::vector<std::uint32_t> & removed, std::uint32_t near)
  {
    std::map<std::uint32_t, std::uint32_t> renamed;
    for (const std::uint32_t old : removed)
    {
      renamed[old] = AddPoint(Position(old), near);
      inserted.pop_back();
    }
    return renamed;
  }

  static void Rename(std::vector<Triangle> & triangles, const std::map<std::uint32_t, std::uint32_t> & renamed)
  {
    for (auto & t : triangles)
    {
      for (auto & v : t)
      {
        const auto it = renamed.find(v);
        v = it == renamed.end() ? v : it->second;
      }
    }
  }

  /** The loop that holds loop j's triangles since a merge (j itself if none). */
  std::uint32_t Absorber(std::uint32_t j) const
  {
    for (auto found = m_AbsorbedInto.find(j); found != m_AbsorbedInto.end(); found = m_AbsorbedInto.find(j))
    {
      j = found->second;
    }
    return j;
  }

  /** Drops the removed points from `points`, renumbers the rest (and the triangulation). */
  void Compact(TTriangleVector & triangles)
  {
    if (m_Removed.empty())
    {
      return;
    }
    // Only Steiner points are removed: the ids below the first removed one stay, and only the
    // triangles of held loops have larger ones.
    const std::size_t n = m_Points.size() / 3;
    const std::uint32_t first = *std::min_element(m_Removed.begin(), m_Removed.end());
    std::vector<char> removed(n, 0);
    for (const std::uint32_t id : m_Removed)
    {
      removed[id] = 1;
    }
    std::vector<std::uint32_t> newId(n);
    std::iota(newId.begin(), newId.begin() + first, 0u);
    std::size_t next = first;
    for (std::size_t old = first; old < n; ++old)
    {
      newId[old] = std::uint32_t(next);
      if (!removed[old])
      {
        for (int a = 0; a < 3; ++a)
        {
          m_Points[3 * next + a] = m_Points[3 * old + a];
        }
        ++next;
      }
    }
    m_Points.resize(3 * next);
    for (auto & v : triangles)
    {
      if (v < first)
      {
        continue;
      }
      if (removed[v])
      {
        throw std::logic_error("a removed Steiner point is still in a triangle");
      }
      v = newId[v];
    }
    m_Delaunay.Renumber(newId);
  }

private:
  /** The loop's boundary, oriented as its triangles traverse it, and its vertices. */
  FacetSurfaceProblem BoundaryProblem(const LoopState & loop) const
  {
    FacetSurfaceProblem problem;
    problem.eulerCharacteristic = loop.tube ? 0 : 1;
    for (std::size_t c = 0; c < loop.cycles.size(); ++c)
    {
      problem.vertices.insert(problem.vertices.end(), loop.cycles[c].begin(), loop.cycles[c].end());
      problem.faces.insert(problem.faces.end(), loop.faces[c].begin(), loop.faces[c].end());
    }
    if (!loop.Local())
    {
      // A disk's triangles run along its cycle.
      const auto & cycle = loop.cycles[0];
      for (std::size_t j = 0; j < cycle.size(); ++j)
      {
        problem.boundary.emplace_back(cycle[j], cycle[(j + 1) % cycle.size()]);
      }
      return problem;
    }
    problem.boundary = BoundaryHalfEdges(loop.triangles);
    return problem;
  }

  const CubeConfigurationTable & m_Table;
  const SurfaceCubeRecords & m_Cubes;
  const TTriangleVector & m_Triangles;
  const IndexToPhysical m_Geometry;
  DelaunayTriangulation & m_Delaunay;
  TPointVector & m_Points;
  const std::size_t m_SurfaceVertices;
  LargeArray<std::uint64_t> m_LoopStart;          // by cube; one more at the end
  LargeArray<std::uint32_t> m_CubeOfLoop;         // by loop
  LargeArray<std::uint64_t> m_CubesOfVertexStart; // by C-vertex; one more at the end
  LargeArray<std::uint32_t> m_CubesOfVertex;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> m_LoopsOfSteinerPoint;
  std::unordered_map<std::uint32_t, LoopState> m_Held;
  std::unordered_map<std::uint32_t, std::uint32_t> m_AbsorbedInto;
  std::vector<std::uint32_t> m_Removed;
};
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
  Refinement<TPointVector, TTriangleVector> r(table, cubes, triangles, geometry, delaunay, points);
  const std::size_t numberOfLoops = r.NumberOfLoops();
  // The first round checks the loops of the cubes that are not made of facets; the others are
  // settled. From then on, the loops around new points are checked again: an insertion only
  // destroys facets between the new point's Delaunay neighbours.
  r.settled.assign(numberOfLoops, 1);
  LargeArray<char> candidate(numberOfLoops, 0);
  for (std::size_t i = 0; i < numberOfLoops; ++i)
  {
    candidate[i] = r.CubeOfLoop(i).allFacets ? 0 : 1;
  }
  auto markAroundInserted = [&]()
  {
    for (const std::uint32_t s : r.inserted)
    {
      r.ForLoopsAround(s, [&](std::uint32_t j) { candidate[j] = 1; });
    }
    r.inserted.clear();
  };

  SteinerRefinementOutcome outcome;
  LargeArray<char> changed(numberOfLoops, 0);
  for (int round = 0; round < maximumRounds; ++round)
  {
    markAroundInserted();
    std::vector<std::size_t> defective;
    for (std::size_t i = 0; i < numberOfLoops; ++i)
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
    if (defective.empty())
    {
      break;
    }
    outcome.rounds = round + 1;
    // 1. Split the C-edges that are not Delaunay edges, once for both cubes that share them.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> split;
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
    std::vector<std::size_t> changedList(defective);
    for (const std::size_t i : defective)
    {
      changed[i] = 1;
    }
    // The split point goes into the cycle of every loop that has the edge (both cubes), and into
    // the triangle on that edge: a disk whose repair fails later keeps triangles that match its
    // cycle and its neighbour's, so the surface stays a closed manifold.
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
            if (!changed[i])
            {
              changed[i] = 1;
              changedList.push_back(i);
            }
            r.Register(i);
            break;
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
    // 2. Every loop that is defective or was split, in loop order: the facet programme on its new
    //    cycle, else a repair around points inside its cube.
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
  // The loops around the last round's points, checked once more; every other loop's state is
  // known. A loop still not made of facets is triangulated again with its neighbours (a merge
  // changes no loop outside its patch); then the loops left are counted.
  markAroundInserted();
  for (std::size_t i = 0; i < numberOfLoops; ++i)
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
    if (!r.settled[i] && r.Subdivide(i, RefinementLimits::SubdivisionNodeLimit))
    {
      ++outcome.subdividedPatches;
    }
  }
  for (std::size_t i = 0; i < numberOfLoops; ++i)
  {
    if (!r.settled[i])
    {
      ++outcome.residualLoops;
      r.ForTriangles(
        i, [&](const Triangle & t) { outcome.nonFacetTriangles += delaunay.IsFacet(t[0], t[1], t[2]) ? 0 : 1; });
    }
  }
  TTriangleVector rebuilt = r.Rebuild();
  triangles.swap(rebuilt);
  r.Compact(triangles);
  outcome.steinerPoints = points.size() / 3 - surfaceVertices;
  outcome.cornerRingRepairs = r.cornerRingRepairs;
  outcome.mergesWithNewPoints = r.mergesWithNewPoints;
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
