#include "dcisoInnerCells.h"

#include "dcisoDelaunayTriangulation.h"

#include <algorithm>
#include <array>
#include <vector>

namespace dciso
{
namespace
{
std::string NotConformingMessage(std::size_t nonFacets, std::size_t triangles)
{
  return std::to_string(nonFacets) + " of the " + std::to_string(triangles) +
         " surface triangles are not Delaunay facets; the inner cells are not defined. Use the conforming "
         "triangulation (the default) and check its non_conforming_loops";
}
} // namespace

SurfaceNotConformingError::SurfaceNotConformingError(std::size_t nonFacets, std::size_t triangles)
  : std::runtime_error(NotConformingMessage(nonFacets, triangles))
  , m_NonFacets(nonFacets)
{
}

std::shared_ptr<InnerCells> ClassifyInnerCells(const DelaunayTriangulation & delaunay,
                                               const std::uint32_t * triangles,
                                               std::size_t numberOfTriangles)
{
  auto result = std::make_shared<InnerCells>();
  InnerCells & r = *result;
  SurfaceSides sides;
  r.cells = ExportInnerCells(delaunay, triangles, numberOfTriangles, sides);
  r.surfaceTriangles = numberOfTriangles;
  if (sides.nonFacets > 0)
  {
    throw SurfaceNotConformingError(sides.nonFacets, numberOfTriangles);
  }
  if (sides.conflicts > 0)
  {
    throw std::invalid_argument("the surface does not bound a solid as its orientation says (" +
                                std::to_string(sides.conflicts) +
                                " cells are on the inner side of one facet and the outer side of another)");
  }
  r.numberOfInnerCells = sides.innerCells;
  r.numberOfOuterCells = sides.outerCells;
  r.separatingFacets = sides.separatingFacets;
  if (r.separatingFacets != numberOfTriangles)
  {
    throw std::invalid_argument(std::to_string(numberOfTriangles - r.separatingFacets) +
                                " surface facets have the same side (inner or outer) on both sides: the surface does "
                                "not bound a solid");
  }
  r.inner.assign(r.cells.NumberOfCells(), 1);
  return result;
}

namespace
{
/** Turns the corners of cell c (and its neighbours with them) by an even permutation, so that the
 * orientation stays positive: the smallest vertex id first, then the smallest of the other three. */
void TurnToCanonicalCorners(DelaunayCells & cells, std::size_t c)
{
  std::uint32_t * v = &cells.vertices[4 * c];
  std::uint32_t * m = &cells.neighbours[4 * c];
  auto swapCorners = [&](int i, int j)
  {
    std::swap(v[i], v[j]);
    std::swap(m[i], m[j]);
  };
  const int first = int(std::min_element(v, v + 4) - v);
  if (first != 0)
  {
    // Two transpositions: the smallest to corner 0, and the two corners it did not touch swapped.
    swapCorners(0, first);
    const int a = first == 1 ? 2 : 1, b = first == 3 ? 2 : 3;
    swapCorners(a, b);
  }
  // A 3-cycle of corners 1, 2, 3 (even) brings the smallest of them to corner 1.
  while (v[1] > v[2] || v[1] > v[3])
  {
    swapCorners(1, 2);
    swapCorners(2, 3);
  }
}
} // namespace

void KeepOnlyInnerCells(InnerCells & r)
{
  const std::size_t n = r.cells.NumberOfCells();
  if (!r.cells.circumcentres.empty())
  {
    throw std::logic_error("KeepOnlyInnerCells runs before ComputeCellGeometry");
  }
  auto & v = r.cells.vertices;
  auto & m = r.cells.neighbours;
  // CGAL's order of the cells, and of the corners in each, changes from run to run (its cells sit
  // where its allocator puts them). The skeleton's vertices, their rounding (a circumcentre is
  // constructed from the cell's first corner) and the pruning's ties follow that order; so the
  // inner cells are put in an order of their vertex ids alone: by corners, lexicographically, each
  // cell turned to its canonical corners. A counting sort by the first corner, then a sort of each
  // bucket (a few cells).
  std::uint32_t vertices = 0;
  for (std::size_t c = 0; c < n; ++c)
  {
    if (r.inner[c])
    {
      TurnToCanonicalCorners(r.cells, c);
      vertices = std::max(vertices, v[4 * c] + 1);
    }
  }
  std::vector<std::uint64_t> start(std::size_t(vertices) + 1, 0);
  for (std::size_t c = 0; c < n; ++c)
  {
    if (r.inner[c])
    {
      ++start[v[4 * c] + 1]; // an outer cell's first corner may be beyond `vertices`
    }
  }
  for (std::size_t i = 0; i < vertices; ++i)
  {
    start[i + 1] += start[i];
  }
  const std::size_t kept = start[vertices];
  std::vector<std::uint32_t> order(kept);
  {
    std::vector<std::uint64_t> next(start.begin(), start.end() - 1);
    for (std::size_t c = 0; c < n; ++c)
    {
      if (r.inner[c])
      {
        order[next[v[4 * c]]++] = static_cast<std::uint32_t>(c);
      }
    }
  }
  for (std::size_t i = 0; i < vertices; ++i)
  {
    std::sort(order.begin() + std::ptrdiff_t(start[i]),
              order.begin() + std::ptrdiff_t(start[i + 1]),
              [&](std::uint32_t a, std::uint32_t b)
              { return std::lexicographical_compare(&v[4 * a + 1], &v[4 * a + 4], &v[4 * b + 1], &v[4 * b + 4]); });
  }
  FreeStorage(start);
  std::vector<std::uint32_t> newId(n, DelaunayCells::Infinite);
  for (std::size_t i = 0; i < kept; ++i)
  {
    newId[order[i]] = static_cast<std::uint32_t>(i);
  }
  DelaunayCells compact;
  compact.vertices.resize(4 * kept);
  compact.neighbours.resize(4 * kept);
  for (std::size_t i = 0; i < kept; ++i)
  {
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t across = m[4 * std::size_t(order[i]) + k];
      compact.vertices[4 * i + k] = v[4 * std::size_t(order[i]) + k];
      compact.neighbours[4 * i + k] = across == DelaunayCells::Infinite ? across : newId[across];
    }
  }
  r.cells = std::move(compact);
  r.inner.assign(kept, 1);
  r.inner.shrink_to_fit();
}

std::shared_ptr<InnerCells> ComputeInnerTetrahedra(std::shared_ptr<const DelaunayTriangulation> delaunay,
                                                   const std::uint32_t * triangles,
                                                   std::size_t numberOfTriangles,
                                                   const double * points)
{
  std::shared_ptr<InnerCells> inner = ClassifyInnerCells(*delaunay, triangles, numberOfTriangles);
  delaunay.reset(); // most of this stage's memory, if this was the last owner
  CompleteInnerCells(*inner, points);
  return inner;
}

void CompleteInnerCells(InnerCells & cells, const double * points)
{
  KeepOnlyInnerCells(cells);
  ComputeCellGeometry(cells.cells, points, cells.inner.data());
}

double InnerCellsVolume(const InnerCells & inner, const double * points)
{
  double volume = 0.0;
  for (std::size_t c = 0; c < inner.cells.NumberOfCells(); ++c)
  {
    if (!inner.inner[c])
    {
      continue;
    }
    const std::uint32_t * v = &inner.cells.vertices[4 * c];
    const double * p0 = points + 3 * std::size_t(v[0]);
    double e[3][3];
    for (int k = 0; k < 3; ++k)
    {
      for (int a = 0; a < 3; ++a)
      {
        e[k][a] = points[3 * std::size_t(v[k + 1]) + a] - p0[a];
      }
    }
    const double(&a)[3] = e[0], (&b)[3] = e[1], (&d)[3] = e[2];
    volume +=
      (a[0] * (b[1] * d[2] - b[2] * d[1]) - a[1] * (b[0] * d[2] - b[2] * d[0]) + a[2] * (b[0] * d[1] - b[1] * d[0])) /
      6.0;
  }
  return volume;
}
} // namespace dciso
