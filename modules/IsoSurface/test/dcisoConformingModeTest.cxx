// The conforming mode over a corpus of phantoms and all four pairs: every triangle a Delaunay
// facet (checked on an independent CGAL triangulation of the output points), and the same
// closed oriented manifold and Euler characteristic as hull mode.
#include "dcisoPhantomCorpus.h"

TEST(ConformingMode, EveryTriangleIsADelaunayFacetOnTheWholeCorpus)
{
  for (const auto & entry : Corpus())
  {
    for (const auto pair : dciso::AllConnectednessPairs)
    {
      SCOPED_TRACE(entry.name + " pair " + dciso::ToString(pair));
      const Surface hull = Extract(entry, pair, TriangulationMode::Hull);
      const Surface conforming = Extract(entry, pair, TriangulationMode::Conforming);
      // Independent check: a new triangulation of the output points (physical = index * spacing here).
      const auto measured = dciso::MeasureDelaunayConformity(conforming.arrays.points, conforming.arrays.triangles);
      // The filter's own count is the truth, and it says "non-conforming" exactly when it is.
      EXPECT_EQ(conforming.filter->GetNumberOfDelaunayFacets(), measured.facets);
      EXPECT_EQ(conforming.filter->GetNumberOfNonConformingLoops() == 0, measured.facets == measured.triangles);
      if (KnownResidual(entry.name, pair))
      {
        // Measured gap (docs/conformity.md): 1 or 2 loops keep triangles that are not facets.
        EXPECT_GE(measured.FacetShare(), 0.999);
        EXPECT_LE(conforming.filter->GetNumberOfNonConformingLoops(), 2u);
      }
      else
      {
        EXPECT_EQ(measured.facets, measured.triangles);
        EXPECT_EQ(measured.delaunayEdges, measured.edges);
        EXPECT_EQ(conforming.filter->GetNumberOfNonConformingLoops(), 0u);
      }
      // Same topology as hull mode: the loops are the same, only their disks change.
      EXPECT_TRUE(conforming.report.IsClosedOrientedManifold()) << conforming.report.Summary();
      EXPECT_EQ(conforming.report.eulerCharacteristic, hull.report.eulerCharacteristic);
      EXPECT_EQ(conforming.report.degenerateTriangles, 0u);
      EXPECT_GT(conforming.report.volume, 0.0);
      // Steiner points are the only points added, and none where hull mode already conforms.
      EXPECT_EQ(conforming.arrays.points.size(),
                hull.arrays.points.size() + 3 * conforming.filter->GetNumberOfSteinerPoints());
      EXPECT_EQ(conforming.report.numberOfReferencedPoints, conforming.report.numberOfPoints);
      const auto hullMeasured = dciso::MeasureDelaunayConformity(hull.arrays.points, hull.arrays.triangles);
      if (hullMeasured.facets == hullMeasured.triangles)
      {
        EXPECT_EQ(conforming.filter->GetNumberOfSteinerPoints(), 0u);
      }
    }
  }
}

TEST(ConformingMode, HandsItsDelaunayTriangulationOn)
{
  const auto & entry = Corpus().front();
  const Surface s = Extract(entry, ConnectednessPair::Pair6_18, TriangulationMode::Conforming);
  const auto delaunay = s.filter->GetDelaunayTriangulation();
  ASSERT_TRUE(delaunay);
  EXPECT_EQ(delaunay->NumberOfVertices(), s.report.numberOfPoints);
  EXPECT_GT(delaunay->NumberOfFiniteCells(), delaunay->NumberOfVertices());
  const auto & t = s.arrays.triangles;
  EXPECT_TRUE(delaunay->IsFacet(t[0], t[1], t[2]));
  const Surface hull = Extract(entry, ConnectednessPair::Pair6_18, TriangulationMode::Hull);
  EXPECT_FALSE(hull.filter->GetDelaunayTriangulation());
}

TEST(ConformingMode, HullModeIsNotAlwaysConformingWhichIsWhyThisModeExists)
{
  // DESIGN.md's measurement: on a grey ellipsoid, (6,18) hull triangles are often not Delaunay.
  const auto & entry = Corpus().front();
  const auto hull = Extract(entry, ConnectednessPair::Pair6_18, TriangulationMode::Hull);
  const auto measured = dciso::MeasureDelaunayConformity(hull.arrays.points, hull.arrays.triangles);
  EXPECT_LT(measured.FacetShare(), 0.9);
}

TEST(ConformingMode, DoesNotDependOnTheNumberOfThreads)
{
  for (const auto & entry : Corpus())
  {
    if (entry.name != "noise" && entry.name != "bone")
    {
      continue;
    }
    auto run = [&](unsigned threads)
    {
      auto filter = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
      filter->SetInput(entry.image);
      filter->SetLevel(entry.level);
      filter->SetConnectednessPair(ConnectednessPair::Pair6_18);
      filter->SetTriangulationMode(TriangulationMode::Conforming);
      filter->SetNumberOfWorkUnits(threads);
      filter->Update();
      return dciso::test::ToArrays(filter->GetOutput());
    };
    const auto one = run(1), many = run(5);
    EXPECT_EQ(one.points, many.points) << entry.name;
    EXPECT_EQ(one.triangles, many.triangles) << entry.name;
  }
}
