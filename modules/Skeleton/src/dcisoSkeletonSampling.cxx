#include "dcisoSkeletonSampling.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dciso
{
namespace
{
using Point = std::array<double, 3>;
/** The most steps along a polygon's or an edge's side; the samples of a huge one thin out. */
constexpr int MaximumSteps = 256;

Point VertexAt(const VoronoiSkeleton & s, std::uint32_t v)
{
  return { s.points[3 * v], s.points[3 * v + 1], s.points[3 * v + 2] };
}

double Distance(const Point & a, const Point & b)
{
  return std::sqrt((a[0] - b[0]) * (a[0] - b[0]) + (a[1] - b[1]) * (a[1] - b[1]) + (a[2] - b[2]) * (a[2] - b[2]));
}

void SampleTriangle(const Point & a, const Point & b, const Point & c, double spacing, std::vector<Point> & out)
{
  const double longest = std::max({ Distance(a, b), Distance(b, c), Distance(a, c) });
  // Sliver cells have circumcentres far off: their huge polygons get at most MaximumSteps rows,
  // enough to see that they are far from anything.
  const int n = std::clamp(static_cast<int>(std::ceil(longest / spacing)), 1, MaximumSteps);
  for (int i = 0; i <= n; ++i)
  {
    for (int j = 0; i + j <= n; ++j)
    {
      const double u = double(i) / n, v = double(j) / n, w = 1.0 - u - v;
      out.push_back({ w * a[0] + u * b[0] + v * c[0], w * a[1] + u * b[1] + v * c[1], w * a[2] + u * b[2] + v * c[2] });
    }
  }
}
} // namespace

std::vector<std::array<double, 3>> SampleSkeleton(const VoronoiSkeleton & s, double spacing)
{
  std::vector<Point> out;
  for (std::uint32_t v = 0; v < s.NumberOfVertices(); ++v)
  {
    out.push_back(VertexAt(s, v));
  }
  for (const auto & e : s.edges)
  {
    const Point a = VertexAt(s, e[0]), b = VertexAt(s, e[1]);
    const int n = std::clamp(static_cast<int>(std::ceil(Distance(a, b) / spacing)), 1, MaximumSteps);
    for (int i = 1; i < n; ++i)
    {
      const double t = double(i) / n;
      out.push_back({ a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1]), a[2] + t * (b[2] - a[2]) });
    }
  }
  for (std::size_t f = 0; f < s.NumberOfPolygons(); ++f)
  {
    const std::uint64_t begin = s.polygonOffsets[f], end = s.polygonOffsets[f + 1];
    const Point first = VertexAt(s, s.polygonVertices[begin]);
    for (std::uint64_t k = begin + 1; k + 1 < end; ++k)
    {
      SampleTriangle(first, VertexAt(s, s.polygonVertices[k]), VertexAt(s, s.polygonVertices[k + 1]), spacing, out);
    }
  }
  return out;
}

PointSetDistance::PointSetDistance(const std::vector<std::array<double, 3>> & points, double cell)
  : m_Points(points)
  , m_Cell(cell)
{
  m_Low = { std::numeric_limits<std::int64_t>::max(),
            std::numeric_limits<std::int64_t>::max(),
            std::numeric_limits<std::int64_t>::max() };
  m_High = { std::numeric_limits<std::int64_t>::min(),
             std::numeric_limits<std::int64_t>::min(),
             std::numeric_limits<std::int64_t>::min() };
  for (std::uint32_t i = 0; i < points.size(); ++i)
  {
    std::array<std::int64_t, 3> c;
    for (int a = 0; a < 3; ++a)
    {
      c[a] = static_cast<std::int64_t>(std::floor(points[i][a] / m_Cell));
      m_Low[a] = std::min(m_Low[a], c[a]);
      m_High[a] = std::max(m_High[a], c[a]);
    }
    m_Buckets[Key(c[0], c[1], c[2])].push_back(i);
  }
}

std::int64_t PointSetDistance::Key(std::int64_t i, std::int64_t j, std::int64_t k) const
{
  return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
}

double PointSetDistance::Distance(const std::array<double, 3> & p) const
{
  double best = std::numeric_limits<double>::infinity();
  if (m_Points.empty())
  {
    return best;
  }
  auto distance = [&p](const std::array<double, 3> & q)
  { return std::sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2])); };
  // A small set far from p (a voxel peer's few skeleton voxels) is cheaper to scan than the rings
  // of buckets between them: 512 distances cost about as much as a ring of 8 buckets' hash lookups.
  constexpr std::size_t ScanBelow = 512;
  if (m_Points.size() < ScanBelow)
  {
    for (const auto & q : m_Points)
      best = std::min(best, distance(q));
    return best;
  }
  std::array<std::int64_t, 3> c;
  for (int a = 0; a < 3; ++a)
  {
    c[a] = static_cast<std::int64_t>(std::floor(p[a] / m_Cell));
  }
  // Rings of buckets around p, until the ring is farther than the best point found.
  const std::int64_t maxRing =
    std::max({ m_High[0] - m_Low[0], m_High[1] - m_Low[1], m_High[2] - m_Low[2] }) +
    std::max({ std::abs(c[0] - m_Low[0]), std::abs(c[1] - m_Low[1]), std::abs(c[2] - m_Low[2]) }) + 1;
  for (std::int64_t ring = 0; ring <= maxRing; ++ring)
  {
    if ((ring - 1) * m_Cell > best)
    {
      break;
    }
    for (std::int64_t i = c[0] - ring; i <= c[0] + ring; ++i)
    {
      for (std::int64_t j = c[1] - ring; j <= c[1] + ring; ++j)
      {
        // Only the shell of the ring: every k where i or j is on it, else its two ends, so that a
        // point far from a small set costs the shell's area per ring, not the cube's volume.
        const bool onShell = std::max(std::abs(i - c[0]), std::abs(j - c[1])) == ring;
        const std::int64_t step = onShell || ring == 0 ? 1 : 2 * ring;
        for (std::int64_t k = c[2] - ring; k <= c[2] + ring; k += step)
        {
          const auto found = m_Buckets.find(Key(i, j, k));
          if (found == m_Buckets.end())
          {
            continue;
          }
          for (const std::uint32_t id : found->second)
          {
            best = std::min(best, distance(m_Points[id]));
          }
        }
      }
    }
  }
  return best;
}
} // namespace dciso
