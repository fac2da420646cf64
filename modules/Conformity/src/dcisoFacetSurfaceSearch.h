#ifndef dcisoFacetSurfaceSearch_h
#define dcisoFacetSurfaceSearch_h

#include "dcisoDelaunayTriangulation.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

namespace dciso
{
/** A small surface to be made of Delaunay facets: the disk of one C-loop or the annulus of a tube,
 * spanned over its boundary and the Steiner points inside its cube. */
struct FacetSurfaceProblem
{
  /** Directed boundary edges (u, v): each must be in exactly one triangle, traversed from u to v
   * (the neighbouring cube's triangle traverses it from v to u). */
  std::vector<std::pair<std::uint32_t, std::uint32_t>> boundary;
  /** The vertices the surface may use, with the cube faces each lies on (a bit per face; 0 inside
   * the cube). An edge between two vertices of one face must be a boundary edge: any other would
   * lie on the face, where the neighbouring cube's surface could take it too. */
  std::vector<std::uint32_t> vertices;
  std::vector<std::uint8_t> faces;
  /** Edges between vertices of the problem that no triangle may use: edges of the surface around
   * it (a boundary vertex's link must stay one cycle). */
  std::vector<std::pair<std::uint32_t, std::uint32_t>> forbidden;
  /** Triangles tried first where they fit (the patch's present facets). */
  std::vector<std::array<std::uint32_t, 3>> preferred;
  /** 1 for a disk, 0 for an annulus; for a patch of several loops, its own. */
  int eulerCharacteristic{ 1 };
};

/** \brief Backtracking search for a connected oriented surface made of facets of `delaunay` (a
 * triangulation, or its conflict zone with a point not yet inserted) with the given boundary and
 * Euler characteristic, on which every vertex of the problem is used and every vertex's link is
 * one cycle (inside) or one path (on the boundary).
 *
 * The search closes the front of unmatched half-edges, most constrained first, and never uses a
 * forbidden edge. With preferred triangles, it tries them first at each half-edge, in a limited
 * discrepancy search (surfaces that leave that order at 0, 1, ..., 16 choices) before the plain
 * one. It gives up after `nodeLimit` partial surfaces in all (returns false); `nodesUsed` tells how
 * many it made. Deterministic: the first surface in the order of `vertices` (preferred first). */
bool FindFacetSurface(const FacetSurfaceProblem & problem,
                      const FacetQuery & delaunay,
                      std::vector<std::array<std::uint32_t, 3>> & triangles,
                      std::size_t nodeLimit = 2000,
                      std::size_t * nodesUsed = nullptr);

} // namespace dciso

#endif
