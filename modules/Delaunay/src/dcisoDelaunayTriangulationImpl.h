#ifndef dcisoDelaunayTriangulationImpl_h
#define dcisoDelaunayTriangulationImpl_h

// The CGAL side of DelaunayTriangulation: included by .cxx files only.

#include "dcisoDelaunayTriangulation.h"

#include <CGAL/Delaunay_triangulation_3.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_vertex_base_with_info_3.h>

namespace dciso
{
using DelaunayKernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using DelaunayVertexBase = CGAL::Triangulation_vertex_base_with_info_3<std::uint32_t, DelaunayKernel>;
using DelaunayCellBase = CGAL::Delaunay_triangulation_cell_base_3<DelaunayKernel>;
// Parallel_tag: the triangulation is built by TBB threads when a lock grid is given, and used
// sequentially otherwise (the Steiner refinement inserts one point at a time).
using DelaunayDataStructure =
  CGAL::Triangulation_data_structure_3<DelaunayVertexBase, DelaunayCellBase, CGAL::Parallel_tag>;
using CgalDelaunay = CGAL::Delaunay_triangulation_3<DelaunayKernel, DelaunayDataStructure>;

struct DelaunayTriangulation::Impl
{
  CgalDelaunay triangulation;
  std::vector<CgalDelaunay::Vertex_handle> vertex; // by input point id
  /** Every finite facet as its sorted vertex ids (a, b, c) packed into (a << 32 | b, c), sorted:
   * a binary search answers IsFacet faster than CGAL's walk over incident cells. Valid until the
   * first Insert. */
  std::vector<std::pair<std::uint64_t, std::uint32_t>> facetIndex;
  bool facetIndexValid{ false };
};
} // namespace dciso

#endif
