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
#include <stdexcept>
#include <string>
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
/** The surface triangles by their smallest vertex: the pairs (b, c), b < c, of the triangles
 * whose smallest vertex is a are entries[offsets[a] .. offsets[a + 1]). */
struct TriangleIndex
{
  std::vector<std::uint64_t> offsets;
  std::vector<std::array<std::uint32_t, 2>> entries;
  std::vector<std::uint32_t> triangleOf;

  TriangleIndex(const std::uint32_t * triangles, std::size_t n, std::size_t vertices)
    : offsets(vertices + 1, 0)
  {
    for (std::size_t t = 0; t < n; ++t)
    {
      ++offsets[*std::min_element(triangles + 3 * t, triangles + 3 * t + 3) + 1];
    }
    for (std::size_t v = 0; v < vertices; ++v)
    {
      offsets[v + 1] += offsets[v];
    }
    entries.resize(n);
    triangleOf.resize(n);
    std::vector<std::uint64_t> next(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < n; ++t)
    {
      std::array<std::uint32_t, 3> s{ triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2] };
      std::sort(s.begin(), s.end());
      if (s[0] == s[1] || s[1] == s[2])
      {
        throw std::invalid_argument("surface triangle " + std::to_string(t) + " repeats a vertex");
      }
      entries[next[s[0]]] = { s[1], s[2] };
      triangleOf[next[s[0]]++] = static_cast<std::uint32_t>(t);
    }
  }

  /** The index of triangle (a, b, c) in the input, in any vertex order, or -1. */
  long long Find(std::uint32_t a, std::uint32_t b, std::uint32_t c) const
  {
    std::array<std::uint32_t, 3> s{ a, b, c };
    std::sort(s.begin(), s.end());
    if (s[0] + 1 >= offsets.size())
    {
      return -1;
    }
    for (std::uint64_t e = offsets[s[0]]; e < offsets[s[0] + 1]; ++e)
    {
      if (entries[e][0] == s[1] && entries[e][1] == s[2])
      {
        return triangleOf[e];
      }
    }
    return -1;
  }
};

/** Does the outward surface triangle `corners`, facet k of a cell with the vertex ids `cell`, have
 * the cell on its outer side? The cell's fourth vertex d is on the normal's side when
 * orientation(a, b, c, d) > 0; the cells are positively oriented, so that sign is the parity of
 * the permutation taking the cell's corners to (a, b, c, d): no geometry is needed. */
bool OnOuterSide(const std::array<std::uint32_t, 4> & cell, int k, const std::uint32_t * corners)
{
  std::array<int, 4> position{ 0, 0, 0, k };
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 4; ++j)
    {
      position[i] = cell[j] == corners[i] ? j : position[i];
    }
  }
  int inversions = 0;
  for (int i = 0; i < 4; ++i)
  {
    for (int j = i + 1; j < 4; ++j)
    {
      inversions += position[i] > position[j];
    }
  }
  return inversions % 2 == 0;
}

/** A cell's info() while ExportInnerCells classifies: bit k says that its facet k is a surface
 * facet, two bits from SideShift its side, the Spread bit that its side has been passed on to its
 * neighbours, and the InfiniteCell bit that it is one of the infinite cells. The flood reads a
 * neighbour's info() anyway: from that bit it need not load the neighbour's vertices as well (what
 * CGAL's is_infinite does), a second cache line of a cell that is a cache miss already. */
constexpr int SideShift = 4;
constexpr std::uint32_t Spread = 1u << 6;
constexpr std::uint32_t InfiniteCell = 1u << 7;
enum : std::uint32_t
{
  Unknown = 0,
  Inner = 1,
  Outer = 2
};

using CellHandle = CgalDelaunay::Cell_handle;

/** The classification's labels and flood fill, on the triangulation's own cells. */
class CellSides
{
public:
  CellSides(const CgalDelaunay & t, SurfaceSides & counts)
    : m_Triangulation(t)
    , m_Counts(counts)
  {
  }

  static std::uint32_t Side(CellHandle c) { return c->info() >> SideShift & 3u; }
  static bool IsSurfaceFacet(CellHandle c, int k) { return (c->info() >> k & 1u) != 0; }

  /** Seeds from both sides of every surface facet: a flood from the infinite cell alone would call
   * the cavities (outer cells enclosed by the solid) inner. Returns the triangles that are not
   * facets. */
  std::size_t SeedFromSurfaceFacets(const TriangleIndex & index, const std::uint32_t * triangles, std::size_t n)
  {
    std::vector<std::uint8_t> sidesFound(n, 0);
    for (const CellHandle c : m_Triangulation.finite_cell_handles())
    {
      c->info() = 0; // this loop changes no other cell's info()
      const std::array<std::uint32_t, 4> v{
        c->vertex(0)->info(), c->vertex(1)->info(), c->vertex(2)->info(), c->vertex(3)->info()
      };
      for (int k = 0; k < 4; ++k)
      {
        const long long t = index.Find(v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4]);
        if (t < 0)
        {
          continue;
        }
        c->info() |= 1u << k;
        // A facet on the convex hull has its other side in the infinite cell, which is outer.
        const bool onHull = m_Triangulation.is_infinite(c->neighbor(k));
        sidesFound[t] += onHull ? 2 : 1;
        const bool outer = OnOuterSide(v, k, triangles + 3 * t);
        Assign(c, outer ? Outer : Inner);
        m_Counts.conflicts += onHull && outer ? 1 : 0;
      }
    }
    return std::size_t(std::count_if(sidesFound.begin(), sidesFound.end(), [](std::uint8_t s) { return s < 2; }));
  }

  /** The cells beyond a convex hull facet that is not a surface facet are outer; then each side
   * floods its region without crossing a surface facet. The flood starts from one labelled cell
   * at a time, so that its stack holds the cells reached through other cells only: pushing every
   * seed (the cells along the surface) would hold about one handle per surface triangle. */
  void Flood()
  {
    // The hull facets, from the infinite cells (one per hull facet), rather than from the four
    // neighbours of every finite cell (a cache miss each, for a few hull cells).
    std::vector<CellHandle> infinite;
    m_Triangulation.incident_cells(m_Triangulation.infinite_vertex(), std::back_inserter(infinite));
    for (const CellHandle outside : infinite)
    {
      outside->info() = InfiniteCell;
    }
    for (const CellHandle outside : infinite)
    {
      const CellHandle c = outside->neighbor(outside->index(m_Triangulation.infinite_vertex()));
      if (!IsSurfaceFacet(c, c->index(outside)))
      {
        Assign(c, Outer);
      }
    }
    FreeStorage(infinite);
    for (const CellHandle seed : m_Triangulation.finite_cell_handles())
    {
      if (Side(seed) == Unknown || (seed->info() & Spread) != 0)
      {
        continue;
      }
      m_Stack.push_back(seed);
      while (!m_Stack.empty())
      {
        const CellHandle c = m_Stack.back();
        m_Stack.pop_back();
        SpreadSide(c);
      }
    }
    FreeStorage(m_Stack);
  }

  /** Counts the cells, and the surface facets between an inner and an outer cell. A cell no flood
   * reached (none can be: every region touches a surface facet or the hull) counts as outer. */
  void Count()
  {
    std::size_t betweenFiniteCells = 0; // seen from both sides
    for (const CellHandle c : m_Triangulation.finite_cell_handles())
    {
      const bool inner = Side(c) == Inner;
      ++(inner ? m_Counts.innerCells : m_Counts.outerCells);
      for (int k = 0; k < 4; ++k)
      {
        if (IsSurfaceFacet(c, k))
        {
          const CellHandle m = c->neighbor(k);
          const bool hull = m_Triangulation.is_infinite(m);
          const bool separates = inner != (!hull && Side(m) == Inner);
          (hull ? m_Counts.separatingFacets : betweenFiniteCells) += separates ? 1 : 0;
        }
      }
    }
    m_Counts.separatingFacets += betweenFiniteCells / 2;
  }

private:
  /** Gives an unlabelled cell its side (and a labelled one a conflict if the sides differ). The
   * cells labelled after the seeds go on the stack, to spread their side in turn. */
  bool Assign(CellHandle c, std::uint32_t side)
  {
    const std::uint32_t now = Side(c);
    if (now == Unknown)
    {
      c->info() |= side << SideShift;
      return true;
    }
    m_Counts.conflicts += now != side ? 1 : 0;
    return false;
  }

  /** Passes the side of `c` on across its facets that are not surface facets, once per cell. */
  void SpreadSide(CellHandle c)
  {
    c->info() |= Spread;
    for (int k = 0; k < 4; ++k)
    {
      if (IsSurfaceFacet(c, k))
      {
        continue;
      }
      const CellHandle m = c->neighbor(k);
      if ((m->info() & InfiniteCell) != 0)
      {
        m_Counts.conflicts += Side(c) == Inner ? 1 : 0;
      }
      else if (Assign(m, Side(c)))
      {
        m_Stack.push_back(m);
      }
    }
  }

  const CgalDelaunay & m_Triangulation;
  SurfaceSides & m_Counts;
  std::vector<CellHandle> m_Stack;
};
} // namespace

DelaunayCells ExportInnerCells(const DelaunayTriangulation & delaunay,
                               const std::uint32_t * triangles,
                               std::size_t numberOfTriangles,
                               SurfaceSides & sides)
{
  sides = {};
  DelaunayCells cells;
  const TriangleIndex index(triangles, numberOfTriangles, delaunay.NumberOfVertices());
  const CgalDelaunay & t = delaunay.Implementation().triangulation;
  if (t.dimension() < 3)
  {
    sides.nonFacets = numberOfTriangles;
    return cells;
  }
  CellSides classification(t, sides);
  sides.nonFacets = classification.SeedFromSurfaceFacets(index, triangles, numberOfTriangles);
  if (sides.nonFacets > 0)
  {
    return cells;
  }
  classification.Flood();
  if (sides.conflicts > 0)
  {
    return cells;
  }
  classification.Count();
  // The inner cells numbered in CGAL's order, the others (the infinite ones too) Infinite; then
  // exported.
  CheckAllocationFits(sides.innerCells * 8 * sizeof(std::uint32_t), "the inner cells of the Delaunay triangulation");
  std::uint32_t id = 0;
  for (const CellHandle c : t.finite_cell_handles())
  {
    c->info() = CellSides::Side(c) == Inner ? id++ : DelaunayCells::Infinite;
  }
  std::vector<CellHandle> infinite;
  t.incident_cells(t.infinite_vertex(), std::back_inserter(infinite));
  for (const CellHandle c : infinite)
  {
    c->info() = DelaunayCells::Infinite;
  }
  FreeStorage(infinite);
  cells.vertices.resize(4 * std::size_t(id));
  cells.neighbours.resize(4 * std::size_t(id));
  std::size_t i = 0;
  for (const CellHandle c : t.finite_cell_handles())
  {
    if (c->info() == DelaunayCells::Infinite)
    {
      continue;
    }
    for (int k = 0; k < 4; ++k)
    {
      const CellHandle m = c->neighbor(k);
      cells.vertices[4 * i + k] = c->vertex(k)->info();
      cells.neighbours[4 * i + k] = m->info();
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
