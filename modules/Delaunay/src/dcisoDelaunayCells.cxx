#include "dcisoDelaunayCells.h"

#include "dcisoDelaunayTriangulationImpl.h"
#include "dcisoResourceChecks.h"

#include <CGAL/Cartesian_converter.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <limits>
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
  // Per cell: 4 + 4 ids (the geometry comes later, for some cells).
  CheckAllocationFits(n * 8 * sizeof(std::uint32_t), "the cells of the Delaunay triangulation");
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
  return cells;
}

namespace
{
/** How far apart (relative to the squared radius) the squared distances from a circumcentre
 * computed in double to its cell's four vertices may be before it is computed again exactly. A
 * nearly flat cell (determinant 1e-16 of its edge lengths cubed: four C-vertices of one lattice
 * plane, as grey data give) puts the double construction several radii off; an accurate centre
 * rounded to doubles agrees to about 1e-15. */
constexpr double CircumcentreTolerance = 1e-10;

/** The circumcentre of the tetrahedron, accurate to the last bits: CGAL's double construction,
 * checked, and the exact one where the check fails. */
std::array<double, 3> Circumcentre(const DelaunayKernel::Point_3 & p0,
                                   const DelaunayKernel::Point_3 & p1,
                                   const DelaunayKernel::Point_3 & p2,
                                   const DelaunayKernel::Point_3 & p3)
{
  const auto c = CGAL::circumcenter(p0, p1, p2, p3);
  const double r0 = CGAL::squared_distance(c, p0);
  double spread = 0;
  for (const auto * p : { &p1, &p2, &p3 })
  {
    spread = std::max(spread, std::abs(CGAL::squared_distance(c, *p) - r0));
  }
  if (std::isfinite(r0) && spread <= CircumcentreTolerance * r0)
  {
    return { c.x(), c.y(), c.z() };
  }
  using Exact = CGAL::Exact_predicates_exact_constructions_kernel;
  const CGAL::Cartesian_converter<DelaunayKernel, Exact> toExact;
  const auto e = CGAL::circumcenter(toExact(p0), toExact(p1), toExact(p2), toExact(p3));
  return { CGAL::to_double(e.x()), CGAL::to_double(e.y()), CGAL::to_double(e.z()) };
}
} // namespace

void ComputeCellGeometry(DelaunayCells & cells, const double * points, const std::uint8_t * selected)
{
  using Point = DelaunayKernel::Point_3;
  const DelaunayKernel kernel;
  const auto sideOfSphere = kernel.side_of_oriented_sphere_3_object();
  const auto at = [&](std::uint32_t id) { return Point(points[3 * id], points[3 * id + 1], points[3 * id + 2]); };
  const std::size_t n = cells.NumberOfCells();
  CheckAllocationFits(n * (3 * sizeof(double) + 1), "the circumcentres of the Delaunay cells");
  cells.circumcentres.assign(3 * n, std::numeric_limits<double>::quiet_NaN());
  cells.cospherical.assign(n, 0);
  for (std::size_t i = 0; i < n; ++i)
  {
    if (!selected[i])
    {
      continue;
    }
    const std::uint32_t * v = &cells.vertices[4 * i];
    const Point p0 = at(v[0]), p1 = at(v[1]), p2 = at(v[2]), p3 = at(v[3]);
    for (int k = 0; k < 4; ++k)
    {
      // Each pair of selected cells is tested once, from its smaller id, and both get the bit.
      const std::uint32_t m = cells.neighbours[4 * i + k];
      if (m == DelaunayCells::Infinite || m < i || !selected[m])
      {
        continue;
      }
      int back = 0;
      while (cells.neighbours[4 * m + back] != i)
      {
        ++back;
      }
      if (sideOfSphere(p0, p1, p2, p3, at(cells.vertices[4 * m + back])) == CGAL::ON_ORIENTED_BOUNDARY)
      {
        cells.cospherical[i] |= std::uint8_t(1u << k);
        cells.cospherical[m] |= std::uint8_t(1u << back);
      }
    }
    const std::array<double, 3> centre = Circumcentre(p0, p1, p2, p3);
    cells.circumcentres[3 * i] = centre[0];
    cells.circumcentres[3 * i + 1] = centre[1];
    cells.circumcentres[3 * i + 2] = centre[2];
  }
}
} // namespace dciso
