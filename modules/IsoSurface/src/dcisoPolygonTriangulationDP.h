#ifndef dcisoPolygonTriangulationDP_h
#define dcisoPolygonTriangulationDP_h

// Internal: the O(k^3) dynamic programme over the chords of a polygon of k <= 12 vertices.

#include "dcisoLoopTriangulation.h"

#include <array>
#include <limits>

namespace dciso
{
/** Verdict of a candidate triangle: unusable, usable through an exact tie, or strictly usable. */
enum class TriangleVerdict : std::uint8_t
{
  Invalid,
  Tie,
  Strict
};

/** Finds a triangulation of the polygon 0..k-1 whose triangles all pass `verdict(i, j, m)`
 * (i < j < m), with the fewest ties; among equals, the smallest apex wins. Returns false if none.
 * Triangles are written as (i, j, m) with i < j < m, i.e. in the polygon's orientation. */
template <typename TVerdict>
bool
TriangulatePolygonByChords(int k, TVerdict && verdict, LoopTriangle * triangles, int & ties)
{
  constexpr int N = MaximumLoopSize;
  constexpr int Unreachable = std::numeric_limits<int>::max() / 4;
  std::array<std::array<int, N>, N> cost{};
  std::array<std::array<int, N>, N> apex{};
  for (int i = 0; i + 1 < k; ++i)
  {
    cost[i][i + 1] = 0;
  }
  for (int length = 2; length < k; ++length)
  {
    for (int i = 0; i + length < k; ++i)
    {
      const int j = i + length;
      cost[i][j] = Unreachable;
      apex[i][j] = -1;
      for (int m = i + 1; m < j; ++m)
      {
        if (cost[i][m] >= Unreachable || cost[m][j] >= Unreachable)
        {
          continue;
        }
        const TriangleVerdict v = verdict(i, m, j);
        if (v == TriangleVerdict::Invalid)
        {
          continue;
        }
        const int c = cost[i][m] + cost[m][j] + (v == TriangleVerdict::Tie ? 1 : 0);
        if (c < cost[i][j])
        {
          cost[i][j] = c;
          apex[i][j] = m;
        }
      }
    }
  }
  if (cost[0][k - 1] >= Unreachable)
  {
    return false;
  }
  ties = cost[0][k - 1];
  // Unfold the chosen chords.
  std::array<std::array<int, 2>, N> stack;
  int                               top = 0;
  int                               written = 0;
  stack[top++] = { 0, k - 1 };
  while (top > 0)
  {
    const auto [i, j] = stack[--top];
    if (j - i < 2)
    {
      continue;
    }
    const int m = apex[i][j];
    triangles[written++] = { static_cast<std::uint8_t>(i), static_cast<std::uint8_t>(m), static_cast<std::uint8_t>(j) };
    stack[top++] = { i, m };
    stack[top++] = { m, j };
  }
  return true;
}

} // namespace dciso

#endif
