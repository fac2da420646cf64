// The Steiner-point refinement's state (dcisoRefinement.h): the store of loops, the points, and
// the output they give back.
#include "dcisoRefinement.h"

namespace dciso
{
Refinement::Refinement(const CubeConfigurationTable & table,
                       const SurfaceCubeRecords & cubes,
                       const TriangleVector & triangles,
                       const IndexToPhysical & geometry,
                       DelaunayTriangulation & delaunay,
                       PointVector & points)
  : m_Table(table)
  , m_Cubes(cubes)
  , m_Triangles(triangles)
  , m_Geometry(geometry)
  , m_Delaunay(delaunay)
  , m_Points(points)
  , m_SurfaceVertices(points.size() / 3)
{
  // Loop numbers, and the cubes of every C-vertex (a counting sort over the cube records).
  m_LoopStart.reserve(cubes.size() + 1);
  m_LoopStart.push_back(0);
  m_CubesOfVertexStart.assign(m_SurfaceVertices + 1, 0);
  std::uint64_t total = 0;
  auto forVertices = [&](const SurfaceCubeRecord & cube, auto && f)
  {
    const CubeConfiguration & conf = table[cube.configuration];
    for (int l = 0; l < conf.numberOfLoops; ++l)
    {
      for (int k = 0; k < conf.loops[l].size; ++k)
      {
        f(cube.ids[conf.loops[l].edges[k]]);
      }
    }
  };
  for (const SurfaceCubeRecord & cube : cubes)
  {
    const CubeConfiguration & conf = table[cube.configuration];
    m_LoopStart.push_back(m_LoopStart.back() + (conf.tube ? 1 : conf.numberOfLoops));
    total += conf.numberOfTriangles;
    forVertices(cube, [&](std::uint32_t v) { ++m_CubesOfVertexStart[v + 1]; });
  }
  if (total != triangles.size() / 3)
  {
    throw std::logic_error("surface cube records do not cover the surface");
  }
  for (std::size_t v = 0; v < m_SurfaceVertices; ++v)
  {
    m_CubesOfVertexStart[v + 1] += m_CubesOfVertexStart[v];
  }
  m_CubesOfVertex.resize(m_CubesOfVertexStart.back());
  LargeArray<std::uint64_t> next(m_CubesOfVertexStart.begin(), m_CubesOfVertexStart.end() - 1);
  for (std::size_t c = 0; c < cubes.size(); ++c)
  {
    forVertices(cubes[c], [&](std::uint32_t v) { m_CubesOfVertex[next[v]++] = std::uint32_t(c); });
  }
  m_CubeOfLoop.resize(m_LoopStart.back());
  for (std::size_t c = 0; c < cubes.size(); ++c)
  {
    std::fill(m_CubeOfLoop.begin() + std::ptrdiff_t(m_LoopStart[c]),
              m_CubeOfLoop.begin() + std::ptrdiff_t(m_LoopStart[c + 1]),
              std::uint32_t(c));
  }
}

LoopState & Refinement::Loop(std::size_t i)
{
  const auto found = m_Held.find(std::uint32_t(i));
  if (found != m_Held.end())
  {
    return found->second;
  }
  const std::uint32_t c = m_CubeOfLoop[i];
  const SurfaceCubeRecord & cube = m_Cubes[c];
  const CubeConfiguration & conf = m_Table[cube.configuration];
  LoopState loop;
  loop.tube = conf.tube;
  const int which = int(i - m_LoopStart[c]);
  Point low{ 1e300, 1e300, 1e300 };
  for (int l = 0; l < conf.numberOfLoops; ++l)
  {
    const bool mine = conf.tube || l == which;
    if (mine)
    {
      loop.cycles.emplace_back();
      loop.faces.emplace_back();
    }
    for (int k = 0; k < conf.loops[l].size; ++k)
    {
      const std::uint32_t id = cube.ids[conf.loops[l].edges[k]];
      if (mine)
      {
        loop.cycles.back().push_back(id);
        loop.faces.back().push_back(FaceMask(conf.loops[l].edges[k]));
      }
      for (int a = 0; a < 3; ++a)
      {
        low[a] = std::min(low[a], m_Points[3 * id + a]);
      }
    }
  }
  // Every C-vertex lies on an edge of the cube and some lies below its far corner on each axis.
  loop.origin = { std::floor(low[0]), std::floor(low[1]), std::floor(low[2]) };
  ForWrittenTriangles(i, [&](const Triangle & t) { loop.triangles.push_back(t); });
  return m_Held.emplace(std::uint32_t(i), std::move(loop)).first->second;
}

void Refinement::Register(std::size_t i)
{
  const LoopState & loop = Loop(i);
  auto add = [&](std::uint32_t v)
  {
    if (v >= m_SurfaceVertices)
    {
      auto & list = m_LoopsOfSteinerPoint[v];
      if (std::find(list.begin(), list.end(), std::uint32_t(i)) == list.end())
      {
        list.push_back(std::uint32_t(i));
      }
    }
  };
  for (const auto & t : loop.triangles)
  {
    for (const std::uint32_t v : t)
    {
      add(v);
    }
  }
  for (const auto & cycle : loop.cycles)
  {
    for (const std::uint32_t v : cycle)
    {
      add(v);
    }
  }
}

TriangleVector Refinement::Rebuild() const
{
  // The cubes of the held loops, in output order; the triangles between them are copied as the
  // extractor wrote them.
  std::vector<std::uint32_t> heldCubes;
  heldCubes.reserve(m_Held.size());
  for (const auto & entry : m_Held)
  {
    heldCubes.push_back(m_CubeOfLoop[entry.first]);
  }
  std::sort(heldCubes.begin(), heldCubes.end());
  heldCubes.erase(std::unique(heldCubes.begin(), heldCubes.end()), heldCubes.end());
  TriangleVector rebuilt;
  rebuilt.reserve(m_Triangles.size() + 16 * m_Held.size());
  std::uint64_t copied = 0; // triangles of the extractor copied so far
  for (const std::uint32_t c : heldCubes)
  {
    const SurfaceCubeRecord & cube = m_Cubes[c];
    rebuilt.insert(rebuilt.end(),
                   m_Triangles.begin() + std::ptrdiff_t(3 * copied),
                   m_Triangles.begin() + std::ptrdiff_t(3 * cube.firstTriangle));
    for (std::uint64_t i = m_LoopStart[c]; i < m_LoopStart[c + 1]; ++i)
    {
      ForTriangles(i, [&](const Triangle & t) { rebuilt.insert(rebuilt.end(), t.begin(), t.end()); });
    }
    copied = cube.firstTriangle + m_Table[cube.configuration].numberOfTriangles;
  }
  rebuilt.insert(rebuilt.end(), m_Triangles.begin() + std::ptrdiff_t(3 * copied), m_Triangles.end());
  return rebuilt;
}

void Refinement::TakeBackSteinerPoints()
{
  const std::size_t n = m_Points.size() / 3;
  const std::vector<char> removed = RemovedMask();
  for (std::size_t id = n; id-- > m_SurfaceVertices;)
  {
    if (!removed[id])
    {
      m_Delaunay.Remove(std::uint32_t(id));
    }
  }
  std::vector<std::uint32_t> same(n);
  std::iota(same.begin(), same.end(), 0u);
  m_Delaunay.Renumber(same);
  m_Points.resize(3 * m_SurfaceVertices);
}

std::vector<char> Refinement::RemovedMask() const
{
  std::vector<char> removed(m_Points.size() / 3, 0);
  for (const std::uint32_t id : m_Removed)
  {
    removed[id] = 1;
  }
  return removed;
}

void Refinement::Compact(TriangleVector & triangles)
{
  if (!m_Removed.empty())
  {
    m_Delaunay.Renumber(CompactPoints(triangles));
  }
}

std::vector<std::uint32_t> Refinement::CompactPoints(TriangleVector & triangles)
{
  // Only Steiner points are removed: the ids below the first removed one stay, and only the
  // triangles of held loops have larger ones.
  const std::size_t n = m_Points.size() / 3;
  std::vector<std::uint32_t> newId(n);
  std::iota(newId.begin(), newId.end(), 0u);
  if (m_Removed.empty())
  {
    return newId;
  }
  const std::uint32_t first = *std::min_element(m_Removed.begin(), m_Removed.end());
  const std::vector<char> removed = RemovedMask();
  std::size_t next = first;
  for (std::size_t old = first; old < n; ++old)
  {
    newId[old] = std::uint32_t(next);
    if (!removed[old])
    {
      for (int a = 0; a < 3; ++a)
      {
        m_Points[3 * next + a] = m_Points[3 * old + a];
      }
      ++next;
    }
  }
  m_Points.resize(3 * next);
  for (auto & v : triangles)
  {
    if (v < first)
    {
      continue;
    }
    if (removed[v])
    {
      throw std::logic_error("a removed Steiner point is still in a triangle");
    }
    v = newId[v];
  }
  return newId;
}
} // namespace dciso
