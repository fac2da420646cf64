#include "dcisoSurfaceMeshAnalysis.h"

#include <gtest/gtest.h>

namespace
{
// Unit cube as 12 outward triangles.
void MakeCube(std::vector<double> & points, std::vector<std::uint32_t> & triangles)
{
  points.clear();
  for (int i = 0; i < 8; ++i)
  {
    points.insert(points.end(), { double(i & 1), double((i >> 1) & 1), double((i >> 2) & 1) });
  }
  triangles = { 0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5 };
}
} // namespace

TEST(SurfaceMeshAnalysis, UnitCubeIsAClosedOrientedSphere)
{
  std::vector<double> p;
  std::vector<std::uint32_t> t;
  MakeCube(p, t);
  const auto r = dciso::AnalyzeSurfaceMesh(p, t);
  EXPECT_TRUE(r.IsClosedOrientedManifold()) << r.Summary();
  EXPECT_EQ(r.eulerCharacteristic, 2);
  EXPECT_NEAR(r.area, 6.0, 1e-12);
  EXPECT_NEAR(r.volume, 1.0, 1e-12);
  EXPECT_EQ(r.connectedComponents, 1u);
}

TEST(SurfaceMeshAnalysis, DetectsEveryDefect)
{
  std::vector<double> p;
  std::vector<std::uint32_t> t;
  MakeCube(p, t);
  auto flipped = t;
  std::swap(flipped[1], flipped[2]); // one triangle reversed
  const auto a = dciso::AnalyzeSurfaceMesh(p, flipped);
  EXPECT_EQ(a.misorientedEdges, 3u);
  EXPECT_FALSE(a.IsClosedOrientedManifold());

  auto open = t;
  open.resize(open.size() - 3);
  const auto b = dciso::AnalyzeSurfaceMesh(p, open);
  EXPECT_EQ(b.boundaryEdges, 3u);

  // Two cubes sharing only vertex 7 -> 8: a non-manifold vertex.
  auto p2 = p;
  auto t2 = t;
  for (int i = 0; i < 8; ++i)
  {
    p2.insert(p2.end(), { 1.0 + (i & 1), 1.0 + ((i >> 1) & 1), 1.0 + ((i >> 2) & 1) });
  }
  for (std::uint32_t id : t)
  {
    t2.push_back(id == 0 ? 7u : id + 8u);
  }
  const auto c = dciso::AnalyzeSurfaceMesh(p2, t2);
  EXPECT_EQ(c.nonManifoldVertices, 1u);
  EXPECT_EQ(c.duplicatePoints, 1u); // point 8 equals point 7 (unused copy)
  EXPECT_NEAR(c.volume, 2.0, 1e-12);

  auto degenerate = t;
  degenerate.insert(degenerate.end(), { 0, 1, 1 });
  const auto d = dciso::AnalyzeSurfaceMesh(p, degenerate);
  EXPECT_EQ(d.degenerateTriangles, 1u);
  // Edge 0-1 now has four triangles; the loop 1-1 has one.
  EXPECT_EQ(d.numberOfEdges, 19u);
  EXPECT_EQ(d.nonManifoldEdges, 1u);
  EXPECT_EQ(d.boundaryEdges, 1u);

  // A fin on edge 0-1: three triangles there, two new boundary edges.
  auto fin = t;
  auto pf = p;
  pf.insert(pf.end(), { 0.5, -1.0, 0.0 });
  fin.insert(fin.end(), { 0, 1, 8 });
  const auto e = dciso::AnalyzeSurfaceMesh(pf, fin);
  EXPECT_EQ(dciso::AnalyzeSurfaceMesh(p, t).numberOfEdges, 18u);
  EXPECT_EQ(e.numberOfEdges, 20u);
  EXPECT_EQ(e.nonManifoldEdges, 1u);
  EXPECT_EQ(e.boundaryEdges, 2u);
  EXPECT_EQ(e.misorientedEdges, 0u);
  EXPECT_EQ(e.eulerCharacteristic, 9 - 20 + 13);
}

TEST(SurfaceMeshAnalysis, WindingNumberIsOneInsideAndZeroOutside)
{
  std::vector<double> p;
  std::vector<std::uint32_t> t;
  MakeCube(p, t);
  const double inside[3] = { 0.5, 0.4, 0.3 }, outside[3] = { 1.5, 0.5, 0.5 }, near[3] = { 0.999, 0.5, 0.5 };
  EXPECT_NEAR(dciso::WindingNumber(p, t, inside), 1.0, 1e-12);
  EXPECT_NEAR(dciso::WindingNumber(p, t, outside), 0.0, 1e-12);
  EXPECT_NEAR(dciso::WindingNumber(p, t, near), 1.0, 1e-9);
  const auto many = dciso::WindingNumbers(p, t, { 0.5, 0.4, 0.3, 1.5, 0.5, 0.5 });
  EXPECT_NEAR(many[0], 1.0, 1e-12);
  EXPECT_NEAR(many[1], 0.0, 1e-12);
}
