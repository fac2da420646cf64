#include "dcisoDelaunayTriangulationImpl.h"

#include "dcisoResourceChecks.h"

#include <tbb/global_control.h>

#include <algorithm>
#include <iterator>
#include <array>
#include <stdexcept>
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
                                                                    unsigned threads)
{
  // About 6.7 cells per vertex and 0.5 kB per point (CGAL's figures); count 1 kB to be safe.
  CheckAllocationFits(std::uint64_t(numberOfPoints) * 1024, "the Delaunay triangulation of the surface vertices");
  std::shared_ptr<DelaunayTriangulation> result(new DelaunayTriangulation());
  std::vector<std::pair<DelaunayKernel::Point_3, std::uint32_t>> input;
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
  // Every finite facet under its smallest vertex id (a counting sort: two passes over the facets),
  // each bucket sorted.
  auto sortedIds = [](const CgalDelaunay::Facet & f)
  {
    std::array<std::uint32_t, 3> ids;
    int k = 0;
    for (int i = 0; i < 4; ++i)
    {
      if (i != f.second)
      {
        ids[k++] = f.first->vertex(i)->info();
      }
    }
    std::sort(ids.begin(), ids.end());
    return ids;
  };
  impl.facetOffsets.assign(numberOfPoints + 1, 0);
  for (auto f = impl.triangulation.finite_facets_begin(); f != impl.triangulation.finite_facets_end(); ++f)
  {
    ++impl.facetOffsets[sortedIds(*f)[0] + 1];
  }
  for (std::size_t v = 0; v < numberOfPoints; ++v)
  {
    impl.facetOffsets[v + 1] += impl.facetOffsets[v];
  }
  impl.facetEntries.resize(impl.facetOffsets.back());
  std::vector<std::uint64_t> next(impl.facetOffsets.begin(), impl.facetOffsets.end() - 1);
  for (auto f = impl.triangulation.finite_facets_begin(); f != impl.triangulation.finite_facets_end(); ++f)
  {
    const auto ids = sortedIds(*f);
    impl.facetEntries[next[ids[0]]++] = { ids[1], ids[2] };
  }
  for (std::size_t v = 0; v < numberOfPoints; ++v)
  {
    std::sort(impl.facetEntries.begin() + std::ptrdiff_t(impl.facetOffsets[v]),
              impl.facetEntries.begin() + std::ptrdiff_t(impl.facetOffsets[v + 1]));
  }
  impl.facetIndexValid = true;
  return result;
}

std::uint32_t DelaunayTriangulation::Insert(double x, double y, double z)
{
  Impl & impl = *m_Impl;
  const std::size_t before = impl.triangulation.number_of_vertices();
  const auto id = static_cast<std::uint32_t>(impl.vertex.size());
  const auto v = impl.triangulation.insert(DelaunayKernel::Point_3(x, y, z));
  if (impl.triangulation.number_of_vertices() == before)
  {
    throw std::invalid_argument("a Steiner point coincides with a surface vertex");
  }
  v->info() = id;
  impl.vertex.push_back(v);
  impl.facetIndexValid = false;
  impl.facetOffsets = {};
  impl.facetEntries = {};
  return id;
}

void DelaunayTriangulation::RemoveLast()
{
  Impl & impl = *m_Impl;
  impl.triangulation.remove(impl.vertex.back());
  impl.vertex.pop_back();
  impl.facetIndexValid = false;
}

void DelaunayTriangulation::Remove(std::uint32_t id)
{
  Impl & impl = *m_Impl;
  if (id >= impl.vertex.size() || impl.vertex[id] == CgalDelaunay::Vertex_handle())
  {
    throw std::invalid_argument("no such vertex in the Delaunay triangulation");
  }
  impl.triangulation.remove(impl.vertex[id]);
  impl.vertex[id] = CgalDelaunay::Vertex_handle();
  impl.facetIndexValid = false;
}

void DelaunayTriangulation::Renumber(const std::vector<std::uint32_t> & newId)
{
  Impl & impl = *m_Impl;
  std::vector<CgalDelaunay::Vertex_handle> vertex(impl.triangulation.number_of_vertices());
  for (std::size_t old = 0; old < impl.vertex.size(); ++old)
  {
    if (impl.vertex[old] != CgalDelaunay::Vertex_handle())
    {
      if (newId[old] >= vertex.size())
      {
        throw std::logic_error("Renumber: ids out of range");
      }
      impl.vertex[old]->info() = newId[old];
      vertex[newId[old]] = impl.vertex[old];
    }
  }
  impl.vertex.swap(vertex);
  impl.facetIndexValid = false;
}

std::vector<std::uint32_t> DelaunayTriangulation::Neighbours(std::uint32_t id) const
{
  std::vector<CgalDelaunay::Vertex_handle> adjacent;
  m_Impl->triangulation.finite_adjacent_vertices(m_Impl->vertex[id], std::back_inserter(adjacent));
  std::vector<std::uint32_t> ids;
  ids.reserve(adjacent.size());
  for (const auto & v : adjacent)
  {
    ids.push_back(v->info());
  }
  return ids;
}

std::size_t DelaunayTriangulation::NumberOfVertices() const
{
  return m_Impl->triangulation.number_of_vertices();
}

std::size_t DelaunayTriangulation::NumberOfFiniteCells() const
{
  return m_Impl->triangulation.number_of_finite_cells();
}

bool DelaunayTriangulation::IsEdge(std::uint32_t a, std::uint32_t b) const
{
  CgalDelaunay::Cell_handle cell;
  int i, j;
  return m_Impl->triangulation.is_edge(m_Impl->vertex[a], m_Impl->vertex[b], cell, i, j);
}

bool DelaunayTriangulation::IsFacet(std::uint32_t a, std::uint32_t b, std::uint32_t c) const
{
  if (m_Impl->facetIndexValid)
  {
    std::array<std::uint32_t, 3> ids{ a, b, c };
    std::sort(ids.begin(), ids.end());
    const auto & entries = m_Impl->facetEntries;
    const auto first = entries.begin() + std::ptrdiff_t(m_Impl->facetOffsets[ids[0]]);
    const auto last = entries.begin() + std::ptrdiff_t(m_Impl->facetOffsets[ids[0] + 1]);
    return std::binary_search(first, last, std::array<std::uint32_t, 2>{ ids[1], ids[2] });
  }
  CgalDelaunay::Cell_handle cell;
  int i, j, k;
  return m_Impl->triangulation.is_facet(m_Impl->vertex[a], m_Impl->vertex[b], m_Impl->vertex[c], cell, i, j, k);
}

DelaunayConformity MeasureDelaunayConformity(const DelaunayTriangulation & delaunay,
                                             const std::vector<std::uint32_t> & triangles)
{
  return MeasureDelaunayConformity(delaunay, triangles.data(), triangles.size() / 3);
}

DelaunayConformity MeasureDelaunayConformity(const DelaunayTriangulation & delaunay,
                                             const std::uint32_t * triangles,
                                             std::size_t numberOfTriangles)
{
  DelaunayConformity c;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(3 * numberOfTriangles);
  for (std::size_t t = 0; t < 3 * numberOfTriangles; t += 3)
  {
    ++c.triangles;
    c.facets += delaunay.IsFacet(triangles[t], triangles[t + 1], triangles[t + 2]);
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = triangles[t + k], b = triangles[t + (k + 1) % 3];
      edges.emplace_back(std::min(a, b), std::max(a, b));
    }
  }
  std::sort(edges.begin(), edges.end());
  edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
  c.edges = edges.size();
  for (const auto & [a, b] : edges)
  {
    c.delaunayEdges += delaunay.IsEdge(a, b);
  }
  return c;
}

std::size_t CountDelaunayFacets(const DelaunayTriangulation & delaunay,
                                const std::uint32_t * triangles,
                                std::size_t numberOfTriangles)
{
  std::size_t facets = 0;
  for (std::size_t t = 0; t < 3 * numberOfTriangles; t += 3)
  {
    facets += delaunay.IsFacet(triangles[t], triangles[t + 1], triangles[t + 2]);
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
