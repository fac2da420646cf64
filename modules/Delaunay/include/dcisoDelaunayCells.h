#ifndef dcisoDelaunayCells_h
#define dcisoDelaunayCells_h

#include "dcisoLargeArrayAllocator.h"

#include <cstddef>
#include <cstdint>
#include <limits>

namespace dciso
{
class DelaunayTriangulation;

/** \brief The finite cells of a DelaunayTriangulation as flat arrays.
 *
 * The stages that work on the cells (the inner tetrahedra, the Voronoi skeleton) read these and
 * never see CGAL. Cell c has the vertex ids vertices[4c .. 4c+3] (ids of the triangulation, which
 * are the surface's point ids), positively oriented: det(p1 - p0, p2 - p0, p3 - p0) > 0. The
 * facet opposite corner k is shared with neighbours[4c + k], or with an infinite cell
 * (Infinite). */
struct DelaunayCells
{
  static constexpr std::uint32_t Infinite = std::numeric_limits<std::uint32_t>::max();

  LargeArray<std::uint32_t> vertices;
  LargeArray<std::uint32_t> neighbours;
  /** x, y, z of each cell's circumcentre (CGAL's construction, in double); NaN for the cells
   * ComputeCellGeometry was not asked about, empty before it runs. */
  LargeArray<double> circumcentres;
  /** Bit k: the finite cell across facet k has the same circumsphere (its fourth vertex lies on
   * this cell's sphere, decided with CGAL's exact predicate). Such cells have one Voronoi vertex.
   * Only set between two cells that ComputeCellGeometry was asked about. */
  LargeArray<std::uint8_t> cospherical;

  std::size_t NumberOfCells() const { return vertices.size() / 4; }
};

/** Exports the finite cells of `delaunay`: their vertices and neighbours (the geometry is left
 * empty, for ComputeCellGeometry). Not thread-safe with other
 * calls on the same triangulation (it numbers the cells). Throws std::length_error if it would
 * not fit in memory. */
DelaunayCells ExportCells(const DelaunayTriangulation & delaunay);

/** How the cells of a triangulation lie against a closed oriented surface made of its facets
 * (ExportInnerCells). */
struct SurfaceSides
{
  /** Surface triangles that are not facets (then nothing else is counted). */
  std::size_t nonFacets{ 0 };
  /** Cells on the inner side of one surface facet and the outer side of another (or of the
   * convex hull): the surface does not bound a solid the way its orientation says. */
  std::size_t conflicts{ 0 };
  /** Surface facets with one inner and one outer cell (all of them, on a closed surface). */
  std::size_t separatingFacets{ 0 };
  std::size_t innerCells{ 0 };
  /** Finite outer cells. */
  std::size_t outerCells{ 0 };
};

/** The finite cells on the inner side of the surface `triangles` (three vertex ids each, oriented
 * outward), classified on the triangulation itself: each surface facet says which of its two
 * cells is inner, and each side floods its region without crossing a surface facet. Only the
 * inner cells are exported (the stages after it need no other, and the outer ones are about half
 * of them), in CGAL's order; a neighbour that is not inner is Infinite. `sides` gets the counts;
 * with a non-facet or a conflict the cells are left empty. Throws std::invalid_argument if a
 * triangle repeats a vertex, std::length_error if it would not fit in memory. Not thread-safe
 * with other calls on the same triangulation (it labels the cells). */
DelaunayCells ExportInnerCells(const DelaunayTriangulation & delaunay,
                               const std::uint32_t * triangles,
                               std::size_t numberOfTriangles,
                               SurfaceSides & sides);

/** Fills `cells.circumcentres` and `cells.cospherical` for the cells c with selected[c] != 0 (the
 * inner cells: the Voronoi skeleton needs no other), from `points` (x, y, z per vertex id: the
 * triangulation's own doubles), with the predicates and constructions of the triangulation's
 * kernel. Needs no triangulation: it can be freed first. */
void ComputeCellGeometry(DelaunayCells & cells, const double * points, const std::uint8_t * selected);
} // namespace dciso

#endif
