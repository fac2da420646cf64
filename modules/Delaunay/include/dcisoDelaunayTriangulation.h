#ifndef dcisoDelaunayTriangulation_h
#define dcisoDelaunayTriangulation_h

#include "dcisoDelaunayConformity.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

namespace dciso
{
/** Answers "is the triangle (a, b, c) of vertex ids a facet?" for some triangulation. */
class FacetQuery
{
public:
  virtual ~FacetQuery() = default;
  virtual bool IsFacet(std::uint32_t a, std::uint32_t b, std::uint32_t c) const = 0;
  /** The vertices w, finite ones, in no particular order, for which (a, b, w) is a facet: those
   * IsFacet(a, b, w) says yes to, found in one walk around the edge instead of one per w. */
  virtual void FacetsOnEdge(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t> & out) const = 0;
};

class ConflictZone;
class EdgeRings;

/** \brief The 3D Delaunay triangulation of a set of surface vertices (CGAL, exact predicates).
 *
 * Vertex i of the triangulation is point i of the input. The CGAL types stay in the .cxx; the
 * later stages (volume, skeleton) reach them through Impl in their own .cxx files, so that the
 * triangulation built for the surface is handed over, never rebuilt. On a 3D triangulation,
 * IsFacet, IsEdge, IsFacetInIndexedExtent, Neighbours and VertexPoint may run on several threads at
 * once (CGAL's own walks around a vertex mark cells in place and may not); Conflicts and the
 * changes may not. */
class DelaunayTriangulation final : public FacetQuery
{
public:
  /** `points` holds x, y, z per point, all distinct. With `facetIndex`, a sorted index of the
   * facets is built too, so that IsFacet is a binary search (CGAL's own is_facet walks the cells
   * around a vertex); after an Insert or Remove it still answers for the triangles whose vertices
   * kept all their facets. With `threads` > 1 CGAL's parallel insertion runs
   * on that many TBB threads, with a lock grid over the points' bounding box; the triangulation is
   * the same (unique under CGAL's symbolic perturbation). With `indexedExtent` (x, y, z sizes),
   * only the facets whose bounding box fits in that box are indexed, and IsFacet asks CGAL about
   * larger triangles: a smaller index when the queries are local (the loops of one grid cube).
   * Throws std::length_error if it would not fit in memory. */
  static std::shared_ptr<DelaunayTriangulation> Build(const double * points,
                                                      std::size_t numberOfPoints,
                                                      bool facetIndex = false,
                                                      unsigned threads = 1,
                                                      const double * indexedExtent = nullptr);

  ~DelaunayTriangulation();
  DelaunayTriangulation(const DelaunayTriangulation &) = delete;
  DelaunayTriangulation & operator=(const DelaunayTriangulation &) = delete;

  /** Adds a point (a Steiner point of the surface); it gets the next id. `near`, a vertex close to
   * the point, is where CGAL's point location starts (any vertex, or none, gives the same result).
   * Throws std::invalid_argument if the point is already a vertex. Not thread-safe. */
  std::uint32_t Insert(double x, double y, double z, std::uint32_t near = UINT32_MAX);

  /** Removes the vertex inserted last (a rejected Steiner candidate). When nothing but insertions
   * and their removals came since (up to 20,000 of them), the cells the insertion replaced are put
   * back, in the time of the vertex's star; otherwise CGAL's removal triangulates its hole again.
   * Either way the triangulation is the one before the insertion. Not thread-safe. */
  void RemoveLast();

  /** Removes vertex `id` (a Steiner point given up); its id stays unused until Renumber. Only the
   * facets around it change: no other facet is destroyed. Not thread-safe. */
  void Remove(std::uint32_t id);

  /** Frees the facet index (Build's `facetIndex`): IsFacet then asks CGAL, with the same answers.
   * For a triangulation whose facet queries are over (the surface is final) and which is handed
   * on: at 256^3 the index is about 50 bytes per vertex. Not thread-safe. */
  void ReleaseFacetIndex();

  /** Gives the vertices the ids `newId[old]`, which must number the vertices still present
   * 0, 1, ... in order (removed ones map to any value). Not thread-safe. */
  void Renumber(const std::vector<std::uint32_t> & newId);

  /** The vertices joined to vertex `id` by an edge, in id order (so that what is built on them
   * does not depend on CGAL's cell order). An insertion only destroys facets whose three
   * vertices all become neighbours of the new vertex. */
  std::vector<std::uint32_t> Neighbours(std::uint32_t id) const;

  std::size_t NumberOfVertices() const;
  /** The coordinates of vertex `id`, as the triangulation holds them (the doubles it was given). */
  std::array<double, 3> VertexPoint(std::uint32_t id) const;
  /** CGAL's count: a walk over all cells. */
  std::size_t NumberOfFiniteCells() const;
  /** 3 once four points are not coplanar; less before. */
  int Dimension() const;
  /** CGAL's is_valid: the cells' combinatorics, their orientation and the empty spheres. A walk
   * over all cells, for tests. */
  bool IsValid() const;
  /** Is (a, b) an edge, (a, b, c) a facet of the triangulation? */
  bool IsEdge(std::uint32_t a, std::uint32_t b) const;
  bool IsFacet(std::uint32_t a, std::uint32_t b, std::uint32_t c) const override;
  void FacetsOnEdge(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t> & out) const override;
  /** The same for a triangle the caller knows fits in `indexedExtent` (three C-vertices of one
   * grid cube): where the index answers, a miss there is a "no" without reading the points
   * (IsFacet looks at them to tell a small non-facet from a large triangle the index leaves out). */
  bool IsFacetInIndexedExtent(std::uint32_t a, std::uint32_t b, std::uint32_t c) const;

  /** The triangulation as it would be with the point (x, y, z) inserted, without inserting it:
   * CGAL's conflict zone of the point, which is what an insertion replaces. Much cheaper than an
   * Insert followed by RemoveLast. `near` as for Insert. Needs a 3D triangulation (at least one
   * finite cell); throws std::logic_error otherwise. */
  ConflictZone Conflicts(double x, double y, double z, std::uint32_t near = UINT32_MAX) const;

  struct Impl;
  const Impl & Implementation() const { return *m_Impl; }

private:
  DelaunayTriangulation();
  std::unique_ptr<Impl> m_Impl;
};

/** The facets of a DelaunayTriangulation with one more point, which would get id PointId(): the
 * facets that the point's insertion keeps, and the new ones through it.
 *
 * It is worked out as it is asked. A question about an edge without the point walks the cells
 * around that edge and asks each whether the point lies in its circumsphere (CGAL's test of its
 * conflict zone), so that a try that fails on the edges it starts from never computes the zone; a
 * question about edges through the point computes the zone once. It answers for the triangulation
 * as it was when made: no change to that triangulation may come before its last question. Not
 * thread-safe. */
class ConflictZone final : public FacetQuery
{
public:
  /** The point is a vertex already (an Insert would throw). */
  bool OnVertex() const { return m_OnVertex; }
  std::uint32_t PointId() const { return m_PointId; }
  bool IsFacet(std::uint32_t a, std::uint32_t b, std::uint32_t c) const override;
  void FacetsOnEdge(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t> & out) const override;

  struct Located;

private:
  friend class DelaunayTriangulation;
  explicit ConflictZone(const DelaunayTriangulation & base)
    : m_Base(base)
  {
  }
  /** Fills m_BoundaryEdges from CGAL's conflict zone, once. (The facets it destroys are read from
   * the cells around their edges.) */
  void FindZone() const;
  /** Is (a, b) an edge of a boundary facet of the zone (a facet then with the point)? */
  bool OnZoneBoundary(std::uint32_t a, std::uint32_t b) const;

  const DelaunayTriangulation & m_Base;
  std::uint32_t m_PointId{ 0 };
  bool m_OnVertex{ false };
  /** The point and the cell holding it (CGAL's types, in the .cxx). */
  std::shared_ptr<const Located> m_Located;
  mutable bool m_ZoneFound{ false };
  /** Edges of the zone's boundary facets, as sorted ids; sorted: each makes a facet with the point. */
  mutable std::vector<std::array<std::uint32_t, 2>> m_BoundaryEdges;
  friend class EdgeRings;
};

/** The cells around some edges of a DelaunayTriangulation, walked once, so that many conflict
 * zones can be asked which of the edges would make a facet with their point: what
 * ConflictZone::IsFacet(a, b, PointId()) answers, with the walk around each edge shared by all
 * the zones instead of one per zone. Walked again when the triangulation has changed since. */
class EdgeRings
{
public:
  EdgeRings(const DelaunayTriangulation & base, std::vector<std::array<std::uint32_t, 2>> edges);
  ~EdgeRings();
  EdgeRings(EdgeRings &&) noexcept;
  /** Adds 1 to count[e] for each edge e that would make a facet with the zone's point (the zone
   * of a point that is not a vertex, on `base` as it is now). Returns how many of the edges would
   * be no edge of the triangulation with the point (every cell around them in conflict), or are
   * none already. */
  std::size_t CountFacetsWithPoint(const ConflictZone & zone, std::vector<std::size_t> & count) const;

private:
  struct Rings;
  const DelaunayTriangulation & m_Base;
  std::vector<std::array<std::uint32_t, 2>> m_Edges;
  mutable std::unique_ptr<Rings> m_Rings;
};

/** Share of the triangles (three vertex ids each) that are facets, and of their edges that are
 * edges, of `delaunay`. With `nonFacets`, also the triangles (indices, in order) that are not. */
DelaunayConformity MeasureDelaunayConformity(const DelaunayTriangulation & delaunay,
                                             const std::uint32_t * triangles,
                                             std::size_t numberOfTriangles,
                                             std::vector<std::uint32_t> * nonFacets = nullptr);
DelaunayConformity MeasureDelaunayConformity(const DelaunayTriangulation & delaunay,
                                             const std::vector<std::uint32_t> & triangles,
                                             std::vector<std::uint32_t> * nonFacets = nullptr);

/** Facets only (no edge check): the hot path of the conforming mode. With `inIndexedExtent`, the
 * caller knows that every triangle fits in the index's extent (IsFacetInIndexedExtent). */
std::size_t CountDelaunayFacets(const DelaunayTriangulation & delaunay,
                                const std::uint32_t * triangles,
                                std::size_t numberOfTriangles,
                                bool inIndexedExtent = false);

/** The same, building the triangulation of `points` (x, y, z per point) first. */
DelaunayConformity MeasureDelaunayConformity(const std::vector<double> & points,
                                             const std::vector<std::uint32_t> & triangles);

} // namespace dciso

#endif
