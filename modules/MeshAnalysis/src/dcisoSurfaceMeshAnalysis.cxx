#include "dcisoSurfaceMeshAnalysis.h"

#include "dcisoDisjointSets.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace dciso
{

std::string SurfaceMeshReport::Summary() const
{
  std::ostringstream out;
  bool first = true;
  auto add = [&](std::size_t n, const char * what)
  {
    if (n > 0)
    {
      out << (first ? "" : ", ") << n << " " << what;
      first = false;
    }
  };
  add(boundaryEdges, "boundary edges");
  add(nonManifoldEdges, "non-manifold edges");
  add(misorientedEdges, "misoriented edges");
  add(nonManifoldVertices, "non-manifold vertices");
  add(degenerateTriangles, "degenerate triangles");
  add(duplicatePoints, "duplicate points");
  if (first)
  {
    out << "closed oriented 2-manifold";
  }
  return out.str();
}

SurfaceMeshReport AnalyzeSurfaceMesh(const std::vector<double> & points, const std::vector<std::uint32_t> & triangles)
{
  if (points.size() % 3 != 0 || triangles.size() % 3 != 0)
  {
    throw std::invalid_argument("points and triangles must come in triples");
  }
  SurfaceMeshReport report;
  const std::size_t nPoints = points.size() / 3;
  const std::size_t nTriangles = triangles.size() / 3;
  report.numberOfPoints = nPoints;
  report.numberOfTriangles = nTriangles;
  for (const std::uint32_t id : triangles)
  {
    if (id >= nPoints)
    {
      throw std::invalid_argument("a triangle refers to a point that does not exist");
    }
  }

  // Area, volume, degenerate triangles.
  for (std::size_t t = 0; t < nTriangles; ++t)
  {
    const std::uint32_t * v = &triangles[3 * t];
    const double * a = &points[3 * v[0]];
    const double * b = &points[3 * v[1]];
    const double * c = &points[3 * v[2]];
    const double u[3] = { b[0] - a[0], b[1] - a[1], b[2] - a[2] };
    const double w[3] = { c[0] - a[0], c[1] - a[1], c[2] - a[2] };
    const double n[3] = { u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0] };
    const double twiceArea = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    report.area += 0.5 * twiceArea;
    report.volume +=
      (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0])) /
      6.0;
    if (v[0] == v[1] || v[1] == v[2] || v[0] == v[2] || twiceArea == 0.0)
    {
      ++report.degenerateTriangles;
    }
  }

  // Per vertex v, its triangles (v, b, c) as link edges b -> c (a counting sort by vertex).
  std::vector<std::uint32_t> offsets(nPoints + 1, 0);
  for (const std::uint32_t id : triangles)
  {
    ++offsets[id + 1];
  }
  std::partial_sum(offsets.begin(), offsets.end(), offsets.begin());
  std::vector<std::array<std::uint32_t, 2>> link(triangles.size());
  {
    std::vector<std::uint32_t> fill(offsets.begin(), offsets.end() - 1);
    for (std::size_t t = 0; t < nTriangles; ++t)
    {
      for (int k = 0; k < 3; ++k)
      {
        const std::uint32_t v = triangles[3 * t + k];
        link[fill[v]++] = { triangles[3 * t + (k + 1) % 3], triangles[3 * t + (k + 2) % 3] };
      }
    }
  }
  // Every triangle on an edge {v, w} (v <= w) has v, so v's link edges give them all: (v, w, c)
  // has the half-edge v -> w, (v, b, w) the half-edge w -> v (a loop v -> v is counted once).
  std::vector<std::array<std::uint32_t, 2>> around; // (w, 0 for v -> w or 1 for w -> v)
  for (std::size_t v = 0; v < nPoints; ++v)
  {
    around.clear();
    for (std::uint32_t k = offsets[v]; k < offsets[v + 1]; ++k)
    {
      const auto [b, c] = link[k];
      if (b >= v)
      {
        around.push_back({ b, 0u });
      }
      if (c > v)
      {
        around.push_back({ c, 1u });
      }
    }
    std::sort(around.begin(), around.end());
    for (std::size_t i = 0; i < around.size();)
    {
      std::size_t j = i, forward = 0;
      for (; j < around.size() && around[j][0] == around[i][0]; ++j)
      {
        forward += around[j][1] == 0 ? 1 : 0;
      }
      const std::size_t count = j - i;
      ++report.numberOfEdges;
      if (count == 1)
      {
        ++report.boundaryEdges;
      }
      else if (count > 2)
      {
        ++report.nonManifoldEdges;
      }
      else if (forward != 1)
      {
        ++report.misorientedEdges;
      }
      i = j;
    }
  }

  // Vertex fans: a manifold vertex has its link edges forming exactly one cycle.
  for (std::size_t v = 0; v < nPoints; ++v)
  {
    const std::uint32_t begin = offsets[v], end = offsets[v + 1];
    if (begin == end)
    {
      continue;
    }
    ++report.numberOfReferencedPoints;
    const auto fan = link.begin() + begin, fanEnd = link.begin() + end;
    std::sort(fan, fanEnd);
    bool ok = true;
    for (auto it = fan + 1; it < fanEnd && ok; ++it)
    {
      ok = (*it)[0] != (*(it - 1))[0]; // each link vertex starts one link edge
    }
    if (ok)
    {
      // Walk the cycle from the first link edge; it must visit every link edge.
      const std::size_t size = end - begin;
      std::size_t steps = 0;
      std::uint32_t current = (*fan)[0];
      do
      {
        const auto it = std::lower_bound(fan, fanEnd, std::array<std::uint32_t, 2>{ current, 0u });
        if (it == fanEnd || (*it)[0] != current)
        {
          ok = false;
          break;
        }
        current = (*it)[1];
        ++steps;
      } while (current != (*fan)[0] && steps <= size);
      ok = ok && steps == size;
    }
    report.nonManifoldVertices += ok ? 0 : 1;
  }
  report.eulerCharacteristic = static_cast<long long>(report.numberOfReferencedPoints) -
                               static_cast<long long>(report.numberOfEdges) + static_cast<long long>(nTriangles);

  // Duplicate points: equal coordinates next to each other once sorted.
  std::vector<std::pair<std::array<double, 3>, std::uint32_t>> sorted(nPoints);
  for (std::size_t i = 0; i < nPoints; ++i)
  {
    sorted[i] = { { points[3 * i], points[3 * i + 1], points[3 * i + 2] }, std::uint32_t(i) };
  }
  std::sort(sorted.begin(), sorted.end());
  for (std::size_t i = 1; i < sorted.size(); ++i)
  {
    report.duplicatePoints += sorted[i].first == sorted[i - 1].first ? 1 : 0;
  }

  // Connected components of the triangles.
  DisjointSets sets(nPoints);
  for (std::size_t t = 0; t < nTriangles; ++t)
  {
    sets.Join(triangles[3 * t], triangles[3 * t + 1]);
    sets.Join(triangles[3 * t], triangles[3 * t + 2]);
  }
  for (std::size_t v = 0; v < nPoints; ++v)
  {
    if (offsets[v] != offsets[v + 1] && sets.Find(static_cast<std::uint32_t>(v)) == v)
    {
      ++report.connectedComponents;
    }
  }
  return report;
}

double WindingNumber(const std::vector<double> & points, const std::vector<std::uint32_t> & triangles, const double * q)
{
  constexpr double Pi = 3.14159265358979323846;
  double total = 0.0;
  for (std::size_t t = 0; t + 2 < triangles.size(); t += 3)
  {
    double v[3][3];
    double length[3];
    for (int k = 0; k < 3; ++k)
    {
      const double * p = &points[3 * triangles[t + k]];
      for (int i = 0; i < 3; ++i)
      {
        v[k][i] = p[i] - q[i];
      }
      length[k] = std::sqrt(v[k][0] * v[k][0] + v[k][1] * v[k][1] + v[k][2] * v[k][2]);
    }
    auto dot = [](const double * a, const double * b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
    // Van Oosterom and Strackee: tan(omega / 2) = a . (b x c) / (|a||b||c| + (a.b)|c| + (a.c)|b| + (b.c)|a|).
    const double triple = v[0][0] * (v[1][1] * v[2][2] - v[1][2] * v[2][1]) -
                          v[0][1] * (v[1][0] * v[2][2] - v[1][2] * v[2][0]) +
                          v[0][2] * (v[1][0] * v[2][1] - v[1][1] * v[2][0]);
    const double denominator = length[0] * length[1] * length[2] + dot(v[0], v[1]) * length[2] +
                               dot(v[0], v[2]) * length[1] + dot(v[1], v[2]) * length[0];
    total += 2.0 * std::atan2(triple, denominator);
  }
  return total / (4.0 * Pi);
}

std::vector<double> WindingNumbers(const std::vector<double> & points,
                                   const std::vector<std::uint32_t> & triangles,
                                   const std::vector<double> & queries)
{
  const std::size_t n = queries.size() / 3;
  std::vector<double> result(n);
  const unsigned workers = std::max(1u, std::thread::hardware_concurrency());
  std::vector<std::thread> threads;
  for (unsigned w = 0; w < workers; ++w)
  {
    threads.emplace_back(
      [&, w]
      {
        for (std::size_t i = w; i < n; i += workers)
        {
          result[i] = WindingNumber(points, triangles, &queries[3 * i]);
        }
      });
  }
  for (auto & thread : threads)
  {
    thread.join();
  }
  return result;
}

} // namespace dciso
