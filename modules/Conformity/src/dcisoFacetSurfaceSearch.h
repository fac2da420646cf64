#ifndef dcisoFacetSurfaceSearch_h
#define dcisoFacetSurfaceSearch_h

#include "dcisoDelaunayTriangulation.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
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

class FacetSurfaceSearchMemo;

/** FindFacetSurface's node limit unless told: a loop's own search (the repairs and the merges set
 * theirs in RefinementLimits). */
constexpr std::size_t DefaultSearchNodeLimit = 2000;

/** \brief Backtracking search for a connected oriented surface made of facets of `delaunay` (a
 * triangulation, or its conflict zone with a point not yet inserted) with the given boundary and
 * Euler characteristic, on which every vertex of the problem is used and every vertex's link is
 * one cycle (inside) or one path (on the boundary).
 *
 * The search closes the front of unmatched half-edges, most constrained first, and never uses a
 * forbidden edge. With preferred triangles, it tries them first at each half-edge, in a limited
 * discrepancy search (surfaces that leave that order at 0, 1, ..., 16 choices) before the plain
 * one. It gives up after `nodeLimit` partial surfaces in all (returns false); `nodesUsed` tells how
 * many it made. Deterministic: the first surface in the order of `vertices` (preferred first). With
 * a memo, a search it has recorded is given again without being made (see FacetSurfaceSearchMemo). */
bool FindFacetSurface(const FacetSurfaceProblem & problem,
                      const FacetQuery & delaunay,
                      std::vector<std::array<std::uint32_t, 3>> & triangles,
                      std::size_t nodeLimit = DefaultSearchNodeLimit,
                      std::size_t * nodesUsed = nullptr,
                      FacetSurfaceSearchMemo * memo = nullptr);

/** \brief The outcomes of large searches, to give again when the same search comes back.
 *
 * The search depends on its problem, its node limit and what the triangulation answers about the
 * edges it asks (FacetQuery::FacetsOnEdge), nothing else. So a search whose problem and limit
 * equal one recorded, and whose triangulation answers each edge that one asked as it did then,
 * would make the same nodes and end the same way: FindFacetSurface then asks those edges again
 * (in order, stopping at the first answer that differs) instead of searching, and gives the
 * recorded outcome, triangles and node count. The outcome is the same by construction. A
 * refinement asks the same search again and again (a merge's tries with new points, for each
 * size of its region), with the triangulation unchanged in between.
 *
 * Only searches of at least MinimumNodes nodes (unless told otherwise) are recorded, in at most
 * MaximumBytes. Not thread-safe. */
class FacetSurfaceSearchMemo
{
public:
  /** Below this many nodes, a search costs about what asking its edges again costs. On the noisy
   * anisotropic bone under (26,6) (docs/conformity.md) the memo gives 1,573 searches again, 9.2 M
   * of the run's 37 M nodes; the other searches that come back (314,000 of 316,000) hold
   * only 2.1 M. */
  static constexpr std::size_t MinimumNodes = 1024;
  /** The records' storage at most (then the memo starts again empty): the repeats come soon after
   * the search they repeat. On that bone the memo holds 10 MB at the end of the run (908 records);
   * the isotropic bone 256^3's surface stage peaks at 3 GB. */
  static constexpr std::size_t MaximumBytes = std::size_t(16) << 20;

  /** Records the searches of at least `minimumNodes` nodes. */
  explicit FacetSurfaceSearchMemo(std::size_t minimumNodes = MinimumNodes);
  ~FacetSurfaceSearchMemo();
  FacetSurfaceSearchMemo(const FacetSurfaceSearchMemo &) = delete;
  FacetSurfaceSearchMemo & operator=(const FacetSurfaceSearchMemo &) = delete;

  std::size_t RecordedFrom() const { return m_MinimumNodes; }
  /** Searches answered from the memo, and the nodes they did not make again. */
  std::size_t Replays() const { return m_Replays; }
  std::size_t NodesSaved() const { return m_NodesSaved; }

private:
  friend bool FindFacetSurface(const FacetSurfaceProblem &,
                               const FacetQuery &,
                               std::vector<std::array<std::uint32_t, 3>> &,
                               std::size_t,
                               std::size_t *,
                               FacetSurfaceSearchMemo *);
  struct Record;
  /** The record of this problem and limit, or null. */
  const Record * Find(const FacetSurfaceProblem & problem, std::size_t nodeLimit) const;
  void Store(Record record);
  void CountReplay(std::size_t nodes)
  {
    ++m_Replays;
    m_NodesSaved += nodes;
  }

  struct Records;
  std::unique_ptr<Records> m_Records;
  std::size_t m_MinimumNodes, m_Bytes{ 0 };
  std::size_t m_Replays{ 0 }, m_NodesSaved{ 0 };
};

} // namespace dciso

#endif
