#include "dcisoDelaunayCells.h"

#include "dcisoDelaunayTriangulationImpl.h"
#include "dcisoResourceChecks.h"

#include <iterator>
#include <limits>
#include <vector>
#include <stdexcept>

namespace dciso
{
DelaunayCells ExportCells(const DelaunayTriangulation & delaunay)
{
  const CgalDelaunay & t = delaunay.Implementation().triangulation;
  DelaunayCells cells;
  if (t.dimension() < 3)
  {
    return cells;
  }
  const std::size_t n = t.number_of_finite_cells();
  // Per cell: 4 + 4 ids, 3 doubles and a mask (the geometry comes later, for some cells).
  CheckAllocationFits(n * (8 * sizeof(std::uint32_t) + 3 * sizeof(double) + 1),
                      "the cells of the Delaunay triangulation");
  std::vector<CgalDelaunay::Cell_handle> infinite;
  t.incident_cells(t.infinite_vertex(), std::back_inserter(infinite));
  for (const auto c : infinite)
  {
    c->info() = DelaunayCells::Infinite;
  }
  std::uint32_t id = 0;
  for (const auto c : t.finite_cell_handles())
  {
    c->info() = id++;
  }
  cells.vertices.resize(4 * n);
  cells.neighbours.resize(4 * n);
  std::size_t i = 0;
  for (const auto c : t.finite_cell_handles())
  {
    for (int k = 0; k < 4; ++k)
    {
      cells.vertices[4 * i + k] = c->vertex(k)->info();
      cells.neighbours[4 * i + k] = c->neighbor(k)->info();
    }
    ++i;
  }
  cells.circumcentres.assign(3 * n, std::numeric_limits<double>::quiet_NaN());
  cells.cospherical.assign(n, 0);
  return cells;
}

void ComputeCellGeometry(const DelaunayTriangulation & delaunay, DelaunayCells & cells, const std::uint8_t * selected)
{
  const CgalDelaunay & t = delaunay.Implementation().triangulation;
  if (t.dimension() < 3)
  {
    return;
  }
  if (t.number_of_finite_cells() != cells.NumberOfCells())
  {
    throw std::invalid_argument("the cells are not the export of this triangulation");
  }
  const auto sideOfSphere = t.geom_traits().side_of_oriented_sphere_3_object();
  std::uint32_t i = 0;
  for (const auto c : t.finite_cell_handles())
  {
    if (!selected[i])
    {
      ++i;
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      // Each pair of selected cells is tested once, from its smaller id, and both get the bit.
      const std::uint32_t m = cells.neighbours[4 * i + k];
      if (m != DelaunayCells::Infinite && m > i && selected[m])
      {
        const auto neighbour = c->neighbor(k);
        const int back = neighbour->index(c);
        const bool same = sideOfSphere(c->vertex(0)->point(),
                                       c->vertex(1)->point(),
                                       c->vertex(2)->point(),
                                       c->vertex(3)->point(),
                                       neighbour->vertex(back)->point()) == CGAL::ON_ORIENTED_BOUNDARY;
        if (same)
        {
          cells.cospherical[i] |= std::uint8_t(1u << k);
          cells.cospherical[m] |= std::uint8_t(1u << back);
        }
      }
    }
    const auto centre = t.dual(c);
    cells.circumcentres[3 * i] = centre.x();
    cells.circumcentres[3 * i + 1] = centre.y();
    cells.circumcentres[3 * i + 2] = centre.z();
    ++i;
  }
}
} // namespace dciso
