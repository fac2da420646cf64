// The merge: a loop left with non-facets is triangulated again with the loops around it.
#include "dcisoRefinement.h"

namespace dciso
{
/** The last resort for a loop left with triangles that are not facets: the patch of it and the
 * loops around it, grown one loop at a time across its boundary edges (across a triangle that is
 * not a facet first), is triangulated again with facets: on the patch's own vertices, else
 * without its inner Steiner points (a removal destroys no facet elsewhere), and while the patch
 * has at most 3 loops, with new points in the first loop's cube, the loops they break joining the
 * patch. The new patch has the same boundary and Euler characteristic and is one piece, so the
 * surface keeps its topology; it uses no edge of the surface around it. No loop outside the patch
 * changes. The patch's triangles go to the first loop of the region, the others are left empty. */
bool Refinement::MergeWithNeighbours(std::size_t i, std::size_t maximumVertices, std::size_t nodeLimit)
{
  std::vector<std::uint32_t> region{ Absorber(std::uint32_t(i)) };
  for (;;)
  {
    FacetSurfaceProblem problem;
    std::vector<std::uint32_t> next;
    std::vector<std::uint32_t> inner;
    if (!PatchProblem(region, problem, inner, next) || problem.vertices.size() > maximumVertices)
    {
      return false;
    }
    std::vector<Triangle> found;
    bool ok = FindSurface(problem, m_Delaunay, found, nodeLimit);
    if (!ok && !inner.empty())
    {
      FacetSurfaceProblem without = problem;
      RemoveVertices(without, inner);
      for (const std::uint32_t v : inner)
      {
        m_Delaunay.Remove(v);
      }
      ok = FindSurface(without, m_Delaunay, found, nodeLimit);
      if (ok)
      {
        m_Removed.insert(m_Removed.end(), inner.begin(), inner.end());
      }
      else
      {
        PutBack(region, inner, problem.boundary[0].first);
      }
    }
    if (!ok && region.size() <= 3 && region[0] == i)
    {
      ok = MergeWithPoints(region, found, nodeLimit / 10, maximumVertices);
      mergesWithNewPoints += ok ? 1 : 0;
    }
    if (ok)
    {
      Loop(region[0]).triangles = found;
      Register(region[0]);
      for (const std::uint32_t j : region)
      {
        settled[j] = 1;
      }
      for (std::size_t k = 1; k < region.size(); ++k)
      {
        Loop(region[k]).triangles.clear();
        m_AbsorbedInto[region[k]] = region[0];
      }
      return true;
    }
    if (next.empty())
    {
      return false;
    }
    region.push_back(next[0]);
  }
}

/** New points inside the cube of the region's first loop: the first 40 places a repair tries one
 * point at, then for a tube its rings and corner stacks. The loops outside the region that a set
 * of points breaks join the region (at most 8 loops in all), and the search looks for the surface
 * over the grown patch and the points; else the points are taken back. On success `region` is
 * the grown one and the points stay. */
bool Refinement::MergeWithPoints(std::vector<std::uint32_t> & region,
                                 std::vector<Triangle> & found,
                                 std::size_t nodeLimit,
                                 std::size_t maximumVertices)
{
  const LoopState loop = Loop(region[0]);
  std::vector<std::vector<Point>> sets;
  const std::vector<Point> single = RepairCandidates(loop, Positions());
  for (std::size_t k = 0; k < std::min<std::size_t>(single.size(), 40); ++k)
  {
    sets.push_back({ single[k] });
  }
  if (loop.tube)
  {
    for (auto & ring : TubeRings(loop, Positions()))
    {
      sets.push_back(std::move(ring));
    }
    for (auto & stack : CornerRings(loop, Positions()))
    {
      sets.push_back(std::move(stack));
    }
  }
  const std::uint32_t near = loop.cycles[0][0];
  for (const auto & points : sets)
  {
    std::vector<std::uint32_t> ids = AddPoints(points, near);
    std::vector<std::uint32_t> grown = region;
    for (std::size_t k = 0; ids.size() == points.size() && k < ids.size(); ++k)
    {
      ForLoopsAround(ids[k],
                     [&](std::uint32_t j)
                     {
                       j = Absorber(j);
                       if (std::find(grown.begin(), grown.end(), j) == grown.end() && !AllFacets(std::size_t(j)))
                       {
                         grown.push_back(j);
                       }
                     });
    }
    FacetSurfaceProblem problem;
    std::vector<std::uint32_t> inner, next;
    if (ids.size() == points.size() && grown.size() <= 8 && PatchProblem(grown, problem, inner, next) &&
        problem.vertices.size() + ids.size() <= maximumVertices)
    {
      problem.vertices.insert(problem.vertices.end(), ids.begin(), ids.end());
      problem.faces.resize(problem.vertices.size(), 0);
      if (FindSurface(problem, m_Delaunay, found, nodeLimit))
      {
        region = grown;
        return true;
      }
    }
    DropLast(ids);
  }
  return false;
}

/** The edges of a patch: its half-edges, the twins of those of its triangles that are not facets,
 * and the Delaunay neighbours of those triangles' vertices (some of them stand in the way). */
struct Refinement::PatchEdges
{
  std::set<std::pair<std::uint32_t, std::uint32_t>> halfEdges, defectEdges;
  std::set<std::uint32_t> near;
  std::vector<char> facet; // per triangle of the patch

  PatchEdges(const std::vector<Triangle> & patch, const DelaunayTriangulation & delaunay)
    : facet(patch.size())
  {
    for (std::size_t n = 0; n < patch.size(); ++n)
    {
      const Triangle & t = patch[n];
      facet[n] = delaunay.IsFacet(t[0], t[1], t[2]) ? 1 : 0;
      for (int k = 0; k < 3; ++k)
      {
        halfEdges.emplace(t[k], t[(k + 1) % 3]);
        if (!facet[n])
        {
          defectEdges.emplace(t[(k + 1) % 3], t[k]);
          for (const std::uint32_t w : delaunay.Neighbours(t[k]))
          {
            near.insert(w);
          }
        }
      }
    }
  }
};

/** The surface problem of the patch made of the region's loops: its boundary (false if it is not
 * simple, or if there is none: a closed component is left to the subdivision), its vertices,
 * its Euler characteristic, and the edges of the surface around it. Also the patch's Steiner
 * points off its boundary, and the loops across its boundary edges, those across a triangle
 * that is not a facet first. */
bool Refinement::PatchProblem(const std::vector<std::uint32_t> & region,
                              FacetSurfaceProblem & problem,
                              std::vector<std::uint32_t> & inner,
                              std::vector<std::uint32_t> & next) const
{
  std::vector<Triangle> patch;
  for (const std::uint32_t j : region)
  {
    ForTriangles(j, [&](const Triangle & t) { patch.push_back(t); });
  }
  const PatchEdges edges(patch, m_Delaunay);
  problem.boundary = BoundaryHalfEdges(patch);
  std::set<std::uint32_t> starts;
  for (const auto & [u, v] : problem.boundary)
  {
    if (!starts.insert(u).second)
    {
      return false; // a vertex where the boundary passes twice
    }
  }
  if (problem.boundary.empty())
  {
    return false; // the region is a whole component of the surface, with nothing around it
  }
  for (std::size_t n = 0; n < patch.size(); ++n)
  {
    problem.vertices.insert(problem.vertices.end(), patch[n].begin(), patch[n].end());
    if (edges.facet[n])
    {
      problem.preferred.push_back(patch[n]);
    }
  }
  std::sort(problem.vertices.begin(), problem.vertices.end());
  problem.vertices.erase(std::unique(problem.vertices.begin(), problem.vertices.end()), problem.vertices.end());
  problem.faces.assign(problem.vertices.size(), 0);
  const std::size_t edgeCount = (edges.halfEdges.size() + problem.boundary.size()) / 2;
  problem.eulerCharacteristic = int(long(problem.vertices.size()) - long(edgeCount) + long(patch.size()));
  for (const std::uint32_t v : problem.vertices)
  {
    if (v >= m_SurfaceVertices && starts.count(v) == 0)
    {
      inner.push_back(v);
    }
  }
  next = LoopsAcross(region, starts, edges, problem);
  return true;
}

/** The loops outside the region with an edge across its boundary, those across a triangle that
 * is not a facet (or across an edge with a vertex in the way) first, each list in loop order; the
 * edges of every loop around the boundary's vertices go to problem.forbidden. */
std::vector<std::uint32_t> Refinement::LoopsAcross(const std::vector<std::uint32_t> & region,
                                                   const std::set<std::uint32_t> & starts,
                                                   const PatchEdges & edges,
                                                   FacetSurfaceProblem & problem) const
{
  std::vector<std::uint32_t> urgent, other;
  for (const std::uint32_t v : starts)
  {
    ForLoopsOfVertex(v,
                     [&](std::uint32_t j)
                     {
                       j = Absorber(j);
                       if (std::find(region.begin(), region.end(), j) != region.end())
                       {
                         return;
                       }
                       bool across = false, inTheWay = false, defect = false;
                       ForTriangles(j,
                                    [&](const Triangle & t)
                                    {
                                      for (int k = 0; k < 3; ++k)
                                      {
                                        const std::uint32_t a = t[k], b = t[(k + 1) % 3];
                                        problem.forbidden.emplace_back(a, b);
                                        across = across || edges.halfEdges.count({ b, a }) != 0;
                                        defect = defect || edges.defectEdges.count({ a, b }) != 0;
                                        inTheWay =
                                          inTheWay ||
                                          (edges.near.count(a) != 0 &&
                                           !std::binary_search(problem.vertices.begin(), problem.vertices.end(), a));
                                      }
                                    });
                       auto & list = defect || (across && inTheWay) ? urgent : other;
                       if (across && std::find(list.begin(), list.end(), j) == list.end())
                       {
                         list.push_back(j);
                       }
                     });
  }
  std::sort(urgent.begin(), urgent.end());
  std::sort(other.begin(), other.end());
  std::vector<std::uint32_t> next = urgent;
  for (const std::uint32_t j : other)
  {
    if (std::find(next.begin(), next.end(), j) == next.end())
    {
      next.push_back(j);
    }
  }
  return next;
}
} // namespace dciso
