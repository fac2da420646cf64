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
template<typename TVerdict>
bool TriangulatePolygonByChords(int k, TVerdict && verdict, LoopTriangle * triangles, int & ties)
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
  int top = 0;
  int written = 0;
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

/** The tube of figure 1(d): a band of 6 triangles between loop A (vertices 0-2) and loop B
 * (vertices 3-5). A band is a closed path of rungs (a_i, b_j): an A-step adds the triangle
 * (a_i, a_i+1, b_j), a B-step the triangle (b_j-1, b_j, a_i), so that shared rungs are traversed
 * in opposite directions. Tries the 3 starting rungs at a_0 and the 14 interleaved step orders (of 20); keeps the band
 * whose triangles all pass `verdict(triangle)` with the fewest ties. Returns false if none. */
/** One step along a band: an A-step from rung (a_i, b_j) gives (a_i, a_i+1, b_j) and moves to
 * (a_i+1, b_j); a B-step gives (b_j-1, b_j, a_i) and moves to (a_i, b_j-1). */
inline LoopTriangle BandStep(bool aStep, int & i, int & j)
{
  if (aStep)
  {
    const LoopTriangle t{ std::uint8_t(i), std::uint8_t((i + 1) % 3), std::uint8_t(3 + j) };
    i = (i + 1) % 3;
    return t;
  }
  const int previous = (j + 2) % 3;
  const LoopTriangle t{ std::uint8_t(3 + previous), std::uint8_t(3 + j), std::uint8_t(i) };
  j = previous;
  return t;
}

template<typename TVerdict>
bool TriangulateBand(TVerdict && verdict, LoopTriangle * triangles, int & ties)
{
  int bestTies = 7;
  for (int startB = 0; startB < 3; ++startB)
  {
    for (unsigned steps = 0; steps < 64; ++steps)
    {
      // Three equal steps in a row come back to a rung: two cones pinched along one edge, not an
      // annulus. Only the interleaved orders make a band.
      const bool threeInARow = ((steps & 7u) == 7u) || ((steps & 14u) == 14u) || ((steps & 28u) == 28u) ||
                               ((steps & 56u) == 56u) || ((~steps & 7u) == 7u) || ((~steps & 14u) == 14u) ||
                               ((~steps & 28u) == 28u) || ((~steps & 56u) == 56u);
      if (__builtin_popcount(steps) != 3 || threeInARow)
      {
        continue;
      }
      std::array<LoopTriangle, 6> band;
      int i = 0, j = startB, bandTies = 0;
      bool valid = true;
      for (int s = 0; s < 6 && valid; ++s)
      {
        band[s] = BandStep(((steps >> s) & 1u) != 0, i, j);
        const TriangleVerdict v = verdict(band[s]);
        valid = v != TriangleVerdict::Invalid;
        bandTies += v == TriangleVerdict::Tie ? 1 : 0;
      }
      if (valid && bandTies < bestTies)
      {
        bestTies = bandTies;
        std::copy(band.begin(), band.end(), triangles);
      }
    }
  }
  if (bestTies > 6)
  {
    return false;
  }
  ties = bestTies;
  return true;
}

} // namespace dciso

#endif
