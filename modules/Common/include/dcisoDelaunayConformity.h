#ifndef dcisoDelaunayConformity_h
#define dcisoDelaunayConformity_h

#include <cstddef>

namespace dciso
{
/** How much of a triangle surface lies in the Delaunay triangulation of its vertices (the counts
 * alone: the iso-surface reports them without depending on the triangulation's module). */
struct DelaunayConformity
{
  std::size_t triangles{ 0 };
  std::size_t facets{ 0 };
  std::size_t edges{ 0 };
  std::size_t delaunayEdges{ 0 };

  double FacetShare() const { return triangles ? double(facets) / double(triangles) : 1.0; }
  double EdgeShare() const { return edges ? double(delaunayEdges) / double(edges) : 1.0; }
};
} // namespace dciso

#endif
