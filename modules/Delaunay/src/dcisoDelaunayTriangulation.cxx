#include "dcisoDelaunayTriangulationImpl.h"

#include "dcisoResourceChecks.h"

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <iterator>
#include <array>
#include <stdexcept>
#include <string>
#include <utility>

namespace dciso
{
DelaunayTriangulation::DelaunayTriangulation()
  : m_Impl(std::make_unique<Impl>())
{
}

DelaunayTriangulation::~DelaunayTriangulation() = default;

std::shared_ptr<DelaunayTriangulation> DelaunayTriangulation::Build(const double * points,
                                                                    std::size_t numberOfPoints,
                                                                    bool facetIndex,
                                                                    unsigned threads,
                                                                    const double * indexedExtent)
{
  // About 6.7 cells per vertex and 0.5 kB per point (CGAL's figures); count 1 kB to be safe.
  CheckAllocationFits(std::uint64_t(numberOfPoints) * 1024, "the Delaunay triangulation of the surface vertices");
  std::shared_ptr<DelaunayTriangulation> result(new DelaunayTriangulation());
  LargeArray<std::pair<DelaunayKernel::Point_3, std::uint32_t>> input;
  input.reserve(numberOfPoints);
  for (std::size_t i = 0; i < numberOfPoints; ++i)
  {
    input.emplace_back(DelaunayKernel::Point_3(points[3 * i], points[3 * i + 1], points[3 * i + 2]),
                       static_cast<std::uint32_t>(i));
  }
  Impl & impl = *result->m_Impl;
  // Measured (benchmarks/README.md): on 2 cores the lock grid costs more than it gains below a few
  // hundred thousand points (147 k: 1.29 s parallel, 0.93 s sequential; 3.4 M: 18.5 s and 28.6 s).
  if (threads > 1 && numberOfPoints >= 500000)
  {
    CGAL::Bbox_3 box;
    for (const auto & p : input)
    {
      box += p.first.bbox();
    }
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
    CgalDelaunay::Lock_data_structure locks(box, 50);
    impl.triangulation.set_lock_data_structure(&locks);
    impl.triangulation.insert(input.begin(), input.end());
    impl.triangulation.set_lock_data_structure(nullptr);
  }
  else
  {
    impl.triangulation.insert(input.begin(), input.end());
  }
  impl.vertex.assign(numberOfPoints, CgalDelaunay::Vertex_handle());
  for (auto v : impl.triangulation.finite_vertex_handles())
  {
    impl.vertex[v->info()] = v;
  }
  if (impl.triangulation.number_of_vertices() != numberOfPoints)
  {
    throw std::invalid_argument("the Delaunay triangulation needs distinct points");
  }
  if (!facetIndex)
  {
    return result;
  }
  // The finite facets that fit in the box `indexedExtent` (all of them without one), under their
  // smallest vertex id, each bucket sorted. Each facet is taken from the cell with the smaller
  // handle.
  if (indexedExtent)
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      // The coordinates are scaled grid positions: allow for their rounding.
      impl.indexedExtent[axis] = indexedExtent[axis] * (1 + 1e-9);
    }
  }
  BuildFacetIndex(impl, numberOfPoints, threads);
  return result;
}

void DelaunayTriangulation::ReleaseFacetIndex()
{
  Impl & impl = *m_Impl;
  impl.facetIndexValid = false;
  FreeStorage(impl.facetOffsets);
  FreeStorage(impl.facetEntries);
  FreeStorage(impl.changed);
}

std::vector<std::uint32_t> DelaunayTriangulation::Neighbours(std::uint32_t id) const
{
  // CGAL's finite_adjacent_vertices marks the vertices it visits; its thread-safe variant keeps
  // them in a local set (the ids are sorted below, so the order it finds them in does not matter).
  const CgalDelaunay & t = m_Impl->triangulation;
  std::vector<CgalDelaunay::Vertex_handle> adjacent;
  t.tds().adjacent_vertices_threadsafe(m_Impl->vertex[id], std::back_inserter(adjacent));
  std::vector<std::uint32_t> ids;
  ids.reserve(adjacent.size());
  for (const auto & v : adjacent)
  {
    if (v != t.infinite_vertex())
    {
      ids.push_back(v->info());
    }
  }
  // In id order: CGAL's order follows its cells' memory, which a parallel build leaves to the
  // thread schedule, and the refinement must not depend on it.
  std::sort(ids.begin(), ids.end());
  return ids;
}

std::size_t DelaunayTriangulation::NumberOfVertices() const
{
  return m_Impl->triangulation.number_of_vertices();
}

std::array<double, 3> DelaunayTriangulation::VertexPoint(std::uint32_t id) const
{
  if (id >= m_Impl->vertex.size() || m_Impl->vertex[id] == CgalDelaunay::Vertex_handle())
  {
    throw std::out_of_range("no Delaunay vertex has id " + std::to_string(id));
  }
  const auto & p = m_Impl->vertex[id]->point();
  return { p.x(), p.y(), p.z() };
}

std::size_t DelaunayTriangulation::NumberOfFiniteCells() const
{
  return m_Impl->triangulation.number_of_finite_cells();
}

int DelaunayTriangulation::Dimension() const
{
  return m_Impl->triangulation.dimension();
}

bool DelaunayTriangulation::IsValid() const
{
  return m_Impl->triangulation.is_valid();
}

namespace
{
/** The cells met in a walk around a vertex, in the order met: a list, and an open-addressing set
 * of their addresses beside it. A linear search of the list was 60 % of the walk's time on a noisy
 * anisotropic bone. */
class CellWalk
{
public:
  explicit CellWalk(CgalDelaunay::Cell_handle start)
    : m_Slots(InitialSlots, nullptr)
  {
    Add(start);
  }
  std::size_t Size() const { return m_Cells.size(); }
  CgalDelaunay::Cell_handle operator[](std::size_t i) const { return m_Cells[i]; }
  /** Appends c unless it is in the list already. */
  void Add(CgalDelaunay::Cell_handle c)
  {
    const void * key = &*c;
    std::size_t slot = Hash(key);
    for (; m_Slots[slot] != nullptr; slot = (slot + 1) & (m_Slots.size() - 1))
    {
      if (m_Slots[slot] == key)
      {
        return;
      }
    }
    m_Slots[slot] = key;
    m_Cells.push_back(c);
    if (2 * m_Cells.size() > m_Slots.size())
    {
      Grow();
    }
  }

private:
  /** 128 slots: the 27 cells of a typical vertex fill a quarter of them. */
  static constexpr std::size_t InitialSlots = 128;
  std::size_t Hash(const void * key) const
  {
    // Cells are 100-odd bytes apart: the low bits carry little.
    const auto bits = reinterpret_cast<std::uintptr_t>(key) >> 4;
    return (bits * 0x9E3779B97F4A7C15ull >> 20) & (m_Slots.size() - 1);
  }
  void Grow()
  {
    m_Slots.assign(2 * m_Slots.size(), nullptr);
    for (const auto & c : m_Cells)
    {
      std::size_t slot = Hash(&*c);
      while (m_Slots[slot] != nullptr)
      {
        slot = (slot + 1) & (m_Slots.size() - 1);
      }
      m_Slots[slot] = &*c;
    }
  }
  std::vector<CgalDelaunay::Cell_handle> m_Cells;
  std::vector<const void *> m_Slots;
};

} // namespace

/** A cell around vertex u that also holds v (and w, unless it is null); null if there is none.
 * CGAL's is_edge and is_facet walk the cells around u by marking them, in the cells themselves:
 * two threads around one vertex clear each other's marks and miss cells (a facet then reads as
 * none). This walk keeps its visited cells to itself, so that queries may run on several threads.
 * Needs a 3D triangulation. */
CgalDelaunay::Cell_handle CellAroundHolding(CgalDelaunay::Vertex_handle u,
                                            CgalDelaunay::Vertex_handle v,
                                            CgalDelaunay::Vertex_handle w)
{
  CellWalk cells(u->cell());
  for (std::size_t head = 0; head < cells.Size(); ++head)
  {
    const CgalDelaunay::Cell_handle c = cells[head];
    if (c->has_vertex(v) && (w == CgalDelaunay::Vertex_handle() || c->has_vertex(w)))
    {
      return c;
    }
    for (int i = 0; i < 4; ++i)
    {
      if (c->vertex(i) != u)
      {
        cells.Add(c->neighbor(i));
      }
    }
  }
  return CgalDelaunay::Cell_handle();
}

namespace
{
/** Does a cell around vertex u also hold v (and w, unless it is null)? */
bool SomeCellAroundHolds(const CgalDelaunay & t,
                         CgalDelaunay::Vertex_handle u,
                         CgalDelaunay::Vertex_handle v,
                         CgalDelaunay::Vertex_handle w)
{
  if (u == v || u == w || v == w)
  {
    return false;
  }
  if (t.dimension() < 3)
  {
    // A flat or degenerate triangulation (a few points only): CGAL's walk, one thread at a time.
    CgalDelaunay::Cell_handle cell;
    int i, j, k;
    return w == CgalDelaunay::Vertex_handle() ? t.is_edge(u, v, cell, i, j) : t.is_facet(u, v, w, cell, i, j, k);
  }
  return CellAroundHolding(u, v, w) != CgalDelaunay::Cell_handle();
}
} // namespace

bool DelaunayTriangulation::IsEdge(std::uint32_t a, std::uint32_t b) const
{
  return SomeCellAroundHolds(
    m_Impl->triangulation, m_Impl->vertex[a], m_Impl->vertex[b], CgalDelaunay::Vertex_handle());
}

void DelaunayTriangulation::FacetsOnEdge(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t> & out) const
{
  out.clear();
  const CgalDelaunay & t = m_Impl->triangulation;
  const CgalDelaunay::Vertex_handle u = m_Impl->vertex[a], v = m_Impl->vertex[b];
  if (u == v)
  {
    return;
  }
  if (t.dimension() < 3)
  {
    // A flat or degenerate triangulation (a few points only): every vertex asked in turn.
    for (auto w = t.finite_vertices_begin(); w != t.finite_vertices_end(); ++w)
    {
      if (w->info() != a && w->info() != b && SomeCellAroundHolds(t, u, v, w))
      {
        out.push_back(w->info());
      }
    }
    return;
  }
  const CgalDelaunay::Cell_handle cell = CellAroundHolding(u, v, CgalDelaunay::Vertex_handle());
  if (cell == CgalDelaunay::Cell_handle())
  {
    return;
  }
  // The cells around the edge: each holds two facets through it, one per other vertex, and each
  // such vertex lies in two consecutive cells of the ring.
  const auto first = t.incident_cells(cell, cell->index(u), cell->index(v));
  auto c = first;
  do
  {
    for (int k = 0; k < 4; ++k)
    {
      const CgalDelaunay::Vertex_handle x = c->vertex(k);
      if (x != u && x != v && x != t.infinite_vertex() && std::find(out.begin(), out.end(), x->info()) == out.end())
      {
        out.push_back(x->info());
      }
    }
  } while (++c != first);
}

namespace
{
enum class IndexAnswer
{
  Facet,
  NotIndexed, // a small triangle that is no facet, or a large one
  Unknown     // the index does not answer for these vertices
};

IndexAnswer AskIndex(const DelaunayTriangulation::Impl & impl, std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
  if (!impl.IndexAnswers(a, b, c))
  {
    return IndexAnswer::Unknown;
  }
  std::array<std::uint32_t, 3> ids{ a, b, c };
  std::sort(ids.begin(), ids.end());
  const auto first = impl.facetEntries.begin() + std::ptrdiff_t(impl.facetOffsets[ids[0]]);
  const auto last = impl.facetEntries.begin() + std::ptrdiff_t(impl.facetOffsets[ids[0] + 1]);
  return std::binary_search(first, last, std::array<std::uint32_t, 2>{ ids[1], ids[2] }) ? IndexAnswer::Facet
                                                                                         : IndexAnswer::NotIndexed;
}

bool CgalIsFacet(const DelaunayTriangulation::Impl & impl, std::uint32_t a, std::uint32_t b, std::uint32_t c)
{
  return SomeCellAroundHolds(impl.triangulation, impl.vertex[a], impl.vertex[b], impl.vertex[c]);
}
} // namespace

bool DelaunayTriangulation::IsFacet(std::uint32_t a, std::uint32_t b, std::uint32_t c) const
{
  const Impl & impl = *m_Impl;
  switch (AskIndex(impl, a, b, c))
  {
    case IndexAnswer::Facet:
      return true;
    case IndexAnswer::NotIndexed:
      if (impl.FitsIndexedExtent(impl.vertex[a]->point(), impl.vertex[b]->point(), impl.vertex[c]->point()))
      {
        return false;
      }
      break;
    case IndexAnswer::Unknown:
      break;
  }
  return CgalIsFacet(impl, a, b, c);
}

bool DelaunayTriangulation::IsFacetInIndexedExtent(std::uint32_t a, std::uint32_t b, std::uint32_t c) const
{
  const IndexAnswer answer = AskIndex(*m_Impl, a, b, c);
  return answer == IndexAnswer::Unknown ? CgalIsFacet(*m_Impl, a, b, c) : answer == IndexAnswer::Facet;
}

DelaunayConformity MeasureDelaunayConformity(const DelaunayTriangulation & delaunay,
                                             const std::vector<std::uint32_t> & triangles,
                                             std::vector<std::uint32_t> * nonFacets)
{
  return MeasureDelaunayConformity(delaunay, triangles.data(), triangles.size() / 3, nonFacets);
}

DelaunayConformity MeasureDelaunayConformity(const DelaunayTriangulation & delaunay,
                                             const std::uint32_t * triangles,
                                             std::size_t numberOfTriangles,
                                             std::vector<std::uint32_t> * nonFacets)
{
  DelaunayConformity c;
  c.triangles = numberOfTriangles;
  // The facet questions in parallel (queries are thread-safe).
  std::vector<char> facet(numberOfTriangles, 0);
  tbb::parallel_for(tbb::blocked_range<std::size_t>(0, numberOfTriangles, 4096),
                    [&](const tbb::blocked_range<std::size_t> & range)
                    {
                      for (std::size_t t = range.begin(); t < range.end(); ++t)
                      {
                        facet[t] = delaunay.IsFacet(triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2]);
                      }
                    });
  c.facets = std::size_t(std::count(facet.begin(), facet.end(), char(1)));
  if (nonFacets != nullptr)
  {
    nonFacets->clear();
    for (std::size_t t = 0; t < numberOfTriangles; ++t)
    {
      if (!facet[t])
      {
        nonFacets->push_back(static_cast<std::uint32_t>(t));
      }
    }
  }
  // Each edge {a, b} (a < b) listed at a, with a flag: is it a side of a facet (then it is a
  // Delaunay edge, with no question to CGAL)? A counting sort by a, then small sorts.
  std::uint32_t numberOfVertices = 0;
  for (std::size_t i = 0; i < 3 * numberOfTriangles; ++i)
  {
    numberOfVertices = std::max(numberOfVertices, triangles[i] + 1);
  }
  std::vector<std::size_t> offsets(std::size_t(numberOfVertices) + 1, 0);
  for (std::size_t i = 0; i < 3 * numberOfTriangles; ++i)
  {
    ++offsets[std::size_t(std::min(triangles[i], triangles[i - i % 3 + (i + 1) % 3])) + 1];
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<std::array<std::uint32_t, 2>> edges(3 * numberOfTriangles); // (b, 0 if in a facet)
  {
    std::vector<std::size_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t i = 0; i < 3 * numberOfTriangles; ++i)
    {
      const std::uint32_t a = triangles[i], b = triangles[i - i % 3 + (i + 1) % 3];
      edges[fill[std::min(a, b)]++] = { std::max(a, b), facet[i / 3] ? 0u : 1u };
    }
  }
  for (std::uint32_t a = 0; a < numberOfVertices; ++a)
  {
    const auto begin = edges.begin() + std::ptrdiff_t(offsets[a]), end = edges.begin() + std::ptrdiff_t(offsets[a + 1]);
    // Flag 0 sorts first: the first copy of an edge says whether any of its triangles is a facet.
    std::sort(begin, end);
    for (auto it = begin; it != end; ++it)
    {
      if (it != begin && (*it)[0] == (*(it - 1))[0])
      {
        continue;
      }
      ++c.edges;
      c.delaunayEdges += ((*it)[1] == 0 || delaunay.IsEdge(a, (*it)[0])) ? 1 : 0;
    }
  }
  return c;
}

std::size_t CountDelaunayFacets(const DelaunayTriangulation & delaunay,
                                const std::uint32_t * triangles,
                                std::size_t numberOfTriangles,
                                bool inIndexedExtent)
{
  std::size_t facets = 0;
  for (std::size_t t = 0; t < 3 * numberOfTriangles; t += 3)
  {
    facets += inIndexedExtent ? delaunay.IsFacetInIndexedExtent(triangles[t], triangles[t + 1], triangles[t + 2])
                              : delaunay.IsFacet(triangles[t], triangles[t + 1], triangles[t + 2]);
  }
  return facets;
}

DelaunayConformity MeasureDelaunayConformity(const std::vector<double> & points,
                                             const std::vector<std::uint32_t> & triangles)
{
  const auto delaunay = DelaunayTriangulation::Build(points.data(), points.size() / 3, true);
  return MeasureDelaunayConformity(*delaunay, triangles);
}

} // namespace dciso
