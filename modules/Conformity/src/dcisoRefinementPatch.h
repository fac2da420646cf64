#ifndef dcisoRefinementPatch_h
#define dcisoRefinementPatch_h

// The Steiner-point refinement's shared pieces: its limits, and the patch of one loop (LoopState)
// with the operations every strategy uses. Internal to the conforming mode (src/).
#include "dcisoDelaunayTriangulation.h"
#include "dcisoFacetSurfaceSearch.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace dciso
{
/** \brief The refinement's limits, in one place. Search budgets count nodes of the facet-surface
 * search (FindFacetSurface); lengths are in voxels (cube-local units). The values are those the
 * refinement was tuned with: every stress seed of docs/conformity.md conforms with them, and a
 * loop that hits one is left to the next strategy (edge splits, then the merge, then the
 * subdivision, then the wide merge), never to a wrong surface. */
struct RefinementLimits
{
  /** Search work on one repair of a loop; a loop that needs more is left for the edge splits. */
  static constexpr std::size_t RepairBudget = 40000;
  /** The same again for a tube's stacks of corner rings, which need larger searches. */
  static constexpr std::size_t CornerRingBudget = 40000;
  /** Per try: a stack of rings (more than 8 points), and one or two points. */
  static constexpr std::size_t NodesPerRingStackTry = 20000;
  static constexpr std::size_t NodesPerPointTry = 2000;
  /** Pairs of points are tried among the first candidates only (16: 120 pairs). */
  static constexpr std::size_t PairCandidates = 16;
  /** A merge takes neighbouring loops up to this many vertices, with this search budget. */
  static constexpr std::size_t MergeMaximumVertices = 64;
  static constexpr std::size_t MergeNodeLimit = 200000;
  /** The wide merge, for the loops every subdivision left: regions of up to this many vertices,
   * with this search budget (so the merge with new points gets 100,000 nodes a try). It runs only
   * where a loop would be left, so no surface that conforms without it changes; the merge above
   * keeps its limits, which bound the cost of every surface that conforms (a region grows one loop
   * at a time, each size searched anew). On anisotropic noise (40^3 at 0.7 x 1 x 1.6 mm) the wide
   * merge makes surfaces conform that kept a loop (docs/conformity.md has the counts). */
  static constexpr std::size_t WideMergeMaximumVertices = 96;
  static constexpr std::size_t WideMergeNodeLimit = 1000000;
  /** The Steiner points one subdivision of a patch may add before it is taken back: enough for
   * every stress seed of docs/conformity.md. The patches that hit it were still shrinking their
   * pieces (to 1e-4 mm and below); five times as many did not finish one of them. */
  static constexpr std::size_t SubdivisionPoints = 20000;
  /** A subdivision that needs more points than this is taken back, and the rules are weighed, each
   * with fewer points than the best so far (Refinement::SubdivideWithFewestPoints), from the shells
   * across flat neighbours, which on the bone with 2.5 mm slices needed 23 to 243 points where the
   * midpoint splits needed thousands or gave up after 20,000: many points are the sign of splits
   * running away between pieces at a small angle, the classic failure of Delaunay refinement that
   * Ruppert's shells cure. In an 8 x 8 x 7 crop of the anisotropic bone, (26,6), midpoint splits
   * took 17,739 points, 34,644 triangles in one cube with edges of 1e-4 mm, where the shells across
   * flat neighbours take 435; in noise 24^3 at 0.7 x 1 x 1.6 mm, seed 26, (26,6), the concentric
   * shells left 16,540 in one cube (docs/conformity.md). Below it no other rule is tried: no
   * subdivision of the 320 isotropic noise and ties surfaces at 24^3 needs more, and the surfaces
   * stay as they were. */
  static constexpr std::size_t WeighedSubdivisionPoints = 2000;
  /** The search for a triangulation of a loop's boundary that crosses none of the other loops of
   * its cube (Refinement::Untangle): 50 times a loop's own search. The two loops of the bone with
   * 2.5 mm slices (seed 4) it made again took 2,426 and 4,049 nodes. It runs only before a
   * subdivision that would fail otherwise. */
  static constexpr std::size_t UntangleNodeLimit = 100000;
  /** An untangled triangle has no corner whose sine is below this (about 6e-5 degrees): a split
   * point and the ends of the edge it split are collinear but for rounding, and a subdivision
   * cannot split such a triangle's long edge (its midpoint is the third vertex). The rounds'
   * needles have corners of 0.01 degrees (sine 1.7e-4) and stay allowed. */
  static constexpr double UntangleMinimumSine = 1e-6;
  /** Corner rings stop this far from their corner: under half a voxel, so that they stay in the
   * corner's octant of the cube. */
  static constexpr double CornerRingReach = 0.45;
  /** A Steiner point counts as inside its cube only this far from every face. */
  static constexpr double InsideCubeMargin = 1e-3;
};

using Point = std::array<double, 3>;
using Triangle = std::array<std::uint32_t, 3>;
using HalfEdge = std::pair<std::uint32_t, std::uint32_t>;

/** The loop of a cube as the refinement holds it: its boundary cycles and its triangles. "Loop"
 * here is the refinement's unit, a disk or a tube (one loop, two cycles); the cube table counts a
 * tube's two C-loops. */
struct LoopState
{
  /** Boundary cycles in loop order with the cube faces of each vertex: one for a disk, two for a tube. */
  std::vector<std::vector<std::uint32_t>> cycles;
  std::vector<std::vector<std::uint8_t>> faces;
  std::vector<Triangle> triangles;
  /** Steiner points inside the cube, used by this loop only. */
  std::vector<std::uint32_t> interior;
  /** The cube's lowest corner, in index coordinates. */
  Point origin{};
  bool tube{ false };
  /** How often a repair of this loop broke other loops (twice at most). */
  int forced{ 0 };
  /** A local loop (a tube, or one with interior points) is changed by edge splits of its own
   * triangles or by a repair, never by the facet programme over its cycle alone. */
  bool Local() const { return tube || !interior.empty(); }
};

/** The half-edges (u, v) of `triangles` whose twin (v, u) is in none of them: the patch's
 * boundary, in (u, v) order. */
std::vector<HalfEdge> BoundaryHalfEdges(const std::vector<Triangle> & triangles);

/** The problem without the vertices `removed` (and their faces): a patch without its inner Steiner
 * points, which the merge and the untangling take out of the triangulation. */
void RemoveVertices(FacetSurfaceProblem & problem, const std::vector<std::uint32_t> & removed);

/** Faces of the cube (2 * axis + side) that a cube edge lies on. */
std::uint8_t FaceMask(int edgeId);

/** The facet programme over a disk's cycle, with chords between vertices of one face forbidden. */
bool TriangulateCycleWithFacets(LoopState & loop, const DelaunayTriangulation & delaunay);

/** Splits the triangle that holds boundary edge (u, v) at s, keeping its orientation. */
void SplitTriangleAtEdge(LoopState & loop, std::uint32_t u, std::uint32_t v, std::uint32_t s);
} // namespace dciso

#endif
