#ifndef dcisoRefinement_h
#define dcisoRefinement_h

// The Steiner-point refinement of the conforming mode: its state and the strategies that
// RefineWithSteinerPoints (dcisoSteinerRefinement.cxx) runs in order. The store of loops and the
// points live here (their code in dcisoRefinement.cxx); each strategy has its file:
// dcisoRefinementRepair.cxx (the repair of one loop), dcisoRefinementMerge.cxx (a patch of
// neighbouring loops triangulated again), dcisoRefinementSubdivision.cxx (the patch refined with
// points on its own triangles), dcisoRefinementUntangle.cxx (before a subdivision, the loops of
// its cube that a loop crosses made again over their boundaries). Internal (src/).
#include "dcisoConformingTriangulation.h"
#include "dcisoFacetSurfaceSearch.h"
#include "dcisoIsoSurfaceExtractor.h"
#include "dcisoRefinementPatch.h"
#include "dcisoRepairCandidates.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <set>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace dciso
{
/** The one instantiation RefineWithSteinerPoints has: the extractor's arrays. */
using PointVector = decltype(IsoSurfaceMesh::points);
using TriangleVector = decltype(IsoSurfaceMesh::triangles);

/** The refinement's state: the loops, the points, and which loops use which vertex.
 *
 * Loops are numbered cube after cube (a tube is one loop). Only the loops the refinement touches
 * are held as LoopState; the others are read from the cube records and the triangle array. */
class Refinement
{
public:
  Refinement(const CubeConfigurationTable & table,
             const SurfaceCubeRecords & cubes,
             const TriangleVector & triangles,
             const IndexToPhysical & geometry,
             DelaunayTriangulation & delaunay,
             PointVector & points);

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
  /** Refuse a repair whose surface crosses another loop of its cube (CrossesOtherLoopsOfItsCube):
   * the second attempt's rule, for a surface that keeps loops without it. */
  bool refuseCrossings{ false };
  /** Loops a subdivision takes in from the start besides its own (set by SubdivideUntangled). */
  std::vector<std::uint32_t> subdivideAlso;
  /** See SteinerRefinementOutcome. */
  std::uint64_t cornerRingRepairs{ 0 }, mergesWithNewPoints{ 0 }, untangledLoops{ 0 };
  /** Points that subdivisions added and took back again: the work of the subdivisions not kept. */
  std::uint64_t subdivisionPointsTakenBack{ 0 };

  /** FindFacetSurface, through the refinement's memo of large searches (the same outcomes). */
  bool FindSurface(const FacetSurfaceProblem & problem,
                   const FacetQuery & facets,
                   std::vector<Triangle> & found,
                   std::size_t nodeLimit = DefaultSearchNodeLimit,
                   std::size_t * nodesUsed = nullptr)
  {
    return FindFacetSurface(problem, facets, found, nodeLimit, nodesUsed, &m_SearchMemo);
  }
  const FacetSurfaceSearchMemo & SearchMemo() const { return m_SearchMemo; }

  /** Loop i, held from now on. */
  LoopState & Loop(std::size_t i);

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
  void Register(std::size_t i);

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
  TriangleVector Rebuild() const;

  /** Did inserting `ids` for loop `self` keep every settled loop made of facets, or can those they
   * broke be triangulated again with facets on the points they have? An insertion only destroys
   * facets between the new point's neighbours. The new triangulations go to `mended`. */
  bool Mendable(const std::vector<std::uint32_t> & ids,
                std::size_t self,
                std::vector<std::pair<std::size_t, std::vector<Triangle>>> & mended,
                std::vector<std::uint32_t> & unmended);

  /** Does a triangle of `triangles` (a surface for loop `self`) cross a triangle of another loop
   * of the same cube (or of the patch that absorbed it)? The loops of one cube have disjoint
   * cycles on its faces, so they have surfaces that do not cross; a repair whose surface crosses
   * a neighbour's can leave that neighbour no surface of facets at all. */
  bool CrossesOtherLoopsOfItsCube(std::size_t self, const std::vector<Triangle> & triangles) const;
  /** The same, for a surface with the point `trial` (not added yet, the next id) if not null. */
  bool CrossesOtherLoopsOfItsCube(std::size_t self, const std::vector<Triangle> & triangles, const Point * trial);
  /** The loops that hold the triangles of the other loops of loop `self`'s cube (their absorbers),
   * each once, without the one that holds self's. */
  std::vector<std::uint32_t> OtherLoopsOfItsCube(std::size_t self) const;

  /** Gives loop `i` a surface of facets over its boundary: its interior points are taken out, then
   * the facet programme (disks) or the facet surface search (tubes), then the search around one new
   * point inside the cube, taken from a list of candidates; a candidate is kept only if it breaks
   * no settled loop. If nothing works, the loop is put back as it was. */
  bool Repair(std::size_t i);

  /** The last resort for a loop left with triangles that are not facets: the patch of it and the
   * loops around it, grown one loop at a time across its boundary edges (across a triangle that is
   * not a facet first), is triangulated again with facets: on the patch's own vertices, else
   * without its inner Steiner points (a removal destroys no facet elsewhere), and while the patch
   * has at most 3 loops, with new points in the first loop's cube, the loops they break joining the
   * patch. The new patch has the same boundary and Euler characteristic and is one piece, so the
   * surface keeps its topology; it uses no edge of the surface around it. No loop outside the patch
   * changes. The patch's triangles go to the first loop of the region, the others are left empty. */
  bool MergeWithNeighbours(std::size_t i, std::size_t maximumVertices, std::size_t nodeLimit);

  /** New points inside the cube of the region's first loop: the first 40 places a repair tries one
   * point at, then for a tube its rings and corner stacks. The loops outside the region that a set
   * of points breaks join the region (at most 8 loops in all), and the search looks for the surface
   * over the grown patch and the points; else the points are taken back. On success `region` is
   * the grown one and the points stay. */
  bool MergeWithPoints(std::vector<std::uint32_t> & region,
                       std::vector<Triangle> & found,
                       std::size_t nodeLimit,
                       std::size_t maximumVertices);

  /** How a subdivision refines (docs/design-conforming.md, step 7b). `Midpoints`: edges split at
   * their midpoints, flips only inside each triangle the patch was given. `Shells`: an edge from
   * a vertex the patch had before to one it added is split at the power of two (mm) nearest half
   * its length, measured from the old vertex (Ruppert's concentric shells). `ShellsAndFlatNeighbours`:
   * the same, and neighbouring triangles of one loop in one plane count as one for the flips, which
   * can then undo the fans of needles that repeated edge splits leave. */
  enum class SubdivisionRule
  {
    Midpoints,
    Shells,
    ShellsAndFlatNeighbours
  };

  /** The last resort after the merge: a conforming Delaunay refinement of the surface itself. The
   * loop's triangles are subdivided (SubdividedPatch), with points on them, until each piece is a
   * facet, the largest piece that is not a facet first (SubdivisionPoint says where). The loop
   * across a split edge joins the patch, and so does every loop a new point breaks (an insertion
   * destroys facets between its Delaunay neighbours only). The surface keeps its shape and its
   * topology by construction. After `maximumPoints` points, or at a point that is a vertex already
   * (the pieces have shrunk to rounding), everything is taken back. */
  bool Subdivide(std::size_t i, std::size_t maximumPoints, SubdivisionRule rule);

  /** What Untangle did: nothing (the loop crosses no other loop of its cube, or it was merged), a
   * new triangulation of the loops it crosses, or nothing because none of them has one that avoids
   * the others (within RefinementLimits::UntangleNodeLimit). */
  enum class Untangling
  {
    NotNeeded,
    Untangled,
    Impossible
  };

  /** A loop Untangle made again, and how to put it back (Tangle). */
  struct UntangledLoop
  {
    std::uint32_t loop{ 0 };
    bool settled{ false };
    std::vector<Triangle> before;
    /** Its Steiner points inside the cube, taken out of the triangulation, and its list of them
     * (LoopState::interior) before. */
    std::vector<std::uint32_t> removed, interior;
  };

  /** Where loop i's triangles cross another loop of its cube (a repair of that loop made its disk
   * of facets about Steiner points inside the cube, and i's triangles, split along the faces but
   * never repaired, pass through it), each loop i crosses is made again over its boundary alone,
   * its Steiner points inside the cube taken out of the triangulation, so that it crosses none of
   * the others (it is then no longer made of facets, and the subdivision takes it in too). Two
   * triangles that cross are never both facets, and a subdivision keeps its patch's shape: without
   * this, every subdivision of such a loop fails after its last point. */
  Untangling Untangle(std::size_t i, std::vector<UntangledLoop> & undo);
  bool TriangulateAvoiding(std::uint32_t j, const std::vector<Triangle> & obstacles, UntangledLoop & undo);
  /** Puts back what Untangle changed, last first, and empties `undo`. */
  void Tangle(std::vector<UntangledLoop> & undo);

  /** Subdivide (or SubdivideWithFewestPoints if `fewest`) after Untangle: false at once if the loop
   * cannot be untangled; the old triangles come back if the subdivision fails. */
  bool SubdivideUntangled(std::size_t i, std::size_t maximumPoints, SubdivisionRule rule, bool fewest);

  /** Subdivide with the rule `first`, within RefinementLimits::WeighedSubdivisionPoints points;
   * where that is not enough, it is taken back, and the rules from `first` on are weighed, the
   * last first (the shells across flat neighbours, then the concentric shells, then the midpoint
   * splits), each with fewer points than the best before it. The one that makes every piece a
   * facet with the fewest points is kept, run again (the triangulation is as it was, so it gives
   * the same points). */
  bool SubdivideWithFewestPoints(std::size_t i, std::size_t maximumPoints, SubdivisionRule first);

  /** Where a subdivision puts its next point for piece t (index coordinates); `edge` is the edge
   * split (t[edge] to t[edge + 1]), or -1 for a point inside t. The longest edge of t that is not
   * a Delaunay edge; else t's circumcentre if it lies inside t and in no edge's diametral ball
   * (else a sliver); else the edge whose ball it is in, or t's longest edge. Edges are split at
   * their midpoints. */
  Point SubdivisionPoint(const Triangle & t, int & edge) const;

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
                    std::vector<std::uint32_t> & next) const;
  struct PatchEdges;
  std::vector<std::uint32_t> LoopsAcross(const std::vector<std::uint32_t> & region,
                                         const std::set<std::uint32_t> & starts,
                                         const PatchEdges & edges,
                                         FacetSurfaceProblem & problem) const;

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
      LoopState & loop = Loop(j);
      Rename(loop.triangles, renamed);
      for (auto & v : loop.interior)
      {
        const auto it = renamed.find(v);
        v = it == renamed.end() ? v : it->second;
      }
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

  /** Takes every Steiner point out of the triangulation and the point array: the triangulation is
   * the one of the surface vertices again (it is unique), under their ids, for another attempt
   * from the start. Afterwards only CompactPoints may be used, once this refinement's points are
   * put back into `points`. */
  void TakeBackSteinerPoints();

  /** Per point id: was it taken out of the triangulation (m_Removed)? */
  std::vector<char> RemovedMask() const;

  /** Drops the removed points from `points`, renumbers the rest (and the triangulation). */
  void Compact(TriangleVector & triangles);

  /** The same for `points` and `triangles` alone; returns the new ids (by old id). */
  std::vector<std::uint32_t> CompactPoints(TriangleVector & triangles);

private:
  /** One subdivision of a loop's patch (dcisoRefinementSubdivision.cxx). */
  class Subdivision;

  /** What one repair of loop i has learnt so far, shared by its tries (dcisoRefinementRepair.cxx). */
  struct RepairState
  {
    RepairState(std::size_t loopId, LoopState & held, FacetSurfaceProblem boundary, std::vector<Point> places)
      : i(loopId)
      , loop(held)
      , problem(std::move(boundary))
      , candidates(std::move(places))
    {
    }
    std::size_t i;
    LoopState & loop;
    FacetSurfaceProblem problem;
    std::vector<Point> candidates;
    /** How many single candidates make a facet with each boundary edge, and the cells around
     * those edges, walked once for all the candidates tried on their conflict zones. */
    std::vector<std::size_t> reach;
    std::optional<EdgeRings> rings;
    /** Per single candidate tried on its conflict zone, in order: how many boundary edges it would
     * leave no edge of the triangulation (-1: the candidate is a vertex already). */
    std::vector<std::ptrdiff_t> losses;
    /** The loops the last kept try broke: mended ones with their new triangles, the others. */
    std::vector<std::pair<std::size_t, std::vector<Triangle>>> mended;
    std::vector<std::uint32_t> unmended;
    std::vector<Triangle> found;
    /** Tries that found a surface (kept or not), and the search work left. */
    std::size_t surfaces{ 0 };
    std::size_t budget{ RefinementLimits::RepairBudget };
  };
  bool TryRepairs(RepairState & st);
  bool TryRepairPoints(RepairState & st, const std::vector<Point> & points);
  void AskForSplits(const RepairState & st);
  std::size_t CountReach(RepairState & st, const ConflictZone & zone) const;
  bool PairMayGiveASurface(RepairState & st, std::size_t a, std::size_t b) const;
  std::size_t BoundaryEdgesThatAreNotDelaunay(const FacetSurfaceProblem & problem) const;
  void CountReachOfCandidates(RepairState & st, std::size_t notDelaunay) const;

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
  const TriangleVector & m_Triangles;
  const IndexToPhysical m_Geometry;
  DelaunayTriangulation & m_Delaunay;
  PointVector & m_Points;
  const std::size_t m_SurfaceVertices;
  LargeArray<std::uint64_t> m_LoopStart;          // by cube; one more at the end
  LargeArray<std::uint32_t> m_CubeOfLoop;         // by loop
  LargeArray<std::uint64_t> m_CubesOfVertexStart; // by C-vertex; one more at the end
  LargeArray<std::uint32_t> m_CubesOfVertex;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> m_LoopsOfSteinerPoint;
  std::unordered_map<std::uint32_t, LoopState> m_Held;
  std::unordered_map<std::uint32_t, std::uint32_t> m_AbsorbedInto;
  std::vector<std::uint32_t> m_Removed;
  FacetSurfaceSearchMemo m_SearchMemo;
};
} // namespace dciso

#endif
