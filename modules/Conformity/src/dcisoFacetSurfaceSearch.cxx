#include "dcisoFacetSurfaceSearch.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <numeric>
#include <unordered_map>
#include <utility>

namespace dciso
{
namespace
{
/** Union-find over 0 .. n-1. */
class Pieces
{
public:
  explicit Pieces(std::size_t n)
    : m_Parent(n)
  {
    std::iota(m_Parent.begin(), m_Parent.end(), 0);
  }
  int Root(int x)
  {
    while (m_Parent[x] != x)
    {
      x = m_Parent[x] = m_Parent[m_Parent[x]];
    }
    return x;
  }
  void Join(int a, int b) { m_Parent[Root(a)] = Root(b); }

private:
  std::vector<int> m_Parent;
};

class Search
{
public:
  Search(const FacetSurfaceProblem & problem, const FacetQuery & delaunay, std::size_t nodeLimit)
    : m_Problem(problem)
    , m_Delaunay(delaunay)
    , m_N(problem.vertices.size())
    , m_NodesLeft(nodeLimit)
    , m_Boundary(m_N * m_N, 0)
    , m_Used(m_N * m_N, 0)
    , m_TriangleUsed(m_N * m_N * m_N, 0)
    , m_Touched(m_N, 0)
    , m_AroundStart(m_N * m_N, -1)
    , m_RingStart(m_N * m_N, -1)
    , m_OpenCount(m_N, 0)
  {
    for (const auto & [u, v] : problem.boundary)
    {
      const int a = Local(u), b = Local(v);
      if (a < 0 || b < 0)
      {
        m_Valid = false;
        return;
      }
      m_Boundary[a * m_N + b] = 1;
      Open(a, b);
      m_Touched[a] = m_Touched[b] = 1;
    }
    for (const auto & [u, v] : problem.boundary)
    {
      m_OneSidedBoundary += m_Boundary[Local(v) * m_N + Local(u)] ? 0 : 1;
    }
    for (const auto & t : problem.preferred)
    {
      const int a = Local(t[0]), b = Local(t[1]), c = Local(t[2]);
      if (a >= 0 && b >= 0 && c >= 0)
      {
        m_Preferred.push_back(TripleIndex(a, b, c));
      }
    }
    std::sort(m_Preferred.begin(), m_Preferred.end());
    for (const auto & [u, v] : problem.forbidden)
    {
      const int a = Local(u), b = Local(v);
      if (a >= 0 && b >= 0 && !IsBoundary(a, b))
      {
        m_Used[a * m_N + b] = m_Used[b * m_N + a] = 1;
      }
    }
  }

  std::size_t NodesLeft() const { return m_NodesLeft; }

  /** The edges this search asked the triangulation about, in the order it asked them, and their
   * answers (the problem's vertices w, as local ids, each edge's ended by -1). */
  const std::vector<std::pair<int, int>> & Asked() const { return m_Asked; }
  const std::vector<int> & Answers() const { return m_Ring; }

  /** Asks the triangulation the edges `asked`, in order: true if it answers each as `answers` says
   * (then a search would make the nodes it made), false at the first answer that differs. */
  bool AnswersAsBefore(const std::vector<std::pair<int, int>> & asked, const std::vector<int> & answers)
  {
    for (const auto & [a, b] : asked)
    {
      const std::size_t start = FacetRing(a, b);
      if (m_Ring.size() > answers.size() ||
          !std::equal(m_Ring.begin() + std::ptrdiff_t(start), m_Ring.end(), answers.begin() + std::ptrdiff_t(start)))
      {
        return false;
      }
    }
    return m_Valid && m_Ring.size() == answers.size();
  }

  bool Run(std::vector<std::array<std::uint32_t, 3>> & triangles)
  {
    if (!m_Valid)
    {
      return false;
    }
    // With preferred triangles: a limited discrepancy search first, which leaves the preferred
    // order at no more than 0, 1, 2, ... choices (a failed search leaves the state as it was).
    bool found = false;
    for (int d = 0; !m_Preferred.empty() && !found && d <= 16 && m_NodesLeft > 0; ++d)
    {
      m_Discrepancies = d;
      found = Extend();
    }
    m_Discrepancies = -1;
    if (!found && !Extend())
    {
      return false;
    }
    triangles.clear();
    for (const auto & t : m_Triangles)
    {
      triangles.push_back({ m_Problem.vertices[t[0]], m_Problem.vertices[t[1]], m_Problem.vertices[t[2]] });
    }
    return true;
  }

private:
  int Local(std::uint32_t id) const
  {
    const auto it = std::find(m_Problem.vertices.begin(), m_Problem.vertices.end(), id);
    return it == m_Problem.vertices.end() ? -1 : int(it - m_Problem.vertices.begin());
  }

  bool IsBoundary(int a, int b) const { return m_Boundary[a * m_N + b] || m_Boundary[b * m_N + a]; }

  /** The vertices w of the problem, in increasing order and ended by -1, that make a Delaunay
   * facet (a, b, w): where they start in m_Ring, found once per edge. One walk around the edge
   * answers for every w; a query per w walked around a vertex each time (a noisy anisotropic
   * bone's surface took 40 s that way, 30 s this way). */
  std::size_t FacetRing(int a, int b)
  {
    std::int64_t & start = m_RingStart[std::min(a, b) * m_N + std::max(a, b)];
    if (start < 0)
    {
      m_Asked.emplace_back(a, b);
      start = static_cast<std::int64_t>(m_Ring.size());
      m_Delaunay.FacetsOnEdge(m_Problem.vertices[a], m_Problem.vertices[b], m_Thirds);
      const std::size_t first = m_Ring.size();
      for (const std::uint32_t id : m_Thirds)
      {
        const int w = Local(id);
        if (w >= 0)
        {
          m_Ring.push_back(w);
        }
      }
      std::sort(m_Ring.begin() + std::ptrdiff_t(first), m_Ring.end());
      m_Ring.push_back(-1);
    }
    return static_cast<std::size_t>(start);
  }

  int TripleIndex(int a, int b, int c) const
  {
    if (a > b)
    {
      std::swap(a, b);
    }
    if (b > c)
    {
      std::swap(b, c);
    }
    if (a > b)
    {
      std::swap(a, b);
    }
    return (a * int(m_N) + b) * int(m_N) + c;
  }

  /** May a triangle ever traverse a -> b, whatever else the surface holds? Not against a boundary
   * edge, not on a cube face. (Whether it may now is this and a -> b not used yet: not twice, not
   * on a forbidden edge.) */
  bool MayEverTraverse(int a, int b) const
  {
    if (IsBoundary(a, b))
    {
      return m_Boundary[a * m_N + b] != 0;
    }
    return (m_Problem.faces[a] & m_Problem.faces[b]) == 0;
  }

  /** Where the vertices w that may ever close a -> b (b -> w and w -> a allowed, (a, b, w) a
   * Delaunay facet) start in m_Around, in increasing order and ended by -1: found once per half-edge.
   * The search looks at every open half-edge of every node; scanning all the problem's vertices
   * each time was 62 % of a noisy anisotropic bone's profile (the merges' 200,000 nodes of up to 64
   * vertices), where a half-edge has a handful of facets. */
  std::size_t FacetsAround(int a, int b)
  {
    std::int64_t & start = m_AroundStart[a * m_N + b];
    if (start < 0)
    {
      start = static_cast<std::int64_t>(m_Around.size());
      for (std::size_t k = FacetRing(a, b); m_Ring[k] >= 0; ++k)
      {
        const int w = m_Ring[k];
        if (MayEverTraverse(b, w) && MayEverTraverse(w, a))
        {
          m_Around.push_back(w);
        }
      }
      m_Around.push_back(-1);
    }
    return static_cast<std::size_t>(start);
  }

  /** The vertices w that may close a -> b now, in increasing order; stops at `limit` of them (the
   * search only needs to know that a half-edge has no fewer than the best so far). */
  void Candidates(int a, int b, std::vector<int> & out, std::size_t limit = SIZE_MAX)
  {
    out.clear();
    for (std::size_t k = FacetsAround(a, b); m_Around[k] >= 0 && out.size() < limit; ++k)
    {
      // m_Around holds only the w that MayEverTraverse allows both ways: what is left to ask is
      // whether the search has used b -> w or w -> a (a forbidden edge counts as used).
      const int w = m_Around[k];
      if (!m_Used[b * m_N + w] && !m_Used[w * m_N + a] && !Closed(w) && !m_TriangleUsed[TripleIndex(a, b, w)])
      {
        out.push_back(w);
      }
    }
  }

  /** The candidates of a -> b that close a preferred triangle first, each part in its order. */
  void PreferredFirst(int a, int b, std::vector<int> & candidates) const
  {
    if (!m_Preferred.empty())
    {
      std::stable_partition(
        candidates.begin(),
        candidates.end(),
        [&](int w) { return std::binary_search(m_Preferred.begin(), m_Preferred.end(), TripleIndex(a, b, w)); });
    }
  }

  /** Is w's fan closed: w has triangles (or lies on the boundary) but no open half-edge? Another
   * triangle at w would start a second fan. */
  bool Closed(int w) const { return m_Touched[w] && m_OpenCount[w] == 0; }

  void Open(int a, int b)
  {
    m_Open.emplace_back(a, b);
    ++m_OpenCount[a];
    ++m_OpenCount[b];
  }

  /** Puts back a copy of m_Open taken earlier, with the counts of open half-edges at each vertex. */
  void RestoreOpen(const std::vector<std::pair<int, int>> & open)
  {
    for (const auto & [x, y] : m_Open)
    {
      --m_OpenCount[x];
      --m_OpenCount[y];
    }
    m_Open = open;
    for (const auto & [x, y] : m_Open)
    {
      ++m_OpenCount[x];
      ++m_OpenCount[y];
    }
  }

  void Use(int a, int b, int c, char value)
  {
    m_Used[a * m_N + b] = value;
    m_Used[b * m_N + c] = value;
    m_Used[c * m_N + a] = value;
    m_TriangleUsed[TripleIndex(a, b, c)] = value;
  }

  /** The open half-edges after triangle (a, b, c) is added: those it traverses are closed, and
   * the twins of its new interior half-edges are opened. */
  void UpdateOpen(int a, int b, int c)
  {
    for (const auto & [x, y] : { std::pair<int, int>{ a, b }, { b, c }, { c, a } })
    {
      const auto it = std::find(m_Open.begin(), m_Open.end(), std::pair<int, int>{ x, y });
      if (it != m_Open.end())
      {
        --m_OpenCount[x];
        --m_OpenCount[y];
        m_Open.erase(it);
      }
      else if (!IsBoundary(x, y))
      {
        Open(y, x);
      }
    }
  }

  bool Extend()
  {
    if (m_NodesLeft == 0)
    {
      return false;
    }
    --m_NodesLeft;
    if (m_Open.empty())
    {
      return Complete();
    }
    // The most constrained open half-edge first. Each depth keeps its lists, so that a node
    // allocates nothing (the merges make up to 200,000 nodes).
    const std::size_t depth = m_Triangles.size();
    while (m_BestByDepth.size() <= depth)
    {
      m_BestByDepth.emplace_back();
      m_OpenByDepth.emplace_back();
    }
    std::vector<int> & best = m_BestByDepth[depth];
    std::vector<int> & candidates = m_Candidates;
    best.clear();
    std::pair<int, int> bestEdge{ -1, -1 };
    for (const auto & [a, b] : m_Open)
    {
      Candidates(a, b, candidates, bestEdge.first < 0 ? SIZE_MAX : best.size());
      if (bestEdge.first < 0 || candidates.size() < best.size())
      {
        bestEdge = { a, b };
        best.swap(candidates);
        if (best.empty())
        {
          return false;
        }
      }
    }
    const auto [a, b] = bestEdge;
    PreferredFirst(a, b, best);
    std::vector<std::pair<int, int>> & open = m_OpenByDepth[depth];
    open = m_Open;
    for (std::size_t k = 0; k < best.size(); ++k)
    {
      const int w = best[k];
      if (k > 0 && m_Discrepancies == 0)
      {
        return false;
      }
      m_Discrepancies -= (k > 0 && m_Discrepancies > 0) ? 1 : 0;
      const char touched = m_Touched[w];
      m_Touched[w] = 1;
      m_Triangles.push_back({ a, b, w });
      Use(a, b, w, 1);
      UpdateOpen(a, b, w);
      if (Extend())
      {
        return true;
      }
      RestoreOpen(open);
      Use(a, b, w, 0);
      m_Triangles.pop_back();
      m_Touched[w] = touched;
      m_Discrepancies += (k > 0 && m_Discrepancies >= 0) ? 1 : 0;
    }
    return false;
  }

  /** Every vertex used, each link one cycle or one path, one piece, and the Euler characteristic
   * asked for (the forbidden edges are marked used but are in no triangle). */
  bool Complete() const
  {
    // With no half-edge open, each boundary edge is in one triangle (both sides of an edge on the
    // boundary twice, in two) and each other edge in two:
    // E = B + (3F - B) / 2, and the Euler characteristic needs no walk. It is asked first: on a
    // noisy anisotropic bone the search closed 5.6 M surfaces, most in several pieces or without
    // some vertex, and 96.6 % of them had the wrong characteristic.
    const long faces = long(m_Triangles.size()), boundary = long(m_OneSidedBoundary);
    if (long(m_N) - (boundary + (3 * faces - boundary) / 2) + faces != m_Problem.eulerCharacteristic)
    {
      return false;
    }
    Pieces pieces(m_N);
    for (const auto & t : m_Triangles)
    {
      for (int k = 0; k < 3; ++k)
      {
        pieces.Join(t[k], t[(k + 1) % 3]);
      }
    }
    for (int v = 1; v < int(m_N); ++v)
    {
      if (pieces.Root(v) != pieces.Root(0))
      {
        return false;
      }
    }
    for (int v = 0; v < int(m_N); ++v)
    {
      // The link of v: the edges opposite v; connected iff a walk from one end covers them all.
      std::vector<std::array<int, 2>> link;
      for (const auto & t : m_Triangles)
      {
        for (int k = 0; k < 3; ++k)
        {
          if (t[k] == v)
          {
            link.push_back({ t[(k + 1) % 3], t[(k + 2) % 3] });
          }
        }
      }
      if (link.empty())
      {
        return false;
      }
      Pieces parts(m_N);
      std::vector<char> inLink(m_N, 0);
      for (const auto & e : link)
      {
        parts.Join(e[0], e[1]);
        inLink[e[0]] = inLink[e[1]] = 1;
      }
      int components = 0;
      for (int x = 0; x < int(m_N); ++x)
      {
        components += (inLink[x] && parts.Root(x) == x) ? 1 : 0;
      }
      if (components != 1)
      {
        return false;
      }
    }
    return true;
  }

  const FacetSurfaceProblem & m_Problem;
  const FacetQuery & m_Delaunay;
  const std::size_t m_N;
  std::size_t m_NodesLeft;
  bool m_Valid{ true };
  std::size_t m_OneSidedBoundary{ 0 };     // boundary half-edges whose twin is not on the boundary
  std::vector<char> m_Boundary;            // directed, a * n + b
  std::vector<char> m_Used;                // directed half-edges in a triangle
  std::vector<char> m_TriangleUsed;        // by sorted triple
  std::vector<char> m_Touched;             // on the boundary or in a triangle
  std::vector<std::int64_t> m_AroundStart; // directed, a * n + b: see FacetsAround, -1 not asked
  std::vector<int> m_Around;
  std::vector<std::int64_t> m_RingStart; // a * n + b, a < b: see FacetRing, -1 not asked
  std::vector<int> m_Ring;
  std::vector<std::pair<int, int>> m_Asked; // FacetRing's edges, in the order asked
  std::vector<std::uint32_t> m_Thirds;      // FacetsOnEdge's answer
  std::vector<int> m_Preferred;             // sorted triples, sorted
  int m_Discrepancies{ -1 };                // choices left that leave the preferred order (-1: no limit)
  /** Half-edges that still need a triangle: unused boundary edges, and the twins of interior
   * half-edges used once. */
  std::vector<std::pair<int, int>> m_Open;
  std::vector<int> m_OpenCount; // open half-edges at each vertex
  /** Extend's lists by depth (a deque: deeper ones never move shallower ones). */
  std::deque<std::vector<int>> m_BestByDepth;
  std::deque<std::vector<std::pair<int, int>>> m_OpenByDepth;
  std::vector<int> m_Candidates;
  std::vector<std::array<int, 3>> m_Triangles;
};
} // namespace

struct FacetSurfaceSearchMemo::Record
{
  FacetSurfaceProblem problem;
  std::size_t nodeLimit{ 0 };
  std::vector<std::pair<int, int>> asked;
  std::vector<int> answers;
  bool found{ false };
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::size_t nodes{ 0 };
};

namespace
{
bool SameProblem(const FacetSurfaceProblem & a, const FacetSurfaceProblem & b)
{
  return a.boundary == b.boundary && a.vertices == b.vertices && a.faces == b.faces && a.forbidden == b.forbidden &&
         a.preferred == b.preferred && a.eulerCharacteristic == b.eulerCharacteristic;
}

std::uint64_t Key(const FacetSurfaceProblem & problem, std::size_t nodeLimit)
{
  std::uint64_t h = 1469598103934665603ull; // FNV-1a over the problem's numbers
  const auto mix = [&](std::uint64_t x)
  {
    h ^= x;
    h *= 1099511628211ull;
  };
  mix(nodeLimit);
  mix(std::uint64_t(std::int64_t(problem.eulerCharacteristic)));
  for (const std::uint32_t v : problem.vertices)
    mix(v);
  for (const auto & [u, v] : problem.boundary)
    mix(std::uint64_t(u) << 32 | v);
  for (const auto & [u, v] : problem.forbidden)
    mix(std::uint64_t(u) << 32 | v);
  for (const std::uint8_t f : problem.faces)
    mix(f);
  for (const auto & t : problem.preferred)
    mix(std::uint64_t(t[0]) << 42 ^ std::uint64_t(t[1]) << 21 ^ t[2]);
  return h;
}
} // namespace

struct FacetSurfaceSearchMemo::Records
{
  std::unordered_map<std::uint64_t, Record> byKey;
};

FacetSurfaceSearchMemo::FacetSurfaceSearchMemo(std::size_t minimumNodes)
  : m_Records(std::make_unique<Records>())
  , m_MinimumNodes(minimumNodes)
{
}

FacetSurfaceSearchMemo::~FacetSurfaceSearchMemo() = default;

const FacetSurfaceSearchMemo::Record * FacetSurfaceSearchMemo::Find(const FacetSurfaceProblem & problem,
                                                                    std::size_t nodeLimit) const
{
  const auto it = m_Records->byKey.find(Key(problem, nodeLimit));
  return it != m_Records->byKey.end() && it->second.nodeLimit == nodeLimit && SameProblem(it->second.problem, problem)
           ? &it->second
           : nullptr;
}

void FacetSurfaceSearchMemo::Store(Record record)
{
  const FacetSurfaceProblem & p = record.problem;
  const std::size_t bytes = sizeof(Record) + p.boundary.size() * sizeof(p.boundary[0]) +
                            p.vertices.size() * (sizeof(p.vertices[0]) + 1) +
                            p.forbidden.size() * sizeof(p.forbidden[0]) + p.preferred.size() * sizeof(p.preferred[0]) +
                            record.asked.size() * sizeof(record.asked[0]) + record.answers.size() * sizeof(int) +
                            record.triangles.size() * sizeof(record.triangles[0]);
  if (m_Bytes + bytes > MaximumBytes)
  {
    m_Records->byKey.clear();
    m_Bytes = 0;
  }
  m_Bytes += bytes; // a record it replaces stays counted until the memo starts again
  const std::uint64_t key = Key(record.problem, record.nodeLimit);
  m_Records->byKey[key] = std::move(record);
}

bool FindFacetSurface(const FacetSurfaceProblem & problem,
                      const FacetQuery & delaunay,
                      std::vector<std::array<std::uint32_t, 3>> & triangles,
                      std::size_t nodeLimit,
                      std::size_t * nodesUsed,
                      FacetSurfaceSearchMemo * memo)
{
  const FacetSurfaceSearchMemo::Record * before = memo != nullptr ? memo->Find(problem, nodeLimit) : nullptr;
  if (before != nullptr && Search(problem, delaunay, nodeLimit).AnswersAsBefore(before->asked, before->answers))
  {
    if (before->found)
    {
      triangles = before->triangles;
    }
    if (nodesUsed != nullptr)
    {
      *nodesUsed = before->nodes;
    }
    memo->CountReplay(before->nodes);
    return before->found;
  }
  Search search(problem, delaunay, nodeLimit);
  const bool found = search.Run(triangles);
  const std::size_t nodes = nodeLimit - search.NodesLeft();
  if (nodesUsed != nullptr)
  {
    *nodesUsed = nodes;
  }
  if (memo != nullptr && nodes >= memo->RecordedFrom())
  {
    FacetSurfaceSearchMemo::Record record{ problem, nodeLimit, search.Asked(), search.Answers(), found, {}, nodes };
    if (found)
    {
      record.triangles = triangles;
    }
    memo->Store(std::move(record));
  }
  return found;
}

} // namespace dciso
