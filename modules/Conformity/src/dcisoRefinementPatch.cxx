#include "dcisoRefinementPatch.h"

#include "dcisoCubeConfigurationTable.h"
#include "dcisoLoopTriangulation.h"
#include "dcisoPolygonTriangulationDP.h"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace dciso
{
/** The half-edges (u, v) of `triangles` whose twin (v, u) is in none of them: the patch's
 * boundary, in (u, v) order. */
std::vector<HalfEdge> BoundaryHalfEdges(const std::vector<Triangle> & triangles)
{
  std::set<HalfEdge> halfEdges;
  for (const auto & t : triangles)
  {
    for (int k = 0; k < 3; ++k)
    {
      halfEdges.emplace(t[k], t[(k + 1) % 3]);
    }
  }
  std::vector<HalfEdge> boundary;
  for (const auto & [u, v] : halfEdges)
  {
    if (halfEdges.count({ v, u }) == 0)
    {
      boundary.emplace_back(u, v);
    }
  }
  return boundary;
}

/** Faces of the cube (2 * axis + side) that a cube edge lies on. */
std::uint8_t FaceMask(int edgeId)
{
  const CubeEdge & e = CubeEdges()[edgeId];
  std::uint8_t mask = 0;
  for (int axis = 0; axis < 3; ++axis)
  {
    if (axis != e.axis)
    {
      mask |= std::uint8_t(1u << (2 * axis + ((e.corner0 >> axis) & 1)));
    }
  }
  return mask;
}

/** The facet programme over a disk's cycle, with chords between vertices of one face forbidden. */
bool TriangulateCycleWithFacets(LoopState & loop, const DelaunayTriangulation & delaunay)
{
  const auto & cycle = loop.cycles[0];
  const auto & faces = loop.faces[0];
  const int k = static_cast<int>(cycle.size());
  if (k > MaximumLoopSize)
  {
    return false;
  }
  auto chordAllowed = [&](int i, int j)
  {
    const bool loopEdge = j == i + 1 || (i == 0 && j == k - 1);
    return loopEdge || (faces[i] & faces[j]) == 0;
  };
  auto verdict = [&](int i, int j, int m)
  {
    if (!chordAllowed(i, j) || !chordAllowed(j, m) || !chordAllowed(i, m))
    {
      return TriangleVerdict::Invalid;
    }
    return delaunay.IsFacet(cycle[i], cycle[j], cycle[m]) ? TriangleVerdict::Strict : TriangleVerdict::Invalid;
  };
  std::array<LoopTriangle, MaximumLoopSize> chosen;
  int ties = 0;
  if (k == 3)
  {
    if (verdict(0, 1, 2) != TriangleVerdict::Strict)
    {
      return false;
    }
    chosen[0] = { 0, 1, 2 };
  }
  else if (!TriangulatePolygonByChords(k, verdict, chosen.data(), ties))
  {
    return false;
  }
  loop.triangles.clear();
  for (int t = 0; t < k - 2; ++t)
  {
    loop.triangles.push_back({ cycle[chosen[t][0]], cycle[chosen[t][1]], cycle[chosen[t][2]] });
  }
  return true;
}

/** Splits the triangle that holds boundary edge (u, v) at s, keeping its orientation. */
void SplitTriangleAtEdge(LoopState & loop, std::uint32_t u, std::uint32_t v, std::uint32_t s)
{
  for (std::size_t t = 0; t < loop.triangles.size(); ++t)
  {
    const auto tri = loop.triangles[t];
    for (int k = 0; k < 3; ++k)
    {
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3], x = tri[(k + 2) % 3];
      if ((a == u && b == v) || (a == v && b == u))
      {
        loop.triangles[t] = { a, s, x };
        loop.triangles.push_back({ s, b, x });
        return;
      }
    }
  }
  throw std::logic_error("a boundary edge of a loop is in none of its triangles");
}
void RemoveVertices(FacetSurfaceProblem & problem, const std::vector<std::uint32_t> & removed)
{
  for (std::size_t n = problem.vertices.size(); n-- > 0;)
  {
    if (std::find(removed.begin(), removed.end(), problem.vertices[n]) != removed.end())
    {
      problem.vertices.erase(problem.vertices.begin() + std::ptrdiff_t(n));
      problem.faces.erase(problem.faces.begin() + std::ptrdiff_t(n));
    }
  }
}

} // namespace dciso
