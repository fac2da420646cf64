#ifndef dcisoConformingTriangulation_h
#define dcisoConformingTriangulation_h

#include "dcisoCubeConfigurationTable.h"
#include "dcisoDelaunayTriangulation.h"
#include "dcisoIndexToPhysical.h"
#include "dcisoLoopTriangulation.h"
#include "dcisoLargeArrayAllocator.h"
#include "dcisoSurfaceCubeRecords.h"

#include <array>
#include <cstdint>
#include <vector>

namespace dciso
{
/** What re-triangulating one cube on the Delaunay triangulation produced. */
struct ConformingCubeOutcome
{
  /** Loops of 4 or more C-vertices, and tubes, whose triangles were chosen among Delaunay facets. */
  int conformingLoops{ 0 };
  /** Loops (or tubes) with no triangulation made of Delaunay facets: their triangles are left as
   * they were (the hull triangulation). */
  int nonConformingLoops{ 0 };
};

/** \brief The `conforming` mode for one cube: every C-loop of 4 or more C-vertices (and the tube)
 * triangulated with facets of the Delaunay triangulation of all C-vertices, by the chord dynamic
 * programme; the triangulation itself resolves cospherical ties.
 *
 * `ids[e]` is the surface vertex id of the C-vertex on cube edge e. `triangles` holds the cube's
 * triangles as vertex ids, three per triangle, loop after loop as TriangulateCube writes them; the
 * loops that have a facet triangulation are overwritten in place, the others are left alone. */
ConformingCubeOutcome RetriangulateCubeOnDelaunay(unsigned configuration,
                                                  const CubeConfigurationTable & table,
                                                  const std::uint32_t * ids,
                                                  const DelaunayTriangulation & delaunay,
                                                  std::uint32_t * triangles);

struct SteinerRefinementOutcome
{
  /** Steiner points in the final surface. */
  std::uint64_t steinerPoints{ 0 };
  /** Loops (or tubes) still not made of Delaunay facets after the last round. */
  std::uint64_t residualLoops{ 0 };
  /** Triangles of those loops that are not facets. */
  std::uint64_t nonFacetTriangles{ 0 };
  /** Patches of several loops triangulated again together, the last resort. */
  std::uint64_t mergedPatches{ 0 };
  /** Patches subdivided until every piece is a facet, the resort after the merge. */
  std::uint64_t subdividedPatches{ 0 };
  /** Repairs kept on a stack of rings grown about a tube's corner (Repair's last single-loop
   * resort), and merges that needed new points in the loop's cube: what the tests of those two
   * strategies look for. */
  std::uint64_t cornerRingRepairs{ 0 };
  std::uint64_t mergesWithNewPoints{ 0 };
  /** Loops triangulated again so as not to cross another loop of their cube, in subdivisions
   * kept (Refinement::Untangle). */
  std::uint64_t untangledLoops{ 0 };
  /** Points that subdivisions added and took back (a rule weighed and not kept, a subdivision that
   * failed), over both attempts: the subdivisions' wasted work. */
  std::uint64_t subdivisionPointsTakenBack{ 0 };
  /** C-edges split at their midpoint in the rounds (the first strategy). */
  std::uint64_t edgeSplits{ 0 };
  int rounds{ 0 };
};

/** \brief Local refinement until every triangle is a Delaunay facet (docs/design-conforming.md).
 *
 * Each round finds the loops (disks, and tubes) whose triangles are not all facets of `delaunay`.
 * 1. A C-edge of such a loop that is not a Delaunay edge is split at its midpoint, a point on the
 *    cube face that both cubes sharing the face take into their loops.
 * 2. A loop so changed is triangulated again by the facet programme over its cycle.
 * 3. A loop that still has no disk of facets is repaired (FindFacetSurface): its own Steiner points
 *    inside the cube are taken out, then one new point inside the cube is tried at a list of
 *    places, then rings of points around a tube, then pairs of points. A repair is kept only if
 *    every loop it breaks can be triangulated again with facets on the points it has (twice per
 *    loop, one that breaks others is kept all the same; they are repaired in turn). A repair that
 *    finds nothing puts the loop back as it was and, if no point made a surface at all, asks for
 *    its least reachable C-edges to be split in the next round.
 * After the rounds, a loop still not made of facets is triangulated again together with the loops
 * around it (the merge), and if that fails, its triangles are subdivided, with the loops the new
 * points break, until every piece is a facet (SubdividedPatch; the surface keeps its shape); what
 * is left is merged again over wider regions. If loops are left even so, all of it is done again
 * from the start, refusing the repairs whose surface crosses another loop of its cube; that
 * attempt is kept if it leaves fewer loops, else the first attempt's surface and Steiner points
 * are put back.
 * Steiner points are added to `delaunay` and appended to `points` (index coordinates; the
 * triangulation holds geometry.Apply of them, the doubles the output will hold); points taken out again are dropped and
 * the ids compacted, in the triangulation too. Rounds stop when nothing is left to fix, or after `maximumRounds`.
 * `triangles` is rebuilt, loop after loop in cube order, so the result is deterministic. */
template<typename TPointVector, typename TTriangleVector>
SteinerRefinementOutcome RefineWithSteinerPoints(const CubeConfigurationTable & table,
                                                 const SurfaceCubeRecords & cubes,
                                                 const IndexToPhysical & geometry,
                                                 DelaunayTriangulation & delaunay,
                                                 TPointVector & points,
                                                 TTriangleVector & triangles,
                                                 int maximumRounds = 16);

} // namespace dciso

#endif
