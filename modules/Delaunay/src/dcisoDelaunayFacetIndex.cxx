// The index of the triangulation's finite facets (Impl::facetOffsets, Impl::facetEntries): one
// pass over the cells in blocks, each block's facets grouped by parts of the vertex range, then a
// counting sort per part.
#include "dcisoDelaunayTriangulationImpl.h"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <algorithm>
#include <array>
#include <iterator>
#include <vector>

namespace dciso
{
namespace
{
using CellIterator = CgalDelaunay::Triangulation_data_structure::Cell_iterator;
using Facet = std::array<std::uint32_t, 3>;

/** Cells per block of the pass over the cells: a unit of work for the threads (a block reports
 * about two facets per cell, into a buffer each thread reuses from block to block). */
constexpr std::size_t CellsPerBlock = std::size_t(1) << 16;
/** Vertices per part of the sort: a part's offsets stay in the cache while its facets are
 * counted and placed. */
constexpr std::size_t VerticesPerPart = std::size_t(1) << 15;

/** body(range) over [0, count): on up to `threads` TBB threads, or here for one. */
template<typename TBody>
void RunOnThreads(std::size_t count, unsigned threads, const TBody & body)
{
  if (threads > 1)
  {
    // No more threads than TBB may run here (asking for more makes it print a warning).
    tbb::task_arena arena(std::min(static_cast<int>(threads), tbb::this_task_arena::max_concurrency()));
    arena.execute([&] { tbb::parallel_for(tbb::blocked_range<std::size_t>(0, count), body); });
  }
  else
  {
    body(tbb::blocked_range<std::size_t>(0, count));
  }
}

/** The facets this cell reports, from handles alone, as a mask of its facet indices: finite
 * ones, whose other cell has a larger handle. About a fifth of the cells report none, and their
 * vertices (scattered in memory) are not read. */
unsigned ReportedFacets(CellIterator c, CgalDelaunay::Vertex_handle infinite)
{
  int infiniteIndex = -1;
  for (int k = 0; k < 4; ++k)
  {
    infiniteIndex = c->vertex(k) == infinite ? k : infiniteIndex;
  }
  unsigned mask = 0;
  for (int i = 0; i < 4; ++i)
  {
    if ((infiniteIndex < 0 || infiniteIndex == i) && !(c->neighbor(i) < CgalDelaunay::Cell_handle(c)))
    {
      mask |= 1u << i;
    }
  }
  return mask;
}

/** Appends to `out` the facets of cells [first, last) that the index keeps, as sorted ids. */
void CollectFacets(const DelaunayTriangulation::Impl & impl,
                   CellIterator first,
                   CellIterator last,
                   std::vector<Facet> & out)
{
  struct Corner
  {
    std::uint32_t id;
    int index; // in the cell
    const DelaunayKernel::Point_3 * point;
  };
  const auto infinite = impl.triangulation.infinite_vertex();
  for (auto c = first; c != last; ++c)
  {
    const unsigned mask = ReportedFacets(c, infinite);
    if (mask == 0)
    {
      continue;
    }
    // The corners the facets need (three for one facet), sorted by id: each facet's ids are then
    // the other corners, in order.
    int unused = -1;
    for (int k = 0; k < 4; ++k)
    {
      unused = mask == 1u << k ? k : unused;
    }
    std::array<Corner, 4> corners;
    int n = 0;
    for (int k = 0; k < 4; ++k)
    {
      if (k != unused)
      {
        const auto v = c->vertex(k);
        corners[n++] = { v->info(), k, &v->point() };
      }
    }
    std::sort(corners.begin(), corners.begin() + n, [](const Corner & x, const Corner & y) { return x.id < y.id; });
    for (int i = 0; i < 4; ++i)
    {
      if ((mask & (1u << i)) == 0)
      {
        continue;
      }
      std::array<const Corner *, 3> f;
      for (int k = 0, m = 0; k < n; ++k)
      {
        if (corners[k].index != i)
        {
          f[m++] = &corners[k];
        }
      }
      if (impl.FitsIndexedExtent(*f[0]->point, *f[1]->point, *f[2]->point))
      {
        out.push_back({ f[0]->id, f[1]->id, f[2]->id });
      }
    }
  }
}

/** The facets found per block of cells, grouped by part of the vertex range (of their smallest
 * id): those of block b in part p are kept[b][partStart[b][p] .. partStart[b][p + 1]). */
class BlockFacets
{
public:
  BlockFacets(const DelaunayTriangulation::Impl & impl, std::size_t numberOfPoints)
    : m_Parts((numberOfPoints + VerticesPerPart - 1) / VerticesPerPart)
  {
    const auto & tds = impl.triangulation.tds();
    m_Blocks.push_back(tds.cells_begin());
    std::size_t inBlock = 0;
    for (auto c = tds.cells_begin(); c != tds.cells_end(); ++c)
    {
      if (++inBlock == CellsPerBlock)
      {
        m_Blocks.push_back(std::next(c));
        inBlock = 0;
      }
    }
    m_Blocks.push_back(tds.cells_end());
    kept.resize(NumberOfBlocks());
    m_PartStart.assign(NumberOfBlocks() * (m_Parts + 1), 0);
  }

  std::size_t NumberOfBlocks() const { return m_Blocks.size() - 1; }
  std::size_t NumberOfParts() const { return m_Parts; }
  const std::uint32_t * PartStart(std::size_t b) const { return m_PartStart.data() + b * (m_Parts + 1); }

  /** Collects block b's facets (`found` is a buffer) and groups them by part. */
  void Collect(const DelaunayTriangulation::Impl & impl, std::size_t b, std::vector<Facet> & found)
  {
    found.clear();
    CollectFacets(impl, m_Blocks[b], m_Blocks[b + 1], found);
    std::uint32_t * start = m_PartStart.data() + b * (m_Parts + 1);
    for (const Facet & f : found)
    {
      ++start[f[0] / VerticesPerPart + 1];
    }
    for (std::size_t p = 0; p < m_Parts; ++p)
    {
      start[p + 1] += start[p];
    }
    std::vector<std::uint32_t> next(start, start + m_Parts);
    kept[b].resize(found.size());
    for (const Facet & f : found)
    {
      kept[b][next[f[0] / VerticesPerPart]++] = f;
    }
  }

  std::vector<std::vector<Facet>> kept;

private:
  std::size_t m_Parts;
  std::vector<CellIterator> m_Blocks;
  std::vector<std::uint32_t> m_PartStart; // by block, then part
};

/** Counting sort of part p's facets into impl's index, from entry `base` on; each vertex's
 * entries sorted. `next` is a buffer. */
void SortPart(DelaunayTriangulation::Impl & impl,
              const BlockFacets & facets,
              std::size_t numberOfPoints,
              std::size_t p,
              std::uint64_t base,
              std::vector<std::uint64_t> & next)
{
  const std::size_t low = p * VerticesPerPart, high = std::min(numberOfPoints, low + VerticesPerPart);
  std::uint64_t * offsets = impl.facetOffsets.data() + low;
  std::fill(offsets, offsets + (high - low), 0);
  for (std::size_t b = 0; b < facets.NumberOfBlocks(); ++b)
  {
    const std::uint32_t * start = facets.PartStart(b);
    for (std::uint32_t k = start[p]; k < start[p + 1]; ++k)
    {
      ++offsets[facets.kept[b][k][0] - low];
    }
  }
  next.resize(high - low);
  std::uint64_t sum = base;
  for (std::size_t v = 0; v < high - low; ++v)
  {
    next[v] = sum;
    sum += offsets[v];
    offsets[v] = next[v];
  }
  for (std::size_t b = 0; b < facets.NumberOfBlocks(); ++b)
  {
    const std::uint32_t * start = facets.PartStart(b);
    for (std::uint32_t k = start[p]; k < start[p + 1]; ++k)
    {
      const Facet & f = facets.kept[b][k];
      impl.facetEntries[next[f[0] - low]++] = { f[1], f[2] };
    }
  }
  for (std::size_t v = 0; v < high - low; ++v)
  {
    std::sort(impl.facetEntries.begin() + std::ptrdiff_t(offsets[v]),
              impl.facetEntries.begin() + std::ptrdiff_t(next[v]));
  }
}
} // namespace

void BuildFacetIndex(DelaunayTriangulation::Impl & impl, std::size_t numberOfPoints, unsigned threads)
{
  // One pass over the cells (the costly part: their vertices are scattered in memory), in blocks
  // run by the TBB threads. Each block leaves its facets grouped by parts of the vertex range;
  // then each part's counting sort runs on its own, with its offsets in cache.
  BlockFacets facets(impl, numberOfPoints);
  RunOnThreads(facets.NumberOfBlocks(),
               threads,
               [&](const tbb::blocked_range<std::size_t> & range)
               {
                 std::vector<Facet> found;
                 found.reserve(CellsPerBlock);
                 for (std::size_t b = range.begin(); b != range.end(); ++b)
                 {
                   facets.Collect(impl, b, found);
                 }
               });
  const std::size_t parts = facets.NumberOfParts();
  std::vector<std::uint64_t> partBase(parts + 1, 0);
  for (std::size_t p = 0; p < parts; ++p)
  {
    partBase[p + 1] = partBase[p];
    for (std::size_t b = 0; b < facets.NumberOfBlocks(); ++b)
    {
      partBase[p + 1] += facets.PartStart(b)[p + 1] - facets.PartStart(b)[p];
    }
  }
  impl.facetOffsets.resize(numberOfPoints + 1);
  impl.facetEntries.resize(partBase[parts]);
  RunOnThreads(parts,
               threads,
               [&](const tbb::blocked_range<std::size_t> & range)
               {
                 std::vector<std::uint64_t> next;
                 for (std::size_t p = range.begin(); p != range.end(); ++p)
                 {
                   SortPart(impl, facets, numberOfPoints, p, partBase[p], next);
                 }
               });
  impl.facetOffsets[numberOfPoints] = partBase[parts];
  impl.facetIndexValid = true;
  impl.changed.assign(numberOfPoints, 0);
}
} // namespace dciso
