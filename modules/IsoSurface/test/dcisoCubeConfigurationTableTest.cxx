// The generated table against the rules it comes from, and its triangulations against a
// brute-force convex hull (docs/construction.md: each fat component's hull with its C-vertices), for all 256
// configurations x 4 pairs.
#include "dcisoCubeConfigurationTable.h"
#include "dcisoHullCube.h"
#include "dcisoIsoSurfaceExtractor.h"
#include "dcisoLoopTriangulation.h"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <bitset>
#include <random>
#include <set>
#include <vector>

using dciso::ConnectednessPair;
using dciso::CubeConfigurationTable;
using dciso::CubeEdges;
using dciso::LocalPoint;
using dciso::LoopTriangle;
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

namespace
{
bool Inner(unsigned configuration, int corner)
{
  return (configuration >> corner) & 1u;
}

bool HasCVertex(unsigned configuration, int edge)
{
  return Inner(configuration, CubeEdges()[edge].corner0) != Inner(configuration, CubeEdges()[edge].corner1);
}

using OrientedTriangle = std::array<int, 3>;

OrientedTriangle Canonical(int a, int b, int c)
{
  OrientedTriangle t{ a, b, c };
  while (t[0] != std::min({ a, b, c }))
  {
    std::rotate(t.begin(), t.begin() + 1, t.end());
  }
  return t;
}

bool Adjacent(int a, int b, int adjacency)
{
  const int differing = static_cast<int>(std::bitset<3>(unsigned(a ^ b)).count());
  return differing >= 1 && differing <= (adjacency == 6 ? 1 : adjacency == 18 ? 2 : 3);
}

/** Hull facets made only of C-vertices, over the hulls of each fat component and its C-vertices. */
std::set<OrientedTriangle> BruteForceHullFacets(unsigned configuration,
                                                ConnectednessPair pair,
                                                const std::array<LocalPoint, 12> & position)
{
  const bool innerIsFat = dciso::InnerIsFat(pair);
  const int adjacency = innerIsFat ? dciso::InnerAdjacency(pair) : dciso::OuterAdjacency(pair);
  auto fat = [&](int c) { return Inner(configuration, c) == innerIsFat; };
  // Components of fat corners.
  std::array<int, 8> component;
  component.fill(-1);
  int components = 0;
  for (int c = 0; c < 8; ++c)
  {
    if (!fat(c) || component[c] >= 0)
    {
      continue;
    }
    std::vector<int> stack{ c };
    component[c] = components;
    while (!stack.empty())
    {
      const int a = stack.back();
      stack.pop_back();
      for (int b = 0; b < 8; ++b)
      {
        if (fat(b) && component[b] < 0 && Adjacent(a, b, adjacency))
        {
          component[b] = components;
          stack.push_back(b);
        }
      }
    }
    ++components;
  }
  std::set<OrientedTriangle> facets;
  for (int f = 0; f < components; ++f)
  {
    // Points: ids 0..11 for C-vertices, 100 + c for corners.
    std::vector<std::pair<int, Kernel::Point_3>> points;
    std::vector<int> cVertices;
    for (int c = 0; c < 8; ++c)
    {
      if (component[c] == f)
      {
        points.push_back({ 100 + c, Kernel::Point_3(c & 1, (c >> 1) & 1, (c >> 2) & 1) });
      }
    }
    for (int e = 0; e < 12; ++e)
    {
      const auto & edge = CubeEdges()[e];
      if (HasCVertex(configuration, e) && (component[edge.corner0] == f || component[edge.corner1] == f))
      {
        points.push_back({ e, Kernel::Point_3(position[e][0], position[e][1], position[e][2]) });
        cVertices.push_back(e);
      }
    }
    auto pointOf = [&](int id)
    { return std::find_if(points.begin(), points.end(), [id](const auto & p) { return p.first == id; })->second; };
    for (std::size_t i = 0; i < cVertices.size(); ++i)
    {
      for (std::size_t j = i + 1; j < cVertices.size(); ++j)
      {
        for (std::size_t k = j + 1; k < cVertices.size(); ++k)
        {
          const int a = cVertices[i], b = cVertices[j], c = cVertices[k];
          int positive = 0, negative = 0, zero = 0;
          for (const auto & [id, p] : points)
          {
            if (id == a || id == b || id == c)
            {
              continue;
            }
            const auto o = CGAL::orientation(pointOf(a), pointOf(b), pointOf(c), p);
            positive += o == CGAL::POSITIVE;
            negative += o == CGAL::NEGATIVE;
            zero += o == CGAL::ZERO;
          }
          if (zero > 0 || (positive > 0 && negative > 0))
          {
            continue;
          }
          // Outward (towards the outer voxels): the hull lies behind when inner is fat, in front otherwise.
          const bool othersBehind = negative > 0 || positive == 0;
          const bool keepOrder = othersBehind == innerIsFat;
          facets.insert(keepOrder ? Canonical(a, b, c) : Canonical(a, c, b));
        }
      }
    }
  }
  return facets;
}
} // namespace

TEST(CubeConfigurationTable, LoopsFollowTheRules)
{
  for (const auto pair : dciso::AllConnectednessPairs)
  {
    const auto & table = CubeConfigurationTable::Get(pair);
    for (unsigned c = 0; c < 256; ++c)
    {
      const auto & conf = table[c];
      std::array<int, 12> seen{};
      int triangles = 0;
      for (int l = 0; l < conf.numberOfLoops; ++l)
      {
        const auto & loop = conf.loops[l];
        ASSERT_GE(loop.size, 3);
        triangles += loop.size - 2;
        for (int i = 0; i < loop.size; ++i)
        {
          ++seen[loop.edges[i]];
          // Consecutive C-vertices share a cube face: their edges have a common corner plane.
          EXPECT_TRUE(dciso::CubeEdgesShareAFace(loop.edges[i], loop.edges[(i + 1) % loop.size]))
            << "C-edge leaves its face";
        }
      }
      for (int e = 0; e < 12; ++e)
      {
        EXPECT_EQ(seen[e], HasCVertex(c, e) ? 1 : 0) << "configuration " << c << " edge " << e;
      }
      EXPECT_EQ(conf.numberOfTriangles, conf.tube ? 6 : triangles);
    }
  }
  // The tubes: exactly the opposite-corner pairs, only for (26,6) inner and (6,26) outer.
  int tubes[4] = { 0, 0, 0, 0 };
  for (int p = 0; p < 4; ++p)
  {
    for (unsigned c = 0; c < 256; ++c)
    {
      tubes[p] += CubeConfigurationTable::Get(dciso::AllConnectednessPairs[p])[c].tube;
    }
  }
  EXPECT_EQ(tubes[0], 0);
  EXPECT_EQ(tubes[1], 4);
  EXPECT_EQ(tubes[2], 0);
  EXPECT_EQ(tubes[3], 4);
  EXPECT_TRUE(CubeConfigurationTable::Get(ConnectednessPair::Pair26_6)[0x81].tube);
  EXPECT_TRUE(CubeConfigurationTable::Get(ConnectednessPair::Pair6_26)[0x7E].tube);
}

TEST(CubeConfigurationTable, FaceRuleDependsOnKappa)
{
  // Inner corners 0 and 3 share face z = 0 diagonally.
  const unsigned diagonal = (1u << 0) | (1u << 3);
  EXPECT_EQ(CubeConfigurationTable::Get(ConnectednessPair::Pair18_6)[diagonal].numberOfLoops, 1); // joined
  EXPECT_EQ(CubeConfigurationTable::Get(ConnectednessPair::Pair6_18)[diagonal].numberOfLoops, 2); // apart
  EXPECT_EQ(CubeConfigurationTable::Get(ConnectednessPair::Pair26_6)[0x81].numberOfLoops, 2);
}

TEST(CubeConfigurationTable, TriangulationsAreTheLocalConvexHullFacets)
{
  std::mt19937_64 random(20261214);
  std::uniform_real_distribution<double> t(0.02, 0.98);
  int compared = 0;
  for (const auto pair : dciso::AllConnectednessPairs)
  {
    const auto & table = CubeConfigurationTable::Get(pair);
    for (unsigned c = 1; c < 255; ++c)
    {
      const int trials = table[c].largestLoop >= 4 || table[c].tube ? 40 : 2;
      for (int trial = 0; trial < trials; ++trial)
      {
        std::array<LocalPoint, 12> position;
        for (int e = 0; e < 12; ++e)
        {
          const auto & edge = CubeEdges()[e];
          position[e] = { double(edge.corner0 & 1), double((edge.corner0 >> 1) & 1), double((edge.corner0 >> 2) & 1) };
          position[e][edge.axis] = t(random);
        }
        std::array<LoopTriangle, 12> triangles;
        const auto outcome = dciso::TriangulateCube(c, table, position.data(), triangles.data());
        ASSERT_EQ(outcome.failures, 0);
        ASSERT_EQ(outcome.ties, 0) << "random positions should be generic";
        std::set<OrientedTriangle> ours;
        for (int i = 0; i < outcome.numberOfTriangles; ++i)
        {
          ours.insert(Canonical(triangles[i][0], triangles[i][1], triangles[i][2]));
        }
        const auto expected = BruteForceHullFacets(c, pair, position);
        ASSERT_EQ(ours, expected) << "pair " << dciso::ToString(pair) << " configuration " << std::bitset<8>(c)
                                  << " trial " << trial;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 4 * 254);
}

TEST(LoopTriangulation, FilteredOrientationAgreesWithCgalIncludingTies)
{
  std::mt19937_64 random(99);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::uniform_int_distribution<int> coarse(0, 4);
  int zeros = 0;
  for (int trial = 0; trial < 200000; ++trial)
  {
    std::array<LocalPoint, 4> p;
    for (auto & q : p)
    {
      for (double & x : q)
      {
        // Half the trials on a coarse lattice (midpoints, ties), half generic, some nearly flat.
        x = trial % 2 ? coarse(random) * 0.25 : u(random);
      }
    }
    if (trial % 7 == 0)
    {
      // d nearly on the plane (a, b, c).
      const double s = u(random), r = u(random);
      for (int i = 0; i < 3; ++i)
      {
        p[3][i] = p[0][i] + s * (p[1][i] - p[0][i]) + r * (p[2][i] - p[0][i]) + (trial % 3 ? 0.0 : 1e-17);
      }
    }
    const int expected = static_cast<int>(CGAL::orientation(Kernel::Point_3(p[0][0], p[0][1], p[0][2]),
                                                            Kernel::Point_3(p[1][0], p[1][1], p[1][2]),
                                                            Kernel::Point_3(p[2][0], p[2][1], p[2][2]),
                                                            Kernel::Point_3(p[3][0], p[3][1], p[3][2])));
    ASSERT_EQ(dciso::Orientation(p[0], p[1], p[2], p[3]), expected) << "trial " << trial;
    zeros += expected == 0;
  }
  EXPECT_GT(zeros, 1000) << "the ties must be exercised";
}

TEST(HullCube, GivesTheTrianglesThatTheExtractorMakesForTheSameCube)
{
  // The per-cube benchmarks time TriangulateCubeOfValues: it must be the extractor's work. For
  // every configuration and pair, random corner values as a 2 x 2 x 2 image: the cube's triangles
  // (as C-vertex positions, identity geometry) are among the extractor's, which also closes the
  // surface against the outer voxels around the image.
  std::mt19937 random(7);
  std::uniform_real_distribution<double> magnitude(1.0, 100.0);
  for (const auto pair : dciso::AllConnectednessPairs)
  {
    const auto & table = CubeConfigurationTable::Get(pair);
    for (unsigned c = 1; c < 255; ++c)
    {
      std::array<double, 8> values;
      for (unsigned i = 0; i < 8; ++i)
      {
        values[i] = Inner(c, int(i)) ? magnitude(random) : -magnitude(random);
      }
      dciso::HullCube cube;
      dciso::TriangulateCubeOfValues(values, 0.0, table, cube);
      ASSERT_EQ(cube.configuration, c);
      ASSERT_EQ(cube.outcome.numberOfTriangles, table[c].numberOfTriangles);
      dciso::IsoSurfaceParameters p;
      p.level = 0.0;
      p.pair = pair;
      const auto mesh = dciso::ExtractIsoSurface<double>(values.data(), { 2, 2, 2 }, p, nullptr, nullptr);
      using Corner = std::array<double, 3>;
      auto sorted = [](std::array<Corner, 3> t)
      {
        std::rotate(t.begin(), std::min_element(t.begin(), t.end()), t.end());
        return t;
      };
      std::set<std::array<Corner, 3>> extracted;
      for (std::size_t t = 0; t < mesh.NumberOfTriangles(); ++t)
      {
        std::array<Corner, 3> corners;
        for (int k = 0; k < 3; ++k)
        {
          const double * q = &mesh.points[3 * mesh.triangles[3 * t + std::size_t(k)]];
          corners[std::size_t(k)] = { q[0], q[1], q[2] };
        }
        extracted.insert(sorted(corners));
      }
      for (int t = 0; t < cube.outcome.numberOfTriangles; ++t)
      {
        std::array<Corner, 3> corners;
        for (int k = 0; k < 3; ++k)
        {
          corners[std::size_t(k)] = cube.edgePoints[cube.triangles[std::size_t(t)][std::size_t(k)]];
        }
        EXPECT_EQ(extracted.count(sorted(corners)), 1u) << "configuration " << c << ", triangle " << t;
      }
    }
  }
}

TEST(IsoSurfaceExtractor, RefusesTheConformingModeWithoutTheConformityModulesStep)
{
  // This module knows no Delaunay triangulation: a conforming extraction without the step would
  // return the hull surface under the conforming mode's name.
  const std::vector<double> values{ 1, -1, -1, -1, -1, -1, -1, -1 };
  dciso::IsoSurfaceParameters p;
  p.mode = dciso::TriangulationMode::Conforming;
  EXPECT_THROW(dciso::ExtractIsoSurface<double>(values.data(), { 2, 2, 2 }, p, nullptr, nullptr),
               std::invalid_argument);
  p.mode = dciso::TriangulationMode::Hull;
  EXPECT_EQ(dciso::ExtractIsoSurface<double>(values.data(), { 2, 2, 2 }, p, nullptr, nullptr).NumberOfTriangles(), 8u);
}
