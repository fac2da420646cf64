#ifndef dcisoCrossingTriangles_h
#define dcisoCrossingTriangles_h

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dciso
{
/** The pairs of triangles of a surface (three point ids each, over `points`: x, y, z per point)
 * that meet other than in the vertices they share: two triangles with no common vertex that
 * intersect, two with one common vertex that meet elsewhere too, two with a common edge that lie
 * in one plane on one side of it (they overlap). Only the pairs with a triangle in `suspects`
 * (triangle indices) are looked at, the others being known not to cross: two facets of one
 * Delaunay triangulation meet only in a common vertex, edge or nothing, so the triangles that are
 * not facets are the only suspects. Degenerate triangles (three collinear points) are skipped.
 * Exact predicates (CGAL's), boxes first. */
std::size_t CountCrossingTrianglePairs(const std::vector<double> & points,
                                       const std::vector<std::uint32_t> & triangles,
                                       const std::vector<std::uint32_t> & suspects);

/** The pair test of CountCrossingTrianglePairs for two triangles a and b (point ids into `points`:
 * x, y, z per point): do they meet other than in the vertices they share? False if either is
 * degenerate. */
bool TrianglesCross(const double * points,
                    const std::array<std::uint32_t, 3> & a,
                    const std::array<std::uint32_t, 3> & b);
} // namespace dciso

#endif
