#include "dcisoConformingTriangulation.h"
#include "dcisoPolygonTriangulationDP.h"

namespace dciso
{
ConformingCubeOutcome RetriangulateCubeOnDelaunay(unsigned configuration,
                                                  const CubeConfigurationTable & table,
                                                  const std::uint32_t * ids,
                                                  const DelaunayTriangulation & delaunay,
                                                  std::uint32_t * triangles)
{
  const CubeConfiguration & conf = table[configuration];
  ConformingCubeOutcome outcome;
  std::array<LoopTriangle, 12> chosen;
  auto write = [&](std::uint32_t * out, int count, auto && vertexId)
  {
    for (int t = 0; t < count; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        out[3 * t + k] = vertexId(chosen[t][k]);
      }
    }
  };
  if (conf.tube)
  {
    std::array<std::uint32_t, 6> v;
    for (int i = 0; i < 3; ++i)
    {
      v[i] = ids[conf.loops[0].edges[i]];
      v[3 + i] = ids[conf.loops[1].edges[i]];
    }
    auto verdict = [&](const LoopTriangle & t)
    {
      return delaunay.IsFacetInIndexedExtent(v[t[0]], v[t[1]], v[t[2]]) ? TriangleVerdict::Strict
                                                                        : TriangleVerdict::Invalid;
    };
    int ties = 0;
    if (TriangulateBand(verdict, chosen.data(), ties))
    {
      write(triangles, 6, [&](int i) { return v[i]; });
      ++outcome.conformingLoops;
    }
    else
    {
      ++outcome.nonConformingLoops;
    }
    return outcome;
  }
  std::uint32_t * out = triangles;
  for (int l = 0; l < conf.numberOfLoops; ++l)
  {
    const CLoop & loop = conf.loops[l];
    const int k = loop.size;
    if (k >= 4)
    {
      std::array<std::uint32_t, MaximumLoopSize> v;
      for (int i = 0; i < k; ++i)
      {
        v[i] = ids[loop.edges[i]];
      }
      // A chord between two C-vertices of one face lies on that face: the neighbouring cube's disk
      // could take it too, and the surface would stop being a manifold. Only C-edges may join them.
      auto chordAllowed = [&](int i, int j)
      {
        const bool loopEdge = j == i + 1 || (i == 0 && j == k - 1);
        return loopEdge || !CubeEdgesShareAFace(loop.edges[i], loop.edges[j]);
      };
      auto verdict = [&](int i, int j, int m)
      {
        if (!chordAllowed(i, j) || !chordAllowed(j, m) || !chordAllowed(i, m))
        {
          return TriangleVerdict::Invalid;
        }
        return delaunay.IsFacetInIndexedExtent(v[i], v[j], v[m]) ? TriangleVerdict::Strict : TriangleVerdict::Invalid;
      };
      int ties = 0;
      if (TriangulatePolygonByChords(k, verdict, chosen.data(), ties))
      {
        write(out, k - 2, [&](int i) { return v[i]; });
        ++outcome.conformingLoops;
      }
      else
      {
        ++outcome.nonConformingLoops;
      }
    }
    out += 3 * (k - 2);
  }
  return outcome;
}

} // namespace dciso
