#ifndef dcisoDelaunayTriangulationImpl_h
#define dcisoDelaunayTriangulationImpl_h

// The CGAL side of DelaunayTriangulation: included by .cxx files only.

#include "dcisoDelaunayTriangulation.h"
#include "dcisoLargeArrayAllocator.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_cell_base_with_info_3.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <iterator>
#include <cstdint>
#include <deque>
#include <vector>

namespace dciso
{
using DelaunayKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using DelaunayVertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, DelaunayKernel>;
// Cells carry an id (ExportCells numbers them), so that the stages after the surface can hold
// them in flat arrays.
using DelaunayCellBase =
  CGAL::Triangulation_cell_base_with_info_3<std::uint32_t,
                                            DelaunayKernel,
                                            CGAL::Delaunay_triangulation_cell_base_3<DelaunayKernel>>;
// Parallel_tag: the triangulation is built by TBB threads when a lock grid is given, and used
// sequentially otherwise (the Steiner refinement inserts one point at a time).
using DelaunayDataStructure =
  CGAL::Triangulation_data_structure_3<DelaunayVertexBase, DelaunayCellBase, CGAL::Parallel_tag>;
using CgalDelaunay = CGAL::Delaunay_triangulation_3<DelaunayKernel, DelaunayDataStructure>;

/** What an insertion replaced: the cells of its conflict zone, to be put back if the point is
 * removed again before anything else changes. */
struct InsertionUndo
{
  CgalDelaunay::Vertex_handle vertex;
  std::vector<std::array<CgalDelaunay::Vertex_handle, 4>> cells;
  std::vector<std::uint32_t> info;
  /** Per cell and facet, the cell of the list across it; -1: across the zone's boundary. */
  std::vector<std::array<int, 4>> across;
};

struct DelaunayTriangulation::Impl
{
  CgalDelaunay triangulation;
  LargeArray<CgalDelaunay::Vertex_handle> vertex; // by input point id
  /** Every finite facet that fits in `indexedExtent`, as its sorted vertex ids (a, b, c): the pairs (b, c) of the
   * facets whose smallest vertex is a are facetEntries[facetOffsets[a] .. facetOffsets[a + 1]), sorted. A binary search
   * there answers IsFacet faster than CGAL's walk over incident cells. */
  LargeArray<std::uint64_t> facetOffsets;
  LargeArray<std::array<std::uint32_t, 2>> facetEntries;
  bool facetIndexValid{ false };
  /** By indexed vertex: have its facets changed since the index was built? An insertion creates
   * and destroys facets among the new point's neighbours only (its conflict zone's vertices), a
   * removal among the removed vertex's neighbours only. So the index still answers for a triangle
   * of unchanged vertices; the others, and the vertices added later, go to CGAL. */
  LargeArray<char> changed;
  /** Counts the changes to the cells (insertions, removals) and to the ids: what was read from
   * them before is stale once it moves (EdgeRings). */
  std::uint64_t generation{ 0 };

  void MarkChangedAround(CgalDelaunay::Vertex_handle v)
  {
    std::vector<CgalDelaunay::Vertex_handle> around;
    triangulation.finite_adjacent_vertices(v, std::back_inserter(around));
    around.push_back(v);
    for (const auto & w : around)
    {
      if (w->info() < changed.size())
      {
        changed[w->info()] = 1;
      }
    }
  }

  bool IndexAnswers(std::uint32_t a, std::uint32_t b, std::uint32_t c) const
  {
    const std::size_t n = changed.size();
    return facetIndexValid && a < n && b < n && c < n && !changed[a] && !changed[b] && !changed[c];
  }
  /** The latest insertions, most recent last: RemoveLast puts their cells back. A Remove, or a
   * RemoveLast that CGAL does, empties it (Renumber changes no cell). */
  std::deque<InsertionUndo> undo;
  /** Only the facets that fit in a box of this size are indexed; IsFacet asks CGAL about others. */
  std::array<double, 3> indexedExtent{ HUGE_VAL, HUGE_VAL, HUGE_VAL };

  /** Where CGAL's point location starts for a point near vertex `near` (none if no such vertex):
   * a few steps instead of a walk across the triangulation. */
  CgalDelaunay::Cell_handle StartCell(std::uint32_t near) const
  {
    return near < vertex.size() && vertex[near] != CgalDelaunay::Vertex_handle() ? vertex[near]->cell()
                                                                                 : CgalDelaunay::Cell_handle();
  }

  inline bool FitsIndexedExtent(const DelaunayKernel::Point_3 & a,
                                const DelaunayKernel::Point_3 & b,
                                const DelaunayKernel::Point_3 & c) const
  {
    for (int axis = 0; axis < 3; ++axis)
    {
      const double low = std::min({ a[axis], b[axis], c[axis] }), high = std::max({ a[axis], b[axis], c[axis] });
      if (high - low > indexedExtent[axis])
      {
        return false;
      }
    }
    return true;
  }
};

/** Fills impl's facet index (facetOffsets, facetEntries) with the finite facets that fit in
 * impl.indexedExtent, under their smallest vertex id, each bucket sorted; on up to `threads` TBB
 * threads. Marks it valid and no vertex changed. */
void BuildFacetIndex(DelaunayTriangulation::Impl & impl, std::size_t numberOfPoints, unsigned threads);

/** A cell around vertex u that also holds v (and w, unless it is null); null if there is none.
 * Its own walk, safe on several threads at once. Needs a 3D triangulation. */
CgalDelaunay::Cell_handle CellAroundHolding(CgalDelaunay::Vertex_handle u,
                                            CgalDelaunay::Vertex_handle v,
                                            CgalDelaunay::Vertex_handle w);
} // namespace dciso

#endif
