#include "dcisoCrossingTriangles.h"
#include "dcisoDelaunayTriangulation.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>

namespace
{
/** n points uniform in the unit cube (x, y, z each), from a 64-bit LCG: the same on every machine. */
std::vector<double> RandomPoints(std::size_t n, std::uint64_t state)
{
  std::vector<double> points(3 * n);
  for (double & x : points)
  {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    x = double(state >> 11) * (1.0 / 9007199254740992.0);
  }
  return points;
}
} // namespace

TEST(DelaunayTriangulation, ConvexHullFacetsAreFacetsAndADiagonalIsNot)
{
  // An octahedron slightly flattened on z: its 8 faces are Delaunay facets (hull facets always
  // are); the interior diagonal between the two poles is a Delaunay edge, the equatorial
  // diagonals are not.
  const std::vector<double> points{ 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0.9, 0, 0, -0.9 };
  const std::vector<std::uint32_t> faces{ 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5 };
  const auto dt = dciso::DelaunayTriangulation::Build(points.data(), 6);
  EXPECT_EQ(dt->NumberOfVertices(), 6u);
  const auto c = dciso::MeasureDelaunayConformity(*dt, faces);
  EXPECT_EQ(c.triangles, 8u);
  EXPECT_EQ(c.facets, 8u);
  EXPECT_EQ(c.edges, 12u);
  EXPECT_EQ(c.delaunayEdges, 12u);
  EXPECT_TRUE(dt->IsEdge(4, 5));
  EXPECT_FALSE(dt->IsEdge(0, 1));
  EXPECT_FALSE(dt->IsFacet(0, 1, 4));
  // A surface using the non-Delaunay diagonal (0, 1): its triangles are not facets.
  const std::vector<std::uint32_t> bad{ 0, 1, 4, 1, 0, 5 };
  const auto b = dciso::MeasureDelaunayConformity(points, bad);
  EXPECT_EQ(b.facets, 0u);
  EXPECT_NEAR(b.FacetShare(), 0.0, 0.0);
  EXPECT_EQ(b.edges, 5u);
  EXPECT_EQ(b.delaunayEdges, 4u);
  // A facet next to a triangle that is not: the edge they share is counted once, as an edge.
  const std::vector<std::uint32_t> mixed{ 0, 2, 4, 0, 4, 1 };
  const auto m = dciso::MeasureDelaunayConformity(*dt, mixed);
  EXPECT_EQ(m.facets, 1u);
  EXPECT_EQ(m.edges, 5u);
  EXPECT_EQ(m.delaunayEdges, 4u);
}

TEST(DelaunayTriangulation, RefusesDuplicatePoints)
{
  const std::vector<double> points{ 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 0, 0 };
  EXPECT_THROW(dciso::DelaunayTriangulation::Build(points.data(), 5), std::invalid_argument);
}

TEST(DelaunayTriangulation, ParallelInsertionBuildsTheSameTriangulation)
{
  // Above the 500 k threshold the parallel (TBB, lock grid) insertion runs; the Delaunay
  // triangulation of points in general position is unique, so both builds must agree.
  const std::size_t n = 520000;
  const std::vector<double> points = RandomPoints(n, 12345);
  const auto sequential = dciso::DelaunayTriangulation::Build(points.data(), n, false, 1);
  const auto parallel = dciso::DelaunayTriangulation::Build(points.data(), n, false, 2);
  EXPECT_EQ(sequential->NumberOfFiniteCells(), parallel->NumberOfFiniteCells());
  for (std::uint32_t v = 0; v < n; v += 997)
  {
    // The same neighbours in the same (id) order, whatever order the cells were built in.
    const auto a = sequential->Neighbours(v), b = parallel->Neighbours(v);
    ASSERT_TRUE(std::is_sorted(a.begin(), a.end())) << "vertex " << v;
    ASSERT_EQ(a, b) << "vertex " << v;
  }
}

TEST(DelaunayTriangulation, RemovalAndRenumberingGiveTheTriangulationOfTheRemainingPoints)
{
  const std::size_t n = 300;
  const std::vector<double> points = RandomPoints(n, 777);
  const auto dt = dciso::DelaunayTriangulation::Build(points.data(), n);
  const std::vector<std::uint32_t> removed{ 3, 100, 101, 299 };
  for (const std::uint32_t id : removed)
  {
    dt->Remove(id);
  }
  EXPECT_THROW(dt->Remove(100), std::invalid_argument);
  std::vector<double> kept;
  std::vector<std::uint32_t> newId(n, 0);
  std::uint32_t next = 0;
  for (std::uint32_t i = 0; i < n; ++i)
  {
    newId[i] = next;
    if (std::find(removed.begin(), removed.end(), i) == removed.end())
    {
      kept.insert(kept.end(), { points[3 * i], points[3 * i + 1], points[3 * i + 2] });
      ++next;
    }
  }
  dt->Renumber(newId);
  const auto fresh = dciso::DelaunayTriangulation::Build(kept.data(), next);
  ASSERT_EQ(dt->NumberOfVertices(), fresh->NumberOfVertices());
  EXPECT_EQ(dt->NumberOfFiniteCells(), fresh->NumberOfFiniteCells());
  for (std::uint32_t v = 0; v < next; ++v)
  {
    auto a = dt->Neighbours(v), b = fresh->Neighbours(v);
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    ASSERT_EQ(a, b) << "vertex " << v;
  }
  // A new point gets the next id.
  EXPECT_EQ(dt->Insert(2, 2, 2), next);
}

namespace
{
/** Every triangle (a, b, c) with b and c among a's Delaunay neighbours, for a in `vertices`: the
 * facets around them, and many non-facets. */
template<typename F>
void ForTrianglesAround(const dciso::DelaunayTriangulation & dt, const std::vector<std::uint32_t> & vertices, F && f)
{
  for (const std::uint32_t a : vertices)
  {
    const auto n = dt.Neighbours(a);
    for (std::size_t i = 0; i < n.size(); ++i)
    {
      for (std::size_t j = i + 1; j < n.size(); ++j)
      {
        f(a, n[i], n[j]);
      }
    }
  }
}

/** Does the bounding box of points a, b, c fit in a box of size `cell`? */
bool FitsIn(const std::vector<double> & points,
            const std::array<double, 3> & cell,
            std::uint32_t a,
            std::uint32_t b,
            std::uint32_t c)
{
  for (int axis = 0; axis < 3; ++axis)
  {
    const double x = points[3 * a + axis], y = points[3 * b + axis], z = points[3 * c + axis];
    if (std::max({ x, y, z }) - std::min({ x, y, z }) > cell[axis])
    {
      return false;
    }
  }
  return true;
}
} // namespace

TEST(DelaunayTriangulation, AnIndexOfTheSmallFacetsAnswersLikeCGALForAllTriangles)
{
  // Points spread over 6 x 6 x 6 cells of size (1, 0.5, 2): only facets that fit in one cell are
  // indexed; larger ones must still be found (by CGAL's walk), and non-facets refused.
  const std::size_t n = 2000;
  std::vector<double> points = RandomPoints(n, 4242);
  const std::array<double, 3> cell{ 1.0, 0.5, 2.0 };
  for (std::size_t i = 0; i < 3 * n; ++i)
  {
    points[i] *= 6 * cell[i % 3];
  }
  const auto indexed = dciso::DelaunayTriangulation::Build(points.data(), n, true, 1, cell.data());
  const auto plain = dciso::DelaunayTriangulation::Build(points.data(), n);
  std::vector<std::uint32_t> sample;
  for (std::uint32_t v = 0; v < n; v += 7)
  {
    sample.push_back(v);
  }
  std::size_t facets = 0, triangles = 0, small = 0;
  ForTrianglesAround(*plain,
                     sample,
                     [&](std::uint32_t a, std::uint32_t b, std::uint32_t c)
                     {
                       const bool expected = plain->IsFacet(a, b, c);
                       ASSERT_EQ(indexed->IsFacet(c, a, b), expected) << a << " " << b << " " << c;
                       if (FitsIn(points, cell, a, b, c))
                       {
                         ASSERT_EQ(indexed->IsFacetInIndexedExtent(b, a, c), expected) << a << " " << b << " " << c;
                         ++small;
                       }
                       facets += expected;
                       ++triangles;
                     });
  // Both kinds were asked about.
  EXPECT_GT(facets, 1000u);
  EXPECT_GT(triangles - facets, 1000u);
  EXPECT_GT(small, 1000u);

  // After insertions and removals the index answers only where nothing changed: the same
  // operations on both, then all triangles around the changes (and the sample) again.
  const std::vector<double> more = RandomPoints(40, 17);
  std::vector<std::uint32_t> touched;
  for (std::size_t q = 0; q < 40; ++q)
  {
    const double x = more[3 * q] * 6 * cell[0], y = more[3 * q + 1] * 6 * cell[1], z = more[3 * q + 2] * 6 * cell[2];
    const std::uint32_t id = indexed->Insert(x, y, z, std::uint32_t(q));
    ASSERT_EQ(plain->Insert(x, y, z), id);
    touched.push_back(id);
    if (q % 4 == 3)
    {
      indexed->RemoveLast();
      plain->RemoveLast();
      touched.pop_back();
    }
  }
  for (const std::uint32_t v : { 10u, 500u, 1999u })
  {
    const auto around = plain->Neighbours(v);
    touched.insert(touched.end(), around.begin(), around.end());
    indexed->Remove(v);
    plain->Remove(v);
  }
  touched.insert(touched.end(), sample.begin(), sample.end());
  touched.erase(
    std::remove_if(touched.begin(), touched.end(), [](std::uint32_t v) { return v == 10u || v == 500u || v == 1999u; }),
    touched.end());
  std::size_t checked = 0;
  ForTrianglesAround(*plain,
                     touched,
                     [&](std::uint32_t a, std::uint32_t b, std::uint32_t c)
                     {
                       const bool expected = plain->IsFacet(a, b, c);
                       ASSERT_EQ(indexed->IsFacet(b, c, a), expected) << a << " " << b << " " << c;
                       if (a < n && b < n && c < n &&
                           FitsIn(points, cell, a, b, c)) // inserted points are not in `points`
                       {
                         ASSERT_EQ(indexed->IsFacetInIndexedExtent(c, b, a), expected) << a << " " << b << " " << c;
                       }
                       ++checked;
                     });
  EXPECT_GT(checked, 10000u);

  // Once the index is freed, CGAL answers every query, the same way.
  indexed->ReleaseFacetIndex();
  std::size_t afterRelease = 0;
  ForTrianglesAround(*plain,
                     touched,
                     [&](std::uint32_t a, std::uint32_t b, std::uint32_t c)
                     {
                       const bool expected = plain->IsFacet(a, b, c);
                       ASSERT_EQ(indexed->IsFacet(c, a, b), expected) << a << " " << b << " " << c;
                       ASSERT_EQ(indexed->IsFacetInIndexedExtent(b, c, a), expected) << a << " " << b << " " << c;
                       afterRelease += expected;
                     });
  EXPECT_GT(afterRelease, 1000u);
}

TEST(DelaunayTriangulation, AConflictZoneHasTheFacetsOfTheInsertion)
{
  const std::size_t n = 400;
  const std::vector<double> points = RandomPoints(n, 99);
  const auto dt = dciso::DelaunayTriangulation::Build(points.data(), n);
  // Points inside the hull, and outside it (the zone then holds infinite cells).
  std::vector<double> queries = RandomPoints(30, 5);
  queries.insert(queries.end(), { 1.5, 0.5, 0.5, -0.2, -0.3, 0.1, 0.5, 0.5, 2.0 });
  std::size_t totalDestroyed = 0;
  for (std::size_t q = 0; q < queries.size() / 3; ++q)
  {
    const double x = queries[3 * q], y = queries[3 * q + 1], z = queries[3 * q + 2];
    const dciso::ConflictZone zone = dt->Conflicts(x, y, z, std::uint32_t(q));
    ASSERT_FALSE(zone.OnVertex());
    ASSERT_EQ(zone.PointId(), n);
    // The triangulation with the point, built afresh.
    std::vector<double> more(points);
    more.insert(more.end(), { x, y, z });
    const auto after = dciso::DelaunayTriangulation::Build(more.data(), n + 1);
    // The triangles around the point's neighbours, before and after: those it made or destroyed.
    std::vector<std::uint32_t> around = after->Neighbours(n);
    std::size_t made = 0, destroyed = 0;
    auto check = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c)
    {
      const bool expected = after->IsFacet(a, b, c);
      ASSERT_EQ(zone.IsFacet(a, b, c), expected) << a << " " << b << " " << c;
      made += (std::max({ a, b, c }) == n && expected) ? 1 : 0;
      destroyed += (std::max({ a, b, c }) < n && !expected && dt->IsFacet(a, b, c)) ? 1 : 0;
    };
    ForTrianglesAround(*dt, around, check);
    around.push_back(std::uint32_t(n));
    ForTrianglesAround(*after, around, check);
    EXPECT_GE(made, 3u);
    totalDestroyed += destroyed;
  }
  EXPECT_GT(totalDestroyed, 30u);
  EXPECT_TRUE(dt->Conflicts(points[30], points[31], points[32]).OnVertex());
  // Coplanar points: no 3D triangulation to ask.
  const std::vector<double> flat{ 0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0 };
  EXPECT_THROW(dciso::DelaunayTriangulation::Build(flat.data(), 4)->Conflicts(0.5, 0.5, 1), std::logic_error);
}

TEST(DelaunayTriangulation, EdgeRingsCountTheFacetsThatAConflictZoneWouldMakeAndTheEdgesItWouldDestroy)
{
  // EdgeRings walks the cells around each edge once and asks each zone about them: it must count
  // what ConflictZone::IsFacet answers (tested above against a fresh triangulation), and the edges
  // on which ConflictZone::FacetsOnEdge finds no facet (those a repair's try cannot use), for edges and
  // for pairs that are no edge, and again after the triangulation changed under it (an insertion,
  // then its removal), when the cells it walked are gone.
  const std::size_t n = 400;
  const std::vector<double> points = RandomPoints(n, 99);
  const auto dt = dciso::DelaunayTriangulation::Build(points.data(), n);
  std::vector<std::array<std::uint32_t, 2>> edges;
  for (std::uint32_t a = 0; a < 40; ++a)
  {
    for (const std::uint32_t b : dt->Neighbours(a))
    {
      edges.push_back({ a, b });
    }
    edges.push_back({ a, a + 200 }); // mostly no edge
  }
  const dciso::EdgeRings rings(*dt, edges);
  // Points anywhere, points beside vertex 0 (where the insertion below changes the cells), and
  // points at the middle of edges on the list (which destroy them).
  std::vector<double> queries = RandomPoints(20, 5);
  const std::vector<double> offsets = RandomPoints(7, 7);
  for (std::size_t k = 0; k < offsets.size(); ++k)
  {
    queries.push_back(points[k % 3] + 0.05 * (offsets[k] - 0.5));
  }
  for (std::size_t e = 0; e < edges.size(); e += 37)
  {
    for (int k = 0; k < 3; ++k)
    {
      queries.push_back(0.5 * (points[3 * edges[e][0] + k] + points[3 * edges[e][1] + k]) + 1e-4 * k);
    }
  }
  std::size_t facets = 0, edgesLost = 0;
  auto compare = [&](const char * when)
  {
    for (std::size_t q = 0; q < queries.size() / 3; ++q)
    {
      const dciso::ConflictZone zone = dt->Conflicts(queries[3 * q], queries[3 * q + 1], queries[3 * q + 2], 0);
      ASSERT_FALSE(zone.OnVertex());
      std::vector<std::size_t> expected(edges.size(), 0), counted(edges.size(), 0);
      // The edges that are no edge of the triangulation with the point: no facet on them.
      std::size_t lost = 0;
      std::vector<std::uint32_t> thirds;
      for (std::size_t e = 0; e < edges.size(); ++e)
      {
        expected[e] = zone.IsFacet(edges[e][0], edges[e][1], zone.PointId()) ? 1 : 0;
        facets += expected[e];
        zone.FacetsOnEdge(edges[e][0], edges[e][1], thirds);
        lost += thirds.empty() ? 1 : 0;
        edgesLost += thirds.empty() && dt->IsEdge(edges[e][0], edges[e][1]) ? 1 : 0;
      }
      EXPECT_EQ(rings.CountFacetsWithPoint(zone, counted), lost) << when << ", query " << q;
      EXPECT_EQ(counted, expected) << when << ", query " << q;
    }
  };
  compare("as built");
  // Beside vertex 0, whose edges are all on the list: the insertion destroys cells around them.
  dt->Insert(points[0] + 0.01, points[1] + 0.01, points[2] + 0.01, 0);
  compare("after an insertion");
  dt->RemoveLast();
  compare("after its removal");
  EXPECT_GT(facets, 100u);
  EXPECT_GT(edgesLost, 5u);
}

TEST(DelaunayTriangulation, ConcurrentFacetQueriesAnswerLikeSequentialOnes)
{
  // Without a facet index every IsFacet walks CGAL's cells around a vertex. CGAL's own walk marks
  // the cells it visits, in the cells themselves, so two threads around one vertex clear each
  // other's marks and miss cells: a facet then reads as none. MeasureDelaunayConformity asks in
  // parallel; its count must be the sequential one, on every run.
  const std::size_t n = 20000;
  const std::vector<double> points = RandomPoints(n, 11);
  const auto dt = dciso::DelaunayTriangulation::Build(points.data(), n, false);
  // Triangles of a vertex and two of its neighbours in turn: facets and non-facets mixed, and many
  // triangles per vertex, so that the queries around one vertex meet.
  std::vector<std::uint32_t> triangles;
  for (std::uint32_t a = 0; a < n; ++a)
  {
    const std::vector<std::uint32_t> around = dt->Neighbours(a);
    for (std::size_t k = 0; k + 1 < around.size(); ++k)
    {
      triangles.insert(triangles.end(), { a, around[k], around[k + 1] });
    }
  }
  std::size_t sequential = 0;
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    sequential += dt->IsFacet(triangles[t], triangles[t + 1], triangles[t + 2]) ? 1 : 0;
  }
  ASSERT_GT(sequential, triangles.size() / 3 / 10);
  ASSERT_LT(sequential, triangles.size() / 3);
  for (int run = 0; run < 5; ++run)
  {
    EXPECT_EQ(dciso::MeasureDelaunayConformity(*dt, triangles).facets, sequential) << "run " << run;
  }
}

namespace
{
/** FacetsOnEdge(a, b), sorted, against the w that `truth` says make a facet (a, b, w), every w of
 * 0 .. n-1 asked; the number of edges whose answer was not empty. */
std::size_t ExpectFacetsOnEdgeLike(const dciso::FacetQuery & query,
                                   const dciso::DelaunayTriangulation & truth,
                                   const std::vector<std::array<std::uint32_t, 2>> & edges,
                                   std::uint32_t n)
{
  std::size_t answered = 0;
  std::vector<std::uint32_t> thirds;
  for (const auto & [a, b] : edges)
  {
    query.FacetsOnEdge(a, b, thirds);
    std::sort(thirds.begin(), thirds.end());
    std::vector<std::uint32_t> expected;
    for (std::uint32_t w = 0; w < n; ++w)
    {
      if (w != a && w != b && truth.IsFacet(a, b, w))
      {
        expected.push_back(w);
      }
    }
    EXPECT_EQ(thirds, expected) << "edge " << a << " " << b;
    answered += thirds.empty() ? 0 : 1;
  }
  return answered;
}
} // namespace

TEST(DelaunayTriangulation, FacetsOnAnEdgeAreTheFacetsThroughIt)
{
  // One walk around an edge stands for a facet query per third vertex in the refinement's search:
  // it must name the same vertices as CGAL's triangulation built afresh, with and without a point
  // on trial, for edges and non-edges alike.
  const std::uint32_t n = 200;
  const std::vector<double> points = RandomPoints(n, 17);
  const auto dt = dciso::DelaunayTriangulation::Build(points.data(), n, true);
  std::vector<std::array<std::uint32_t, 2>> pairs;
  for (std::uint32_t a = 0; a < n; a += 3)
  {
    for (const std::uint32_t b : dt->Neighbours(a))
    {
      pairs.push_back({ a, b });
    }
    pairs.push_back({ a, (a + 101) % n }); // most often no edge
  }
  const auto fresh = dciso::DelaunayTriangulation::Build(points.data(), n);
  EXPECT_GT(ExpectFacetsOnEdgeLike(*dt, *fresh, pairs, n), pairs.size() / 2);

  for (const std::array<double, 3> & p : { std::array<double, 3>{ 0.5, 0.45, 0.55 }, { 1.4, 0.5, 0.5 } })
  {
    const dciso::ConflictZone zone = dt->Conflicts(p[0], p[1], p[2]);
    std::vector<double> more(points);
    more.insert(more.end(), p.begin(), p.end());
    const auto after = dciso::DelaunayTriangulation::Build(more.data(), n + 1);
    std::vector<std::array<std::uint32_t, 2>> withPoint = pairs;
    for (const std::uint32_t b : after->Neighbours(n))
    {
      withPoint.push_back({ n, b });
      withPoint.push_back({ b, n });
      for (const std::uint32_t c : after->Neighbours(b))
      {
        withPoint.push_back({ b, c }); // edges the point's insertion may have destroyed
      }
    }
    ExpectFacetsOnEdgeLike(zone, *after, withPoint, n + 1);
  }

  // A flat triangulation (dimension 2): two triangles on the diagonal 0-3, not 1-2 (the circle
  // through 0, 1, 3 leaves 2 out).
  const std::vector<double> flat{ 0, 0, 0, 1, 0, 0, 0, 1.1, 0, 1, 1, 0 };
  const auto square = dciso::DelaunayTriangulation::Build(flat.data(), 4);
  ASSERT_EQ(square->Dimension(), 2);
  EXPECT_EQ(ExpectFacetsOnEdgeLike(*square, *square, { { 0, 1 }, { 1, 2 }, { 0, 3 }, { 2, 3 } }, 4), 3u);
}

namespace
{
/** The same vertices, the same cells and the same neighbours as a triangulation built afresh. */
void ExpectSameTriangulation(const dciso::DelaunayTriangulation & dt, const dciso::DelaunayTriangulation & fresh)
{
  ASSERT_TRUE(dt.IsValid());
  ASSERT_EQ(dt.NumberOfVertices(), fresh.NumberOfVertices());
  EXPECT_EQ(dt.NumberOfFiniteCells(), fresh.NumberOfFiniteCells());
  for (std::uint32_t v = 0; v < fresh.NumberOfVertices(); ++v)
  {
    ASSERT_EQ(dt.Neighbours(v), fresh.Neighbours(v)) << "vertex " << v;
  }
}
} // namespace

TEST(DelaunayTriangulation, TakingBackTheLatestInsertionsGivesTheTriangulationBack)
{
  // RemoveLast puts back the cells an insertion replaced. After tries of one and several points
  // taken back in every order the refinement uses, the triangulation must be the one before, valid
  // and still fit for insertions; on random points and on a grid, whose points are cospherical by
  // the dozen (the triangulation is unique there only under CGAL's perturbation).
  std::vector<double> grid;
  for (int z = 0; z < 6; ++z)
    for (int y = 0; y < 6; ++y)
      for (int x = 0; x < 6; ++x)
        grid.insert(grid.end(), { double(x), double(y), double(z) });
  const std::vector<std::array<double, 3>> tries{
    { 2.5, 2.5, 2.5 }, { 2.5, 2.0, 2.5 }, { 1.0, 1.5, 3.0 }, { 7.0, 2.5, 2.5 }, { 2.5, 2.5, 2.25 }
  };
  for (const std::vector<double> & points : { RandomPoints(300, 4242), grid })
  {
    const auto n = std::uint32_t(points.size() / 3);
    const auto dt = dciso::DelaunayTriangulation::Build(points.data(), n, true);
    const auto fresh = dciso::DelaunayTriangulation::Build(points.data(), n);
    auto scaled = [&](const std::array<double, 3> & p) {
      return n == 300 ? std::array<double, 3>{ p[0] / 5, p[1] / 5, p[2] / 5 } : p;
    };
    // One point at a time, then all of them and back in reverse, then nested pairs.
    for (const auto & p : tries)
    {
      const auto q = scaled(p);
      dt->Insert(q[0], q[1], q[2]);
      dt->RemoveLast();
    }
    ExpectSameTriangulation(*dt, *fresh);
    for (const auto & p : tries)
    {
      const auto q = scaled(p);
      dt->Insert(q[0], q[1], q[2]);
    }
    for (std::size_t k = 0; k < tries.size(); ++k)
    {
      dt->RemoveLast();
    }
    ExpectSameTriangulation(*dt, *fresh);
    const auto a = scaled(tries[0]), b = scaled(tries[1]), c = scaled(tries[2]);
    dt->Insert(a[0], a[1], a[2]);
    dt->Insert(b[0], b[1], b[2]);
    dt->RemoveLast();
    dt->Insert(c[0], c[1], c[2]);
    dt->RemoveLast();
    // Point a stays: the triangulation with it.
    std::vector<double> more(points);
    more.insert(more.end(), a.begin(), a.end());
    ExpectSameTriangulation(*dt, *dciso::DelaunayTriangulation::Build(more.data(), n + 1));
    dt->RemoveLast();
    ExpectSameTriangulation(*dt, *fresh);
    // An insertion after the undos: the triangulation with that point.
    dt->Insert(c[0], c[1], c[2]);
    more.resize(points.size());
    more.insert(more.end(), c.begin(), c.end());
    ExpectSameTriangulation(*dt, *dciso::DelaunayTriangulation::Build(more.data(), n + 1));
  }
}

namespace
{
std::vector<std::uint32_t> AllOf(const std::vector<std::uint32_t> & triangles)
{
  std::vector<std::uint32_t> all(triangles.size() / 3);
  for (std::uint32_t t = 0; t < all.size(); ++t)
  {
    all[t] = t;
  }
  return all;
}
} // namespace

TEST(CrossingTriangles, CountsPairsThatMeetBeyondWhatTheyShare)
{
  // Points: a triangle in z = 0, and others placed against it.
  const std::vector<double> points{
    0,   0,   0,  // 0
    4,   0,   0,  // 1
    0,   4,   0,  // 2
    1,   1,   -1, // 3: below the first triangle
    1,   1,   1,  // 4: above it
    1.5, 0.5, 1,  // 5
    3,   3,   0,  // 6: in its plane, beyond edge (1, 2)
    1,   0.5, 0,  // 7: in its plane, inside it
    -1,  -1,  5,  // 8: far above
  };
  const auto pairs = [&](std::vector<std::uint32_t> triangles, std::vector<std::uint32_t> suspects)
  { return dciso::CountCrossingTrianglePairs(points, triangles, suspects); };
  // No common vertex: (3, 4, 5) pierces (0, 1, 2); (4, 5, 8) stays above it.
  EXPECT_EQ(pairs({ 0, 1, 2, 3, 4, 5 }, { 1 }), 1u);
  EXPECT_EQ(pairs({ 0, 1, 2, 4, 5, 8 }, { 1 }), 0u);
  // One common vertex (0): (0, 3, 4) crosses the plane through the triangle's inside; (0, 4, 8)
  // leaves it at 0 only; (0, 7, 4) lies in part inside it.
  EXPECT_EQ(pairs({ 0, 1, 2, 0, 3, 4 }, { 1 }), 1u);
  EXPECT_EQ(pairs({ 0, 1, 2, 0, 4, 8 }, { 1 }), 0u);
  EXPECT_EQ(pairs({ 0, 1, 2, 0, 7, 4 }, { 1 }), 1u);
  // A common edge (1, 2): (2, 1, 6) in the same plane on the other side is a flat fold of the
  // surface, fine; (2, 1, 7) folds back onto the triangle; (2, 1, 4) bends away.
  EXPECT_EQ(pairs({ 0, 1, 2, 2, 1, 6 }, { 1 }), 0u);
  EXPECT_EQ(pairs({ 0, 1, 2, 2, 1, 7 }, { 1 }), 1u);
  EXPECT_EQ(pairs({ 0, 1, 2, 2, 1, 4 }, { 1 }), 0u);
  // Only pairs with a suspect are looked at, and a pair of suspects counts once.
  EXPECT_EQ(pairs({ 0, 1, 2, 3, 4, 5 }, {}), 0u);
  EXPECT_EQ(pairs({ 0, 1, 2, 3, 4, 5 }, { 0, 1 }), 1u);
  EXPECT_EQ(pairs({ 0, 1, 2, 3, 4, 5, 0, 3, 4 }, { 0, 1, 2 }), 2u);
}

TEST(CrossingTriangles, TellsOnePairAsTheCountDoesAndSkipsDegenerateTriangles)
{
  // The points of the test above, and one on the line from point 0 to point 6.
  const std::vector<double> points{
    0,   0,   0,  // 0
    4,   0,   0,  // 1
    0,   4,   0,  // 2
    1,   1,   -1, // 3
    1,   1,   1,  // 4
    1.5, 0.5, 1,  // 5
    3,   3,   0,  // 6
    1,   0.5, 0,  // 7
    -1,  -1,  5,  // 8
    1.5, 1.5, 0,  // 9: between 0 and 6
  };
  const auto cross = [&](std::array<std::uint32_t, 3> a, std::array<std::uint32_t, 3> b)
  { return dciso::TrianglesCross(points.data(), a, b); };
  EXPECT_TRUE(cross({ 0, 1, 2 }, { 3, 4, 5 }));
  EXPECT_FALSE(cross({ 0, 1, 2 }, { 4, 5, 8 }));
  EXPECT_TRUE(cross({ 0, 1, 2 }, { 0, 7, 4 }));
  EXPECT_FALSE(cross({ 0, 1, 2 }, { 0, 4, 8 }));
  EXPECT_TRUE(cross({ 0, 1, 2 }, { 2, 1, 7 }));
  EXPECT_FALSE(cross({ 0, 1, 2 }, { 2, 1, 6 }));
  EXPECT_TRUE(cross({ 3, 4, 5 }, { 0, 1, 2 }));
  // (0, 9, 6) is a segment through (1, 1, 0), on the edge (3, 4) of (3, 4, 5): skipped, as the
  // count skips it.
  EXPECT_FALSE(cross({ 0, 9, 6 }, { 3, 4, 5 }));
}

TEST(CrossingTriangles, FindsNoneOnAClosedSurfaceAndTheOneFaceASpikePierces)
{
  // An octahedron: eight triangles meeting only in their vertices and edges.
  std::vector<double> points{ 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1 };
  std::vector<std::uint32_t> triangles{ 0, 2, 4, 2, 1, 4, 1, 3, 4, 3, 0, 4, 2, 0, 5, 1, 2, 5, 3, 1, 5, 0, 3, 5 };
  EXPECT_EQ(dciso::CountCrossingTrianglePairs(points, triangles, AllOf(triangles)), 0u);
  // A spike from inside to outside through the centre of face (0, 2, 4), x + y + z = 1.
  points.insert(points.end(), { 0.2, 0.2, 0.2, 0.6, 0.6, 0.6, 0.7, 0.3, 0.3 });
  triangles.insert(triangles.end(), { 6, 7, 8 });
  EXPECT_EQ(dciso::CountCrossingTrianglePairs(points, triangles, { 8 }), 1u);
  EXPECT_EQ(dciso::CountCrossingTrianglePairs(points, triangles, AllOf(triangles)), 1u);
}
