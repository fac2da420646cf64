// Pruning by elementary collapses: a polygon with a free edge goes with that edge, a dangling edge
// with a free end goes with that vertex. Each collapse keeps the homotopy type.
#include "dcisoLargeArrayAllocator.h"
#include "dcisoVoronoiSkeleton.h"

#include <algorithm>
#include <cmath>
#include <queue>
#include <stdexcept>
#include <tuple>

namespace dciso
{
namespace
{
class Pruning
{
public:
  Pruning(const VoronoiSkeleton & s, PruningScore score, double threshold)
    : m_S(s)
    , m_Threshold(threshold)
    , m_PolygonScore(score == PruningScore::Lambda ? s.polygonLambda : s.polygonAngle)
    , m_EdgeScore(score == PruningScore::Lambda ? s.edgeLambda : s.edgeAngle)
  {
    if (s.polygonSides.size() != s.polygonVertices.size())
    {
      throw std::logic_error("the skeleton's polygon sides are not indexed (IndexPolygonSides)");
    }
    if (score == PruningScore::Angle && !s.HasAngles())
    {
      throw std::logic_error("the pruning by angle needs the skeleton's angles (MeasureSkeletonAngles)");
    }
    m_Polygon.assign(s.NumberOfPolygons(), Alive);
    m_Edge.assign(s.NumberOfEdges(), { Alive, 0 });
    m_Vertex.assign(s.NumberOfVertices(), { Alive, 0 });
    s.ForEachPolygonSide([&](std::uint32_t f, std::uint32_t e) { m_Edge[e].Add(f); }); // its uses
    for (std::uint32_t e = 0; e < s.NumberOfEdges(); ++e)
    {
      m_Vertex[s.edges[e][0]].Add(e); // its degree
      m_Vertex[s.edges[e][1]].Add(e);
    }
    const auto fits = [](const LargeArray<Incidences> & state)
    { return std::all_of(state.begin(), state.end(), [](const Incidences & x) { return (x.state & Queued) == 0; }); };
    if (!fits(m_Edge) || !fits(m_Vertex))
    {
      throw std::length_error("a skeleton edge or vertex has more incidences than the pruning counts");
    }
  }

  /** Runs the collapses; then the alive flags say what is left, for Compact or CompactInPlace. */
  void Collapse(PruningStatistics & statistics)
  {
    // The first candidates are gathered here, then sorted (see below), not pushed one by one.
    LargeArray<Entry> seeds;
    m_Seeds = &seeds;
    for (std::uint32_t f = 0; f < m_S.NumberOfPolygons(); ++f)
    {
      OfferPolygon(f);
    }
    for (std::uint32_t e = 0; e < m_S.NumberOfEdges(); ++e)
    {
      OfferEdge(e);
    }
    m_Seeds = nullptr;
    // The seeds are sorted once and read in order; what the collapses offer goes into the heap.
    // Each step takes the smaller of the two fronts: the heap's order over all of them (a
    // candidate is in one place at a time, so no two entries are equal), without sifting millions
    // of seeds through a heap, a cache miss per level.
    std::sort(seeds.begin(), seeds.end());
    std::size_t nextSeed = 0;
    while (nextSeed < seeds.size() || !m_Queue.empty())
    {
      Entry entry;
      if (m_Queue.empty() || (nextSeed < seeds.size() && seeds[nextSeed] < m_Queue.top()))
      {
        entry = seeds[nextSeed++];
      }
      else
      {
        entry = m_Queue.top();
        m_Queue.pop();
      }
      const auto [score, kind, id] = entry;
      if (kind == Kind::Polygon)
      {
        m_Polygon[id] &= ~Queued;
        CollapsePolygon(id, statistics);
      }
      else
      {
        m_Edge[id].state &= ~Queued;
        CollapseEdge(id, statistics);
      }
    }
    // The pruned skeleton is built next to the whole one, at the pipeline's peak: only the flags
    // of what is alive are needed for it.
    FreeStorage(seeds);
    m_Queue = Queue();
    const auto aliveFlags = [](auto & state, LargeArray<char> & alive, auto && word)
    {
      alive.resize(state.size());
      std::transform(
        state.begin(), state.end(), alive.begin(), [&](const auto & x) { return char((word(x) & Alive) != 0); });
      FreeStorage(state);
    };
    aliveFlags(m_Polygon, m_PolygonAlive, [](std::uint32_t x) { return x; });
    aliveFlags(m_Edge, m_EdgeAlive, [](const Incidences & x) { return x.state; });
    aliveFlags(m_Vertex, m_VertexAlive, [](const Incidences & x) { return x.state; });
  }

private:
  enum class Kind : int
  {
    Polygon = 0,
    Edge = 1
  };
  using Entry = std::tuple<double, Kind, std::uint32_t>;

  /** A side of polygon f that no other polygon bounds, or -1. */
  long long FreeEdge(std::uint32_t f) const
  {
    for (std::uint64_t k = m_S.polygonOffsets[f]; k < m_S.polygonOffsets[f + 1]; ++k)
    {
      if (Count(m_Edge[m_S.polygonSides[k]].state) == 1)
      {
        return m_S.polygonSides[k];
      }
    }
    return -1;
  }

  /** An end of dangling edge e that no other edge reaches, or -1. */
  long long FreeEnd(std::uint32_t e) const
  {
    for (const std::uint32_t v : m_S.edges[e])
    {
      if (Count(m_Vertex[v].state) == 1)
      {
        return v;
      }
    }
    return -1;
  }

  /** Queues a candidate once: its score never changes, so a second entry would only be popped
   * after the first and find the same state or a later one. */
  void Push(double score, Kind kind, std::uint32_t id)
  {
    if (m_Seeds)
    {
      m_Seeds->emplace_back(score, kind, id);
    }
    else
    {
      m_Queue.emplace(score, kind, id);
    }
  }

  void OfferPolygon(std::uint32_t f)
  {
    if ((m_Polygon[f] & (Alive | Queued)) == Alive && m_PolygonScore[f] < m_Threshold && FreeEdge(f) >= 0)
    {
      m_Polygon[f] |= Queued;
      Push(m_PolygonScore[f], Kind::Polygon, f);
    }
  }

  /** OfferPolygon for an alive polygon known to have a free edge. */
  void OfferFreePolygon(std::uint32_t f)
  {
    if ((m_Polygon[f] & Queued) == 0 && m_PolygonScore[f] < m_Threshold)
    {
      m_Polygon[f] |= Queued;
      Push(m_PolygonScore[f], Kind::Polygon, f);
    }
  }

  void OfferEdge(std::uint32_t e)
  {
    // Alive, not queued and no polygon on it, in one read.
    if (m_Edge[e].state == Alive && m_EdgeScore[e] < m_Threshold && FreeEnd(e) >= 0)
    {
      m_Edge[e].state |= Queued;
      Push(m_EdgeScore[e], Kind::Edge, e);
    }
  }

  void RemoveEdge(std::uint32_t e, PruningStatistics & statistics)
  {
    m_Edge[e].state &= ~Alive;
    ++statistics.removedEdges;
    for (const std::uint32_t v : m_S.edges[e])
    {
      m_Vertex[v].Remove(e);
      if (Count(m_Vertex[v].state) == 1)
      {
        // The edge left at v has a free end now. Only here can an edge gain one (an alive edge
        // never loses one), so the other candidates are queued already: no edge at a vertex of
        // higher degree needs a look (they were most of the pruning's cache misses).
        OfferEdge(m_Vertex[v].others);
      }
    }
  }

  void CollapsePolygon(std::uint32_t f, PruningStatistics & statistics)
  {
    if ((m_Polygon[f] & Alive) == 0)
    {
      return;
    }
    const long long free = FreeEdge(f);
    if (free < 0)
    {
      return; // it had a free edge when offered; another collapse took it
    }
    m_Polygon[f] &= ~Alive;
    ++statistics.removedPolygons;
    const std::uint64_t begin = m_S.polygonOffsets[f], end = m_S.polygonOffsets[f + 1];
    for (std::uint64_t k = begin; k < end; ++k)
    {
      m_Edge[m_S.polygonSides[k]].Remove(f);
    }
    RemoveEdge(static_cast<std::uint32_t>(free), statistics);
    for (std::uint64_t k = begin; k < end; ++k)
    {
      const std::uint32_t e = m_S.polygonSides[k];
      if ((m_Edge[e].state & Alive) == 0)
      {
        continue;
      }
      if (Count(m_Edge[e].state) == 1)
      {
        // The polygon left on this side has a free edge now. Only here can a polygon gain one
        // (an alive polygon never loses one), so every other polygon with a free edge and a score
        // under the threshold is queued already: no other polygon needs a look.
        OfferFreePolygon(m_Edge[e].others);
      }
      OfferEdge(e); // the side may dangle now
    }
  }

  void CollapseEdge(std::uint32_t e, PruningStatistics & statistics)
  {
    if ((m_Edge[e].state & Alive) == 0 || Count(m_Edge[e].state) != 0)
    {
      return;
    }
    const long long end = FreeEnd(e);
    if (end < 0)
    {
      return;
    }
    m_Vertex[end].state &= ~Alive;
    ++statistics.removedVertices;
    RemoveEdge(e, statistics);
  }

public:
  /** One flag per vertex of the skeleton: 1 if the pruning kept it. */
  std::vector<std::uint8_t> KeptVertices() const
  {
    return std::vector<std::uint8_t>(m_VertexAlive.begin(), m_VertexAlive.end());
  }

  VoronoiSkeleton Compact() const
  {
    VoronoiSkeleton out;
    // Sized once: grown by doubling, the pruned skeleton would take up to twice its size, at the
    // pipeline's peak (the skeleton, its pruning and the pruned one are all held here).
    const auto alive = [](const LargeArray<char> & flags)
    { return std::size_t(std::count(flags.begin(), flags.end(), 1)); };
    const std::size_t vertices = alive(m_VertexAlive), edges = alive(m_EdgeAlive), polygons = alive(m_PolygonAlive);
    std::size_t corners = 0;
    for (std::uint32_t f = 0; f < m_S.NumberOfPolygons(); ++f)
    {
      corners += m_PolygonAlive[f] ? m_S.polygonOffsets[f + 1] - m_S.polygonOffsets[f] : 0;
    }
    out.points.reserve(3 * vertices);
    out.radii.reserve(vertices);
    const bool angles = m_S.HasAngles();
    out.edges.reserve(edges);
    out.edgeGenerators.reserve(edges);
    out.edgeLambda.reserve(edges);
    out.edgeAngle.reserve(angles ? edges : 0);
    out.polygonVertices.reserve(corners);
    out.polygonSides.reserve(corners);
    out.polygonOffsets.reserve(polygons + 1);
    out.polygonGenerators.reserve(polygons);
    out.polygonLambda.reserve(polygons);
    out.polygonAngle.reserve(angles ? polygons : 0);
    LargeArray<std::uint32_t> newId(m_S.NumberOfVertices(), 0);
    for (std::uint32_t v = 0; v < m_S.NumberOfVertices(); ++v)
    {
      if (m_VertexAlive[v])
      {
        newId[v] = static_cast<std::uint32_t>(out.radii.size());
        out.points.insert(out.points.end(), m_S.points.begin() + 3 * v, m_S.points.begin() + 3 * v + 3);
        out.radii.push_back(m_S.radii[v]);
      }
    }
    LargeArray<std::uint32_t> newEdge(m_S.NumberOfEdges(), 0);
    for (std::uint32_t e = 0; e < m_S.NumberOfEdges(); ++e)
    {
      if (m_EdgeAlive[e])
      {
        newEdge[e] = static_cast<std::uint32_t>(out.edges.size());
        out.edges.push_back({ newId[m_S.edges[e][0]], newId[m_S.edges[e][1]] });
        out.edgeGenerators.push_back(m_S.edgeGenerators[e]);
        out.edgeLambda.push_back(m_S.edgeLambda[e]);
        if (angles)
          out.edgeAngle.push_back(m_S.edgeAngle[e]);
      }
    }
    for (std::uint32_t f = 0; f < m_S.NumberOfPolygons(); ++f)
    {
      if (m_PolygonAlive[f])
      {
        for (std::uint64_t k = m_S.polygonOffsets[f]; k < m_S.polygonOffsets[f + 1]; ++k)
        {
          out.polygonVertices.push_back(newId[m_S.polygonVertices[k]]);
          out.polygonSides.push_back(newEdge[m_S.polygonSides[k]]);
        }
        out.polygonOffsets.push_back(out.polygonVertices.size());
        out.polygonGenerators.push_back(m_S.polygonGenerators[f]);
        out.polygonLambda.push_back(m_S.polygonLambda[f]);
        if (angles)
          out.polygonAngle.push_back(m_S.polygonAngle[f]);
      }
    }
    // The sides are renumbered, not searched again (IndexPolygonSides: a few seconds at 256^3):
    // the kept edges keep their order, so a side's edge is the same pair of vertices.
    return out;
  }

  /** Compact's result, built in the arrays of `s`, the skeleton this pruning ran on: each
   * element moves to a place at or before its own, so no second skeleton is held (on bone at
   * 256^3 the pruning keeps four fifths of a skeleton of 1.6 GB). */
  void CompactInPlace(VoronoiSkeleton & s) const
  {
    if (&s != &m_S)
    {
      throw std::logic_error("CompactInPlace runs on the pruned skeleton itself");
    }
    LargeArray<std::uint32_t> newId(s.NumberOfVertices(), 0);
    std::size_t kept = 0;
    for (std::uint32_t v = 0; v < newId.size(); ++v)
    {
      if (m_VertexAlive[v])
      {
        newId[v] = static_cast<std::uint32_t>(kept);
        std::copy_n(s.points.begin() + 3 * std::ptrdiff_t(v), 3, s.points.begin() + 3 * std::ptrdiff_t(kept));
        s.radii[kept++] = s.radii[v];
      }
    }
    Truncate(s.points, 3 * kept);
    Truncate(s.radii, kept);
    kept = 0;
    const bool angles = s.HasAngles();
    LargeArray<std::uint32_t> newEdge(s.NumberOfEdges(), 0);
    for (std::uint32_t e = 0; e < m_EdgeAlive.size(); ++e)
    {
      if (m_EdgeAlive[e])
      {
        newEdge[e] = static_cast<std::uint32_t>(kept);
        s.edges[kept] = { newId[s.edges[e][0]], newId[s.edges[e][1]] };
        s.edgeGenerators[kept] = s.edgeGenerators[e];
        s.edgeLambda[kept] = s.edgeLambda[e];
        if (angles)
          s.edgeAngle[kept] = s.edgeAngle[e];
        ++kept;
      }
    }
    Truncate(s.edges, kept);
    Truncate(s.edgeGenerators, kept);
    Truncate(s.edgeLambda, kept);
    Truncate(s.edgeAngle, angles ? kept : 0);
    kept = 0;
    std::uint64_t corner = 0, begin = s.polygonOffsets[0];
    for (std::uint32_t f = 0; f < m_PolygonAlive.size(); ++f)
    {
      const std::uint64_t end = s.polygonOffsets[f + 1]; // read before kept + 1 <= f + 1 is written
      if (m_PolygonAlive[f])
      {
        for (std::uint64_t k = begin; k < end; ++k)
        {
          s.polygonSides[corner] = newEdge[s.polygonSides[k]]; // as in Compact
          s.polygonVertices[corner++] = newId[s.polygonVertices[k]];
        }
        s.polygonOffsets[kept + 1] = corner;
        s.polygonGenerators[kept] = s.polygonGenerators[f];
        s.polygonLambda[kept] = s.polygonLambda[f];
        if (angles)
          s.polygonAngle[kept] = s.polygonAngle[f];
        ++kept;
      }
      begin = end;
    }
    Truncate(s.polygonVertices, corner);
    Truncate(s.polygonSides, corner);
    Truncate(s.polygonOffsets, kept + 1);
    Truncate(s.polygonGenerators, kept);
    Truncate(s.polygonLambda, kept);
    Truncate(s.polygonAngle, angles ? kept : 0);
  }

private:
  /** Resizes down and gives the rest of the storage back (one array's copy at a time). */
  template<typename V>
  static void Truncate(V & v, std::size_t n)
  {
    v.resize(n);
    v.shrink_to_fit();
  }

  const VoronoiSkeleton & m_S;
  const double m_Threshold;
  const LargeArray<double> & m_PolygonScore;
  const LargeArray<double> & m_EdgeScore;
  /** While the collapses run, one word per polygon, and per edge and vertex the state a collapse
   * reads, in one cache line (separate arrays took a cache miss each). The word holds the Alive
   * and Queued bits, and the count in the bits below: an edge's uses by polygon sides, a
   * vertex's degree. */
  static constexpr std::uint32_t Alive = 1u << 31, Queued = 1u << 30;
  static std::uint32_t Count(std::uint32_t state) { return state & (Queued - 1); }
  /** An edge's or a vertex's word, and the exclusive or of the ids of what is alive on it: the
   * polygons on an edge's sides, once per side, or the edges at a vertex. When the count falls
   * to one, `others` is the id of the one left, without a list of them all (the lists took a
   * quarter of the pruning's time to build, and a cache miss each to read). */
  struct Incidences
  {
    std::uint32_t state;
    std::uint32_t others;
    void Add(std::uint32_t id)
    {
      ++state;
      others ^= id;
    }
    void Remove(std::uint32_t id)
    {
      --state;
      others ^= id;
    }
  };
  LargeArray<std::uint32_t> m_Polygon;
  LargeArray<Incidences> m_Edge, m_Vertex;
  /** Then the flags of what is left, for the compaction. */
  LargeArray<char> m_PolygonAlive, m_EdgeAlive, m_VertexAlive;
  using Queue = std::priority_queue<Entry, LargeArray<Entry>, std::greater<Entry>>;
  Queue m_Queue;
  LargeArray<Entry> * m_Seeds{ nullptr };
};
} // namespace

double DefaultPruningLambda(double voxelSize, double meanThickness)
{
  return std::max(MinimumLambdaInVoxels * voxelSize,
                  std::min(LambdaRootScale * std::sqrt(voxelSize), MeanThicknessShare * meanThickness));
}

VoronoiSkeleton PruneSkeleton(const VoronoiSkeleton & skeleton,
                              PruningScore score,
                              double threshold,
                              PruningStatistics * statistics,
                              std::vector<std::uint8_t> * keptVertices)
{
  PruningStatistics local;
  Pruning pruning(skeleton, score, threshold);
  pruning.Collapse(statistics ? *statistics : local);
  if (keptVertices)
    *keptVertices = pruning.KeptVertices();
  return pruning.Compact();
}

VoronoiSkeleton PruneSkeleton(VoronoiSkeleton && skeleton,
                              PruningScore score,
                              double threshold,
                              PruningStatistics * statistics,
                              std::vector<std::uint8_t> * keptVertices)
{
  PruningStatistics local;
  {
    Pruning pruning(skeleton, score, threshold);
    pruning.Collapse(statistics ? *statistics : local);
    if (keptVertices)
      *keptVertices = pruning.KeptVertices();
    pruning.CompactInPlace(skeleton);
  }
  return std::move(skeleton);
}
} // namespace dciso
