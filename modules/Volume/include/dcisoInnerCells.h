#ifndef dcisoInnerCells_h
#define dcisoInnerCells_h

#include "dcisoDelaunayCells.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>

namespace dciso
{
/** Raised when a surface triangle is not a Delaunay facet: the inner cells are then not defined
 * (a flood fill would leak through the triangle). The message names the count. */
class SurfaceNotConformingError : public std::runtime_error
{
public:
  SurfaceNotConformingError(std::size_t nonFacets, std::size_t triangles);
  std::size_t NonFacets() const { return m_NonFacets; }

private:
  std::size_t m_NonFacets;
};

/** \brief The Delaunay cells of a conforming surface, split into inner and outer ones.
 *
 * Section 4 of Attali & Lachaud: once every surface triangle is a facet, the cells reached from
 * the infinite cell without crossing a surface facet are outer, the others inner. The inner
 * cells partition the solid the surface bounds. ClassifyInnerCells keeps the inner cells only
 * (a neighbour that is not inner is Infinite); a caller may build one with outer cells too, which
 * `inner` tells apart. */
struct InnerCells
{
  DelaunayCells cells;
  /** 1 for an inner cell, by cell id (all of them, from ClassifyInnerCells). */
  LargeArray<std::uint8_t> inner;
  std::size_t numberOfInnerCells{ 0 };
  /** The finite outer cells, counted by the classification, which does not export them. */
  std::size_t numberOfOuterCells{ 0 };
  /** Surface facets with one inner and one outer cell (all of them, on a closed surface). */
  std::size_t separatingFacets{ 0 };
  std::size_t surfaceTriangles{ 0 };

  bool IsInner(std::uint32_t cell) const { return cell != DelaunayCells::Infinite && inner[cell] != 0; }
};

/** Classifies the cells of `delaunay` (the triangulation of the surface's points, point i being
 * vertex i) against the surface `triangles` (three point ids each), on the triangulation itself,
 * and exports the inner ones (ExportInnerCells). The cells' geometry is left to
 * ComputeCellGeometry (it needs no triangulation). Throws SurfaceNotConformingError if some
 * triangle is not a facet, std::invalid_argument if a triangle repeats a vertex or the surface
 * does not separate (a facet with the same side on both sides). */
std::shared_ptr<InnerCells> ClassifyInnerCells(const DelaunayTriangulation & delaunay,
                                               const std::uint32_t * triangles,
                                               std::size_t numberOfTriangles);
/** Drops the outer cells if there are any, and puts the inner ones in an order that depends on
 * their vertex ids alone (CGAL's order changes from run to run, and the skeleton follows it): each cell turned, by
 * an even permutation, to its smallest vertex id first and the smallest of the others next, the
 * cells sorted by their corners. A neighbour that was an outer cell becomes Infinite (not inner,
 * as before). The skeleton needs no other cell. Call it before ComputeCellGeometry, which then computes the geometry of
 * the inner cells only. */
void KeepOnlyInnerCells(InnerCells & cells);

/** What follows the classification, once the triangulation is let go: KeepOnlyInnerCells, then
 * ComputeCellGeometry over `points` (x, y, z per vertex id). */
void CompleteInnerCells(InnerCells & cells, const double * points);

/** The whole classification of a conforming surface given as flat arrays (`triangles`: three point
 * ids each; `points`: x, y, z per point id, the triangulation's vertex i being point i), for
 * itk::InnerDelaunayTetrahedraFilter and for callers that hold no ITK mesh: ClassifyInnerCells,
 * then the triangulation is let go (freed here if this was its last owner: hand it over with
 * std::move), then CompleteInnerCells. Throws as ClassifyInnerCells. */
std::shared_ptr<InnerCells> ComputeInnerTetrahedra(std::shared_ptr<const DelaunayTriangulation> delaunay,
                                                   const std::uint32_t * triangles,
                                                   std::size_t numberOfTriangles,
                                                   const double * points);

/** The sum of the inner cells' signed volumes, over `points` (x, y, z per vertex id). */
double InnerCellsVolume(const InnerCells & inner, const double * points);
} // namespace dciso

#endif
