#include "dcisoConformingTriangulation.h"
#include "dcisoIsoSurfaceExtractor.h"
#include "dcisoPolygonTriangulationDP.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace dciso
{
namespace
{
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

struct LoopState
{
  /** Boundary cycles in loop order with the cube faces of each vertex: one for a disk, two for a tube. */
  std::vector<std::vector<std::uint32_t>> cycles;
  std::vector<std::vector<std::uint8_t>> faces;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  /** Once a loop holds Steiner points inside its cube (a fan centre, a triangle centroid) or is a
   * tube, it is only changed locally, so that no Steiner point is ever dropped. */
  bool local{ false };
};

bool IsFacet(const std::array<std::uint32_t, 3> & t, const DelaunayTriangulation & delaunay)
{
  return delaunay.IsFacet(t[0], t[1], t[2]);
}

bool AllFacets(const LoopState & loop, const DelaunayTriangulation & delaunay)
{
  for (const auto & t : loop.triangles)
  {
    if (!IsFacet(t, delaunay))
    {
      return false;
    }
  }
  return true;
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
} // namespace

template<typename TPointVector, typename TTriangleVector>
SteinerRefinementOutcome RefineWithSteinerPoints(const CubeConfigurationTable & table,
                                                 const std::vector<SurfaceCubeRecord> & cubes,
                                                 const std::array<double, 3> & spacing,
                                                 DelaunayTriangulation & delaunay,
                                                 TPointVector & points,
                                                 TTriangleVector & triangles,
                                                 int maximumRounds)
{
  // The loops of every surface cube, in output order.
  std::vector<LoopState> loops;
  std::size_t total = 0;
  for (const SurfaceCubeRecord & cube : cubes)
  {
    const CubeConfiguration & conf = table[cube.configuration];
    std::uint64_t t = cube.firstTriangle;
    auto take = [&](LoopState & loop, int count)
    {
      for (int i = 0; i < count; ++i, ++t)
      {
        loop.triangles.push_back({ triangles[3 * t], triangles[3 * t + 1], triangles[3 * t + 2] });
      }
      total += count;
    };
    auto cycleOf = [&](LoopState & loop, const CLoop & cl)
    {
      loop.cycles.emplace_back();
      loop.faces.emplace_back();
      for (int i = 0; i < cl.size; ++i)
      {
        loop.cycles.back().push_back(cube.ids[cl.edges[i]]);
        loop.faces.back().push_back(FaceMask(cl.edges[i]));
      }
    };
    if (conf.tube)
    {
      LoopState loop;
      loop.local = true;
      cycleOf(loop, conf.loops[0]);
      cycleOf(loop, conf.loops[1]);
      take(loop, 6);
      loops.push_back(std::move(loop));
      continue;
    }
    for (int l = 0; l < conf.numberOfLoops; ++l)
    {
      LoopState loop;
      cycleOf(loop, conf.loops[l]);
      take(loop, conf.loops[l].size - 2);
      loops.push_back(std::move(loop));
    }
  }
  if (total != triangles.size() / 3)
  {
    throw std::logic_error("surface cube records do not cover the surface");
  }

  std::vector<std::uint32_t> * insertedPoints = nullptr; // set below, once it exists
  auto addPoint = [&](const std::array<double, 3> & p)
  {
    const std::uint32_t id = delaunay.Insert(p[0] * spacing[0], p[1] * spacing[1], p[2] * spacing[2]);
    if (id != points.size() / 3)
    {
      throw std::logic_error("Steiner point ids out of step");
    }
    points.insert(points.end(), p.begin(), p.end());
    if (insertedPoints != nullptr)
    {
      insertedPoints->push_back(id);
    }
    return id;
  };
  auto position = [&](std::uint32_t id) {
    return std::array<double, 3>{ points[3 * id], points[3 * id + 1], points[3 * id + 2] };
  };
  auto centroid = [&](const auto & ids)
  {
    std::array<double, 3> c{ 0, 0, 0 };
    for (const std::uint32_t v : ids)
    {
      const auto p = position(v);
      for (int a = 0; a < 3; ++a)
      {
        c[a] += p[a] / double(ids.size());
      }
    }
    return c;
  };

  // Which loops use each vertex: after an insertion only the loops around the new point's
  // Delaunay neighbours can have lost a facet, so only they are checked again.
  std::vector<std::vector<std::uint32_t>> loopsOfVertex(points.size() / 3);
  auto registerLoop = [&](std::size_t i)
  {
    for (const auto & t : loops[i].triangles)
    {
      for (const std::uint32_t v : t)
      {
        if (v >= loopsOfVertex.size())
        {
          loopsOfVertex.resize(v + 1);
        }
        auto & list = loopsOfVertex[v];
        if (std::find(list.begin(), list.end(), std::uint32_t(i)) == list.end())
        {
          list.push_back(std::uint32_t(i));
        }
      }
    }
  };
  for (std::size_t i = 0; i < loops.size(); ++i)
  {
    registerLoop(i);
  }
  std::vector<bool> candidate(loops.size(), true); // the first round checks every loop
  std::vector<std::uint32_t> inserted;
  insertedPoints = &inserted;

  SteinerRefinementOutcome outcome;
  for (int round = 0; round < maximumRounds; ++round)
  {
    for (const std::uint32_t s : inserted)
    {
      for (const std::uint32_t v : delaunay.Neighbours(s))
      {
        if (v < loopsOfVertex.size())
        {
          for (const std::uint32_t i : loopsOfVertex[v])
          {
            candidate[i] = true;
          }
        }
      }
    }
    inserted.clear();
    std::vector<std::size_t> defective;
    for (std::size_t i = 0; i < loops.size(); ++i)
    {
      if (candidate[i] && !AllFacets(loops[i], delaunay))
      {
        defective.push_back(i);
      }
      candidate[i] = false;
    }
    if (defective.empty())
    {
      break;
    }
    outcome.rounds = round + 1;
    // 1. Split the C-edges that are not Delaunay edges, once for both cubes that share them.
    std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> split;
    for (const std::size_t i : defective)
    {
      for (const auto & cycle : loops[i].cycles)
      {
        for (std::size_t j = 0; j < cycle.size(); ++j)
        {
          const std::uint32_t u = cycle[j], v = cycle[(j + 1) % cycle.size()];
          const auto key = std::make_pair(std::min(u, v), std::max(u, v));
          if (split.count(key) == 0 && !delaunay.IsEdge(u, v))
          {
            const auto a = position(u), b = position(v);
            split[key] = addPoint({ 0.5 * (a[0] + b[0]), 0.5 * (a[1] + b[1]), 0.5 * (a[2] + b[2]) });
            ++outcome.steinerPoints;
          }
        }
      }
    }
    std::vector<bool> changed(loops.size(), false);
    if (!split.empty())
    {
      for (std::size_t i = 0; i < loops.size(); ++i)
      {
        LoopState & loop = loops[i];
        for (std::size_t c = 0; c < loop.cycles.size(); ++c)
        {
          auto & cycle = loop.cycles[c];
          auto & faces = loop.faces[c];
          for (std::size_t j = 0; j < cycle.size(); ++j)
          {
            const std::size_t next = (j + 1) % cycle.size();
            const std::uint32_t u = cycle[j], v = cycle[next];
            const auto it = split.find(std::make_pair(std::min(u, v), std::max(u, v)));
            if (it == split.end())
            {
              continue;
            }
            if (loop.local)
            {
              SplitTriangleAtEdge(loop, u, v, it->second);
            }
            const std::uint8_t face = faces[j] & faces[next];
            cycle.insert(cycle.begin() + static_cast<std::ptrdiff_t>(j + 1), it->second);
            faces.insert(faces.begin() + static_cast<std::ptrdiff_t>(j + 1), face);
            changed[i] = true;
            ++j;
          }
        }
      }
    }
    // 2. A loop without interior points that is defective or was split: the facet programme on its
    //    new cycle, else a centre point and a fan around it.
    for (const std::size_t i : defective)
    {
      changed[i] = true;
    }
    for (std::size_t i = 0; i < loops.size(); ++i)
    {
      LoopState & loop = loops[i];
      if (!changed[i])
      {
        continue;
      }
      if (!loop.local)
      {
        if (TriangulateCycleWithFacets(loop, delaunay))
        {
          continue;
        }
        // A centre inside the cube: the centroid of the cycle, else points shifted from it along
        // the loop's normal (Newell), the first whose fan is made of facets; rejected candidates
        // leave the triangulation again.
        const auto & cycle = loop.cycles[0];
        const auto c = centroid(cycle);
        std::array<double, 3> normal{ 0, 0, 0 };
        double perimeter = 0;
        for (std::size_t j = 0; j < cycle.size(); ++j)
        {
          const auto a = position(cycle[j]), b = position(cycle[(j + 1) % cycle.size()]);
          normal[0] += (a[1] - b[1]) * (a[2] + b[2]);
          normal[1] += (a[2] - b[2]) * (a[0] + b[0]);
          normal[2] += (a[0] - b[0]) * (a[1] + b[1]);
          perimeter +=
            std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
        }
        const double length = std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
        const double step = length > 0 ? 0.05 * perimeter / length : 0.0;
        auto fan = [&](std::uint32_t centre)
        {
          loop.triangles.clear();
          for (std::size_t j = 0; j < cycle.size(); ++j)
          {
            loop.triangles.push_back({ cycle[j], cycle[(j + 1) % cycle.size()], centre });
          }
        };
        std::vector<std::array<double, 3>> candidates;
        for (const double shift : { 0.0, 1.0, -1.0, 2.0, -2.0, 3.0, -3.0 })
        {
          candidates.push_back(
            { c[0] + shift * step * normal[0], c[1] + shift * step * normal[1], c[2] + shift * step * normal[2] });
        }
        for (const std::uint32_t v : cycle) // towards each vertex of the cycle
        {
          const auto q = position(v);
          candidates.push_back({ c[0] + 0.3 * (q[0] - c[0]), c[1] + 0.3 * (q[1] - c[1]), c[2] + 0.3 * (q[2] - c[2]) });
        }
        bool placed = false;
        for (const auto & candidate : candidates)
        {
          const std::uint32_t centre = addPoint(candidate);
          fan(centre);
          if (AllFacets(loop, delaunay))
          {
            placed = true;
            break;
          }
          delaunay.RemoveLast();
          points.resize(points.size() - 3);
          inserted.pop_back();
        }
        if (!placed)
        {
          fan(addPoint(c)); // the centroid; later rounds may still fix it through C-edge splits
        }
        ++outcome.steinerPoints;
        loop.local = true;
        continue;
      }
      // A local loop (fanned, or a tube) that is still defective is left for the next round, where
      // a split of its C-edges may fix it; splitting its triangles further at their centroids was
      // tried and measured: each centroid destroys facets of its neighbours, and on noise the
      // refinement ran away (thousands of points, conformity falling to 27 %).
    }
    for (std::size_t i = 0; i < loops.size(); ++i)
    {
      if (changed[i])
      {
        registerLoop(i);
        candidate[i] = true;
      }
    }
  }
  for (const LoopState & loop : loops)
  {
    outcome.residualLoops += AllFacets(loop, delaunay) ? 0 : 1;
  }
  insertedPoints = nullptr;
  // Rebuild the triangles, loop after loop.
  TTriangleVector rebuilt;
  for (const LoopState & loop : loops)
  {
    for (const auto & t : loop.triangles)
    {
      rebuilt.insert(rebuilt.end(), t.begin(), t.end());
    }
  }
  triangles.swap(rebuilt);
  return outcome;
}

template SteinerRefinementOutcome RefineWithSteinerPoints(const CubeConfigurationTable &,
                                                          const std::vector<SurfaceCubeRecord> &,
                                                          const std::array<double, 3> &,
                                                          DelaunayTriangulation &,
                                                          decltype(IsoSurfaceMesh::points) &,
                                                          decltype(IsoSurfaceMesh::triangles) &,
                                                          int);

} // namespace dciso
