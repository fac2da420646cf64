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

/** Fills `cells.circumcentres` and `cells.cospherical` for the cells c with selected[c] != 0 (the
 * inner cells: the Voronoi skeleton needs no other), from `points` (x, y, z per vertex id: the
 * triangulation's own doubles), with the predicates and constructions of the triangulation's
 * kernel. Needs no triangulation: it can be freed first. */
void ComputeCellGeometry(DelaunayCells & cells, const double * points, const std::uint8_t * selected);
} // namespace dciso

#endif
