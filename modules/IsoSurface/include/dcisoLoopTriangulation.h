#ifndef dcisoLoopTriangulation_h
#define dcisoLoopTriangulation_h

#include "dcisoCubeConfigurationTable.h"

#include <array>
#include <cstdint>

namespace dciso
{
using LocalPoint = std::array<double, 3>;
using LoopTriangle = std::array<std::uint8_t, 3>;

/** Exact orientation of (a, b, c, d), with CGAL's sign convention: +1 when d lies on the side
 * where (b - a) x (c - a) points, 0 when coplanar. A floating-point determinant decides where
 * Shewchuk's error bound certifies its sign; CGAL's exact Epick predicate decides the rest. */
int Orientation(const LocalPoint & a, const LocalPoint & b, const LocalPoint & c, const LocalPoint & d);

/** What one triangulation produced. */
struct LoopTriangulationOutcome
{
  int numberOfTriangles{ 0 };
  /** Triangles whose hull test was an exact tie (coplanar C-vertices, e.g. binary images). */
  int ties{ 0 };
  /** True when no triangulation passed the tests (never observed; a fan is emitted instead). */
  bool failed{ false };
};

/** \brief Triangulates one C-loop on the boundary of its local C-convex hull (paper, 3.2 and Lemma 1).
 *
 * `points` are the loop's C-vertices in loop order, in cube-local coordinates. A triangle
 * (i, j, k) of loop vertices is a hull facet when every other loop vertex lies on the fat side of
 * it: behind it (negative orientation) when kappa is 18 or 26, in front when kappa is 6. A dynamic
 * programme over the chords picks a triangulation made of such facets, with the fewest exact ties;
 * ties are broken by the smallest apex index, so the result is deterministic. Every orientation is
 * CGAL's exact Epick predicate. Triangles index into the loop order and keep its orientation. */
LoopTriangulationOutcome TriangulateLoopOnHull(const LocalPoint * points,
                                               int size,
                                               bool innerIsFat,
                                               LoopTriangle * triangles);

/** \brief The tube of figure 1(d): 6 triangles joining loop A and loop B (3 C-vertices each)
 * on the hull of both loops and the two fat corners. Indices 0-2 are A's vertices, 3-5 B's. */
LoopTriangulationOutcome TriangulateTubeOnHull(const LocalPoint * loopA,
                                               const LocalPoint * loopB,
                                               const LocalPoint & fatCornerA,
                                               const LocalPoint & fatCornerB,
                                               bool innerIsFat,
                                               LoopTriangle * triangles);

/** What the triangulation of one whole cube produced. */
struct CubeTriangulationOutcome
{
  int numberOfTriangles{ 0 };
  int ties{ 0 };
  int failures{ 0 };
  int loopsOfFourOrMore{ 0 };
};

/** \brief Triangulates every C-loop (or the tube) of one cube configuration.
 *
 * `edgePoints[e]` is the cube-local position of the C-vertex on cube edge e; only the edges of
 * the configuration's loops are read. Triangles are written as triples of cube edge ids, outward,
 * into `triangles` (room for 12). */
CubeTriangulationOutcome TriangulateCube(unsigned configuration,
                                         const CubeConfigurationTable & table,
                                         const LocalPoint * edgePoints,
                                         LoopTriangle * triangles);

} // namespace dciso

#endif
