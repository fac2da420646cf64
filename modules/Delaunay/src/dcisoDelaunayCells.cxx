#include "dcisoDelaunayCells.h"

#include "dcisoDelaunayTriangulationImpl.h"
#include "dcisoResourceChecks.h"

#include <vector>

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
  // Per cell: 4 + 4 ids, 3 doubles, a mask; and a handle while exporting.
  CheckAllocationFits(n * (8 * sizeof(std::uint32_t) + 3 * sizeof(double) + 1 + sizeof(void *)),
                      "the cells of the Delaunay triangulation");
  std::vector<CgalDelaunay::Cell_handle> handles;
  handles.reserve(n);
  for (auto c = t.all_cells_begin(); c != t.all_cells_end(); ++c)
  {
    c->info() = DelaunayCells::Infinite;
  }
  for (const auto c : t.finite_cell_handles())
  {
    c->info() = static_cast<std::uint32_t>(handles.size());
    handles.push_back(c);
  }
  cells.vertices.resize(4 * n);
  cells.neighbours.resize(4 * n);
  cells.circumcentres.resize(3 * n);
  cells.cospherical.assign(n, 0);
  const auto sideOfSphere = t.geom_traits().side_of_oriented_sphere_3_object();
  for (std::size_t i = 0; i < n; ++i)
  {
    const auto c = handles[i];
    for (int k = 0; k < 4; ++k)
    {
      cells.vertices[4 * i + k] = c->vertex(k)->info();
      const auto neighbour = c->neighbor(k);
      const std::uint32_t m = neighbour->info();
      cells.neighbours[4 * i + k] = m;
      // Each pair of finite cells is tested once, from its smaller id, and both get the bit.
      if (m != DelaunayCells::Infinite && m > i)
      {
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
  }
  return cells;
}
} // namespace dciso
