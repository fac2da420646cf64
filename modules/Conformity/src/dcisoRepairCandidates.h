#ifndef dcisoRepairCandidates_h
#define dcisoRepairCandidates_h

// Where the repair of a loop tries its Steiner points: single points inside the cube, rings
// around a tube, stacks of rings about a corner. Pure geometry on the loop and the points' index
// coordinates. Internal to the conforming mode (src/).
#include "dcisoRefinementPatch.h"

namespace dciso
{
/** The index coordinates of vertex v, from x, y, z per vertex. */
struct PointPositions
{
  const double * xyz;
  Point operator()(std::uint32_t v) const { return { xyz[3 * v], xyz[3 * v + 1], xyz[3 * v + 2] }; }
};

/** Where a point inside the cube may make the loop's disk (or annulus) of facets: the centroid
 * of the boundary, points shifted from it along the loop's normal and towards each boundary
 * vertex, the centroids of the present triangles, the midpoints of the tube's rungs, then a
 * 5 x 5 x 5 grid over the cube by distance to the centroid. All strictly inside the cube. */
std::vector<Point> RepairCandidates(const LoopState & loop, const PointPositions & at);

/** Rings of points around a tube, one point per vertex q of either cycle C (the other one is
 * D): at a fraction t of the way from C's centroid to D's, pushed out by `factor` times the
 * blend (1 - t) (q - centroid C) + t (q' - centroid D), q' the vertex of D nearest to q. One
 * ring at t = 1/2, 1/3 or 2/3, then stacks of 2 to 4 evenly spaced rings; only rings strictly
 * inside the cube. */
std::vector<std::vector<Point>> TubeRings(const LoopState & loop, const PointPositions & at);

/** Stacks of rings growing from the cube corner each cycle of a tube surrounds (the corner
 * nearest its centroid): copies of the cycle scaled about that corner by g, g^2, ... (g = 2 or
 * 1.5; each vertex until it is CornerRingReach from the corner), pushed into the cube along the corner's
 * diagonal by a fifth of their distance to it. One stack per cycle, then both. */
std::vector<std::vector<Point>> CornerRings(const LoopState & loop, const PointPositions & at);
} // namespace dciso

#endif
