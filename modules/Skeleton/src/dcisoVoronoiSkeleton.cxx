#include "dcisoVoronoiSkeleton.h"

#include "dcisoDisjointSets.h"
#include "dcisoInnerCells.h"
#include "dcisoLargeArrayAllocator.h"
#include "dcisoVector3.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace dciso
{
namespace
{
constexpr double DegreesPerRadian = 180.0 / M_PI;

Vector3 At(const double * points, std::uint32_t id)
{
  return { points[3 * id], points[3 * id + 1], points[3 * id + 2] };
}

double Length(const Vector3 & v)
{
  return std::sqrt(Dot(v, v));
}

/** The widest of the angles a x b offered: compared by their cosines, then measured once, with
 * atan2 (acos loses half the digits near 0 and 180 degrees, where the skeleton's angles sit). */
class WidestAngle
{
public:
  void Offer(const Vector3 & x, const Vector3 & a, const Vector3 & b)
  {
    const Vector3 u = Subtract(a, x), w = Subtract(b, x);
    const double n = std::sqrt(Dot(u, u) * Dot(w, w));
    const double cosine = n > 0 ? Dot(u, w) / n : 1.0; // 0 degrees when x is a or b
    if (cosine < m_Cosine)
    {
      m_Cosine = cosine;
      m_U = u;
      m_W = w;
    }
  }
  double Degrees() const
  {
    return m_Cosine < 1.0 ? std::atan2(Length(Cross(m_U, m_W)), Dot(m_U, m_W)) * DegreesPerRadian : 0.0;
  }

private:
  double m_Cosine{ 1.0 };
  Vector3 m_U{}, m_W{};
};

/** The diameter of the smallest ball that holds the triangle: its longest edge when it is not
 * acute, else its circumdiameter. */
double SmallestBallDiameter(const Vector3 & p, const Vector3 & q, const Vector3 & r)
{
  const double a = Length(Subtract(q, r)), b = Length(Subtract(p, r)), c = Length(Subtract(p, q));
  const double longest = std::max({ a, b, c });
  const double rest = a * a + b * b + c * c - longest * longest;
  if (longest * longest >= rest)
  {
    return longest;
  }
  const double area2 = Length(Cross(Subtract(q, p), Subtract(r, p))); // twice the area
  return area2 > 0 ? a * b * c / area2 : longest;                     // 2R = abc / (2 area)
}

/** The local index (0 to 5) of the edge joining corners i and j of a cell. */
int LocalEdge(int i, int j)
{
  static constexpr int Table[4][4] = { { -1, 0, 1, 2 }, { 0, -1, 3, 4 }, { 1, 3, -1, 5 }, { 2, 4, 5, -1 } };
  return Table[i][j];
}

/** The cells around the Delaunay edge (a, b) of cell c0, in order, starting across the facet
 * opposite vertex `first`; true if all of them are inner. Every cell the walk reaches gets the
 * edge's bit in `walked`, so that each ring is walked once (from its smallest cell, the first the
 * caller reaches) or, if it is not all inner, at most once from each side of its outer cells. */
bool WalkInnerRing(const InnerCells & inner,
                   std::uint32_t c0,
                   std::uint32_t a,
                   std::uint32_t b,
                   std::uint32_t first,
                   std::vector<std::uint32_t> & ring,
                   LargeArray<std::uint8_t> & walked)
{
  const auto & v = inner.cells.vertices;
  const auto & n = inner.cells.neighbours;
  ring.clear();
  std::uint32_t cell = c0, opposite = first;
  do
  {
    ring.push_back(cell);
    int local = 0, other = -1, ia = 0, ib = 0;
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t w = v[4 * cell + k];
      ia = w == a ? k : ia;
      ib = w == b ? k : ib;
      if (w == opposite)
      {
        local = k;
      }
      else if (w != a && w != b)
      {
        other = k;
      }
    }
    walked[cell] |= std::uint8_t(1u << LocalEdge(ia, ib));
    const std::uint32_t next = n[4 * cell + local];
    if (!inner.IsInner(next))
    {
      return false;
    }
    opposite = v[4 * cell + other];
    cell = next;
  } while (cell != c0);
  return true;
}
} // namespace

long long VoronoiSkeleton::EdgeId(std::uint32_t a, std::uint32_t b) const
{
  const std::array<std::uint32_t, 2> e{ std::min(a, b), std::max(a, b) };
  const auto it = std::lower_bound(edges.begin(), edges.end(), e);
  return it != edges.end() && *it == e ? it - edges.begin() : -1;
}

void VoronoiSkeleton::IndexPolygonSides()
{
  // The edges are sorted by their pair: those whose smaller vertex is a are
  // edges[first[a] .. first[a + 1]).
  LargeArray<std::uint64_t> first(NumberOfVertices() + 1, 0);
  for (const auto & e : edges)
  {
    ++first[e[0] + 1];
  }
  for (std::size_t v = 0; v < NumberOfVertices(); ++v)
  {
    first[v + 1] += first[v];
  }
  polygonSides.resize(polygonVertices.size());
  for (std::uint32_t f = 0; f < NumberOfPolygons(); ++f)
  {
    const std::uint64_t begin = polygonOffsets[f], end = polygonOffsets[f + 1];
    for (std::uint64_t k = begin; k < end; ++k)
    {
      const std::uint32_t a = polygonVertices[k], b = polygonVertices[k + 1 < end ? k + 1 : begin];
      const std::uint32_t low = std::min(a, b), high = std::max(a, b);
      std::uint64_t e = first[low];
      while (e < first[low + 1] && edges[e][1] != high)
      {
        ++e;
      }
      if (e == first[low + 1])
      {
        throw std::logic_error("side " + std::to_string(k - begin) + " of skeleton polygon " + std::to_string(f) +
                               " is not a skeleton edge");
      }
      polygonSides[k] = static_cast<std::uint32_t>(e);
    }
  }
}

std::vector<char> VoronoiSkeleton::BoundingEdges() const
{
  std::vector<char> bounds(edges.size(), 0);
  for (const std::uint32_t e : polygonSides)
  {
    bounds[e] = 1;
  }
  return bounds;
}

std::size_t VoronoiSkeleton::NumberOfDanglingEdges() const
{
  const std::vector<char> bounds = BoundingEdges();
  return static_cast<std::size_t>(std::count(bounds.begin(), bounds.end(), 0));
}

namespace
{
/** The angle of edge e: the widest that two corners of its dual facet make from one of its ends. */
double EdgeAngle(const VoronoiSkeleton & s, std::uint32_t e, const double * surfacePoints)
{
  const auto & g = s.edgeGenerators[e];
  const Vector3 p = At(surfacePoints, g[0]), q = At(surfacePoints, g[1]), w = At(surfacePoints, g[2]);
  WidestAngle angle;
  for (const std::uint32_t end : s.edges[e])
  {
    const Vector3 x = At(s.points.data(), end);
    angle.Offer(x, p, q);
    angle.Offer(x, q, w);
    angle.Offer(x, p, w);
  }
  return angle.Degrees();
}

/** The angle of polygon f: the widest that its generators p and q make from one of its vertices. */
double PolygonAngle(const VoronoiSkeleton & s, std::uint32_t f, const double * surfacePoints)
{
  const Vector3 p = At(surfacePoints, s.polygonGenerators[f][0]), q = At(surfacePoints, s.polygonGenerators[f][1]);
  WidestAngle angle;
  for (std::uint64_t k = s.polygonOffsets[f]; k < s.polygonOffsets[f + 1]; ++k)
  {
    angle.Offer(At(s.points.data(), s.polygonVertices[k]), p, q);
  }
  return angle.Degrees();
}
} // namespace

void MeasureSkeletonAngles(VoronoiSkeleton & s, const double * surfacePoints)
{
  s.edgeAngle.resize(s.NumberOfEdges());
  for (std::uint32_t e = 0; e < s.NumberOfEdges(); ++e)
  {
    s.edgeAngle[e] = EdgeAngle(s, e, surfacePoints);
  }
  s.polygonAngle.resize(s.NumberOfPolygons());
  for (std::uint32_t f = 0; f < s.NumberOfPolygons(); ++f)
  {
    s.polygonAngle[f] = PolygonAngle(s, f, surfacePoints);
  }
}

VoronoiSkeleton BuildVoronoiSkeleton(const InnerCells & inner, const double * surfacePoints, SkeletonAngles angles)
{
  const DelaunayCells & cells = inner.cells;
  const std::size_t n = cells.NumberOfCells();
  // Cells with one circumsphere share one Voronoi vertex; so do neighbours whose circumcentres
  // round to the same doubles (nearly cospherical points, as integer data give), so that no edge
  // of the skeleton has length 0.
  DisjointSets groups(n);
  const auto & centres = cells.circumcentres;
  for (std::uint32_t c = 0; c < n; ++c)
  {
    for (int k = 0; inner.inner[c] && k < 4; ++k)
    {
      const std::uint32_t m = cells.neighbours[4 * c + k];
      if (!inner.IsInner(m))
      {
        continue;
      }
      const bool sameCentre = centres[3 * c] == centres[3 * m] && centres[3 * c + 1] == centres[3 * m + 1] &&
                              centres[3 * c + 2] == centres[3 * m + 2];
      if ((cells.cospherical[c] >> k & 1u) || sameCentre)
      {
        groups.Join(c, m);
      }
    }
  }
  // A group's vertex is its smallest cell's circumcentre: two groups joined by an edge can still
  // land on the same doubles. Contract such edges until none is left (an edge contraction keeps
  // the homotopy type).
  for (bool changed = true; changed;)
  {
    changed = false;
    for (std::uint32_t c = 0; c < n; ++c)
    {
      for (int k = 0; inner.inner[c] && k < 4; ++k)
      {
        const std::uint32_t m = cells.neighbours[4 * c + k];
        if (!inner.IsInner(m))
        {
          continue;
        }
        const std::uint32_t a = groups.Find(c), b = groups.Find(m);
        if (a != b && centres[3 * a] == centres[3 * b] && centres[3 * a + 1] == centres[3 * b + 1] &&
            centres[3 * a + 2] == centres[3 * b + 2])
        {
          groups.Join(a, b);
          changed = true;
        }
      }
    }
  }
  // Every array below is reserved at its size, counted first: grown by doubling, the largest ones
  // (the edges' records, the points) would hold up to three times that for a moment, at the
  // pipeline's peak.
  VoronoiSkeleton s;
  std::size_t groupCount = 0;
  for (std::uint32_t c = 0; c < n; ++c)
  {
    groupCount += inner.inner[c] && groups.Find(c) == c ? 1 : 0;
  }
  s.points.reserve(3 * groupCount);
  s.radii.reserve(groupCount);
  LargeArray<std::uint32_t> vertexOf(n, DelaunayCells::Infinite);
  for (std::uint32_t c = 0; c < n; ++c)
  {
    if (!inner.inner[c])
    {
      continue;
    }
    const std::uint32_t root = groups.Find(c);
    if (vertexOf[root] == DelaunayCells::Infinite)
    {
      vertexOf[root] = static_cast<std::uint32_t>(s.radii.size());
      const Vector3 centre{ cells.circumcentres[3 * c],
                            cells.circumcentres[3 * c + 1],
                            cells.circumcentres[3 * c + 2] };
      s.points.insert(s.points.end(), centre.begin(), centre.end());
      s.radii.push_back(Length(Subtract(centre, At(surfacePoints, cells.vertices[4 * c]))));
    }
    vertexOf[c] = vertexOf[root];
  }
  groups = DisjointSets(0);
  // Edges: dual to the facets between two inner cells with different vertices.
  struct EdgeRecord
  {
    std::array<std::uint32_t, 2> pair;
    std::array<std::uint32_t, 3> facet;
  };
  auto isEdge = [&](std::uint32_t c, std::uint32_t m)
  { return inner.IsInner(m) && c < m && vertexOf[c] != vertexOf[m]; };
  std::size_t recordCount = 0;
  for (std::uint32_t c = 0; c < n; ++c)
  {
    for (int k = 0; inner.inner[c] && k < 4; ++k)
    {
      recordCount += isEdge(c, cells.neighbours[4 * c + k]) ? 1 : 0;
    }
  }
  LargeArray<EdgeRecord> records;
  records.reserve(recordCount);
  for (std::uint32_t c = 0; c < n; ++c)
  {
    for (int k = 0; inner.inner[c] && k < 4; ++k)
    {
      const std::uint32_t m = cells.neighbours[4 * c + k];
      if (isEdge(c, m))
      {
        const std::uint32_t * v = &cells.vertices[4 * c];
        records.push_back({ { std::min(vertexOf[c], vertexOf[m]), std::max(vertexOf[c], vertexOf[m]) },
                            { v[(k + 1) % 4], v[(k + 2) % 4], v[(k + 3) % 4] } });
      }
    }
  }
  std::sort(records.begin(),
            records.end(),
            [](const EdgeRecord & x, const EdgeRecord & y)
            { return x.pair < y.pair || (x.pair == y.pair && x.facet < y.facet); });
  std::size_t edgeCount = 0;
  for (std::size_t i = 0; i < records.size(); ++i)
  {
    edgeCount += i == 0 || records[i].pair != records[i - 1].pair ? 1 : 0;
  }
  s.edges.reserve(edgeCount);
  s.edgeGenerators.reserve(edgeCount);
  s.edgeLambda.reserve(edgeCount);
  for (std::size_t i = 0; i < records.size(); ++i)
  {
    if (i > 0 && records[i].pair == records[i - 1].pair)
    {
      continue;
    }
    const auto & r = records[i];
    s.edges.push_back(r.pair);
    s.edgeGenerators.push_back(r.facet);
    s.edgeLambda.push_back(SmallestBallDiameter(
      At(surfacePoints, r.facet[0]), At(surfacePoints, r.facet[1]), At(surfacePoints, r.facet[2])));
  }
  FreeStorage(records);
  // Polygons: dual to the Delaunay edges whose cells are all inner.
  std::vector<std::uint32_t> ring, polygon;
  LargeArray<std::uint8_t> walked(n, 0); // by cell: bit e, its local edge e has been walked
  for (std::uint32_t c = 0; c < n; ++c)
  {
    if (!inner.inner[c])
    {
      continue;
    }
    const std::uint32_t * v = &cells.vertices[4 * c];
    for (int i = 0; i < 4; ++i)
    {
      for (int j = i + 1; j < 4; ++j)
      {
        int k = 0;
        while (k == i || k == j)
        {
          ++k;
        }
        if ((walked[c] >> LocalEdge(i, j) & 1u) || !WalkInnerRing(inner, c, v[i], v[j], v[k], ring, walked))
        {
          continue;
        }
        polygon.clear();
        for (const std::uint32_t cell : ring)
        {
          if (polygon.empty() || polygon.back() != vertexOf[cell])
          {
            polygon.push_back(vertexOf[cell]);
          }
        }
        while (polygon.size() > 1 && polygon.back() == polygon.front())
        {
          polygon.pop_back();
        }
        if (polygon.size() < 3)
        {
          continue; // cospherical cells: the polygon collapsed onto an edge or a vertex
        }
        const std::uint32_t a = std::min(v[i], v[j]), b = std::max(v[i], v[j]);
        s.polygonVertices.insert(s.polygonVertices.end(), polygon.begin(), polygon.end());
        s.polygonOffsets.push_back(s.polygonVertices.size());
        s.polygonGenerators.push_back({ a, b });
        s.polygonLambda.push_back(Length(Subtract(At(surfacePoints, b), At(surfacePoints, a))));
      }
    }
  }
  s.IndexPolygonSides();
  if (angles == SkeletonAngles::Measured)
  {
    MeasureSkeletonAngles(s, surfacePoints);
  }
  return s;
}
} // namespace dciso
