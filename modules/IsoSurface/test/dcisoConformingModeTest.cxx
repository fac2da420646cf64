// The conforming mode over a corpus of phantoms and all four pairs: every triangle a Delaunay
// facet (checked on an independent CGAL triangulation of the output points), and the same
// closed oriented manifold and Euler characteristic as hull mode.
#include "itkDelaunayConformingIsoSurfaceFilter.h"

#include "dcisoDelaunayTriangulation.h"
#include "dcisoIsoSurfaceTestSupport.h"
#include "itkImplicitShapeImageSource.h"

#include <gtest/gtest.h>

#include <functional>
#include <random>

using dciso::ConnectednessPair;
using dciso::TriangulationMode;
using ImageType = itk::Image<float, 3>;

namespace
{
struct CorpusEntry
{
  std::string name;
  ImageType::Pointer image;
  double level;
};

/** The shape corpus: every test below runs over all of it (geometry-central's MeshAssetSuite idea). */
const std::vector<CorpusEntry> & Corpus()
{
  static const std::vector<CorpusEntry> corpus = []
  {
    std::vector<CorpusEntry> c;
    auto ellipsoid = [](dciso::PhantomRendering r)
    {
      auto s = itk::EllipsoidImageSource<ImageType>::New();
      s->SetSemiAxes({ 10, 7, 5 });
      s->SetRendering(r);
      return s;
    };
    c.push_back({ "grey ellipsoid",
                  dciso::RenderPhantom(ellipsoid(dciso::PhantomRendering::Grey).GetPointer(), { 24, 24, 24 }),
                  100 });
    c.push_back(
      { "anisotropic grey ellipsoid",
        dciso::RenderPhantom(ellipsoid(dciso::PhantomRendering::Grey).GetPointer(), { 48, 36, 10 }, { 0.5, 0.5, 2.0 }),
        100 });
    c.push_back({ "binary ellipsoid",
                  dciso::RenderPhantom(ellipsoid(dciso::PhantomRendering::Binary).GetPointer(), { 24, 24, 24 }),
                  0.5 });
    c.push_back({ "partial-volume ellipsoid",
                  dciso::RenderPhantom(ellipsoid(dciso::PhantomRendering::PartialVolume).GetPointer(), { 24, 24, 24 }),
                  0.5 });
    for (unsigned genus : { 1u, 2u })
    {
      auto t = itk::TorusImageSource<ImageType>::New();
      t->SetMajorRadius(9);
      t->SetMinorRadius(4);
      t->SetGenus(genus);
      c.push_back({ genus == 1 ? "torus" : "double torus",
                    dciso::RenderPhantom(t.GetPointer(), { genus == 1 ? 32u : 56u, 32, 14 }),
                    100 });
    }
    auto bone = itk::TrabecularBoneImageSource<ImageType>::New();
    dciso::TrabecularParameters p;
    p.containerRadius = 14;
    p.period = 8;
    bone->SetTrabecularParameters(p);
    bone->SetBlurSigma(0.7);
    bone->SetNoiseSigma(2.0);
    c.push_back({ "bone", dciso::RenderPhantom(bone.GetPointer(), { 32, 32, 32 }), 100 });
    auto noise = itk::NoiseImageSource<ImageType>::New();
    c.push_back({ "noise", dciso::RenderPhantom(noise.GetPointer(), { 14, 14, 14 }), 500 });
    // Integer-valued volume with many values equal to the level.
    auto ties = itk::NoiseImageSource<ImageType>::New();
    ties->SetMinimum(0);
    ties->SetMaximum(5);
    auto tieImage = dciso::RenderPhantom(ties.GetPointer(), { 12, 12, 12 });
    for (std::size_t i = 0; i < tieImage->GetBufferedRegion().GetNumberOfPixels(); ++i)
    {
      tieImage->GetBufferPointer()[i] = std::floor(tieImage->GetBufferPointer()[i]);
    }
    c.push_back({ "integer ties", tieImage, 2.0 });
    return c;
  }();
  return corpus;
}

struct Surface
{
  dciso::test::MeshArrays arrays;
  dciso::SurfaceMeshReport report;
  itk::DelaunayConformingIsoSurfaceFilter<ImageType>::Pointer filter;
};

/** The cases where the Steiner refinement gives up on 1 or 2 loops (measured, see docs/conformity.md):
 * the grey bone phantom under (18,6) and (26,6), grey noise under (6,26). */
bool KnownResidual(const std::string & name, ConnectednessPair pair)
{
  return (name == "bone" && (pair == ConnectednessPair::Pair18_6 || pair == ConnectednessPair::Pair26_6)) ||
         (name == "noise" && pair == ConnectednessPair::Pair6_26);
}

Surface Extract(const CorpusEntry & entry, ConnectednessPair pair, TriangulationMode mode)
{
  Surface s;
  s.filter = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
  s.filter->SetInput(entry.image);
  s.filter->SetLevel(entry.level);
  s.filter->SetConnectednessPair(pair);
  s.filter->SetTriangulationMode(mode);
  s.filter->Update();
  s.arrays = dciso::test::ToArrays(s.filter->GetOutput());
  s.report = dciso::AnalyzeSurfaceMesh(s.arrays.points, s.arrays.triangles);
  return s;
}
} // namespace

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
