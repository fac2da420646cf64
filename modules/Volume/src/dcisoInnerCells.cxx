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
  r.cells = ExportCells(delaunay);
  r.surfaceTriangles = numberOfTriangles;
  const std::size_t n = r.cells.NumberOfCells();
  const TriangleIndex index(triangles, numberOfTriangles, delaunay.NumberOfVertices());
  // Which facets are surface triangles, and how many sides of each triangle were found. The
  // surface is oriented outward, so each of its facets says which of its two cells is inner: the
  // cell whose fourth vertex d lies against the triangle's normal, orientation(a, b, c, d) < 0.
  // The cells are positively oriented, so that sign is the parity of the permutation taking the
  // cell's corners to (a, b, c, d): no geometry is needed. Seeding from both sides of every facet
  // finds the cavities too (outer cells enclosed by the solid), which a flood from the infinite
  // cell alone would call inner.
  LargeArray<std::uint8_t> surfaceFacet(4 * n, 0); // by cell and facet k: 4c + k
  std::vector<std::uint8_t> sides(numberOfTriangles, 0);
  enum : std::uint8_t
  {
    Unknown = 0,
    Inner = 1,
    Outer = 2
  };
  std::vector<std::uint8_t> label(n, Unknown);
  std::size_t conflicts = 0;
  std::vector<std::uint32_t> stack;
  auto assign = [&](std::uint32_t cell, std::uint8_t side)
  {
    if (label[cell] == Unknown)
    {
      label[cell] = side;
      stack.push_back(cell);
    }
    else if (label[cell] != side)
    {
      ++conflicts;
    }
  };
  const auto & v = r.cells.vertices;
  for (std::uint32_t c = 0; c < n; ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t a = v[4 * c + (k + 1) % 4], b = v[4 * c + (k + 2) % 4], d = v[4 * c + (k + 3) % 4];
      const long long t = index.Find(a, b, d);
      if (t < 0)
      {
        continue;
      }
      surfaceFacet[4 * c + k] = 1;
      const bool onHull = r.cells.neighbours[4 * c + k] == DelaunayCells::Infinite;
      // A facet on the convex hull has its other side in the infinite cell.
      sides[t] += onHull ? 2 : 1;
      // The positions in the cell of the triangle's corners, then of the fourth vertex.
      std::array<int, 4> position{ 0, 0, 0, k };
      for (int i = 0; i < 3; ++i)
      {
        const std::uint32_t corner = triangles[3 * t + i];
        for (int j = 0; j < 4; ++j)
        {
          position[i] = v[4 * c + j] == corner ? j : position[i];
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
      const bool outerSide = inversions % 2 == 0; // orientation(a, b, c, d) > 0: d on the normal's side
      assign(c, outerSide ? Outer : Inner);
      conflicts += onHull && outerSide ? 1 : 0; // the infinite cell is outer: this cell cannot be too
    }
  }
  const std::size_t found = std::count_if(sides.begin(), sides.end(), [](std::uint8_t s) { return s >= 2; });
  if (found != numberOfTriangles)
  {
    throw SurfaceNotConformingError(numberOfTriangles - found, numberOfTriangles);
  }
  // The cells beyond a convex hull facet that is not a surface facet are outer.
  for (std::uint32_t c = 0; c < n; ++c)
  {
    for (int k = 0; k < 4; ++k)
    {
      if (r.cells.neighbours[4 * c + k] == DelaunayCells::Infinite && !surfaceFacet[4 * c + k])
      {
        assign(c, Outer);
      }
    }
  }
  // Each side floods its region without crossing a surface facet; a cell reached from both sides
  // means the surface does not bound a solid the way its orientation says.
  while (!stack.empty())
  {
    const std::uint32_t c = stack.back();
    stack.pop_back();
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t m = r.cells.neighbours[4 * c + k];
      if (!surfaceFacet[4 * c + k])
      {
        if (m != DelaunayCells::Infinite)
        {
          assign(m, label[c]);
        }
        else
        {
          conflicts += label[c] == Inner ? 1 : 0;
        }
      }
    }
  }
  if (conflicts > 0)
  {
    throw std::invalid_argument("the surface does not bound a solid as its orientation says (" +
                                std::to_string(conflicts) +
                                " cells are on the inner side of one facet and the outer side of another)");
  }
  r.inner.resize(n);
  for (std::uint32_t c = 0; c < n; ++c)
  {
    r.inner[c] = label[c] == Inner ? 1 : 0; // a region no facet and no hull facet reaches cannot exist
    r.numberOfOuterCells += 1 - r.inner[c];
  }
  // Every surface facet must separate an inner from an outer cell.
  for (std::size_t c = 0; c < n; ++c)
  {
    r.numberOfInnerCells += r.inner[c];
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t m = r.cells.neighbours[4 * c + k];
      if (surfaceFacet[4 * c + k] && (m == DelaunayCells::Infinite || c < m))
      {
        const bool other = m != DelaunayCells::Infinite && r.inner[m];
        r.separatingFacets += (r.inner[c] != 0) != other ? 1 : 0;
      }
    }
  }
  if (r.separatingFacets != numberOfTriangles)
  {
    throw std::invalid_argument(std::to_string(numberOfTriangles - r.separatingFacets) +
                                " surface facets have the same side (inner or outer) on both sides: the surface does "
                                "not bound a solid");
  }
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
} // namespace dciso
