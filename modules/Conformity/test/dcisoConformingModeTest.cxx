// The conforming mode over a corpus of phantoms and all four pairs: every triangle a Delaunay
// facet (checked on an independent CGAL triangulation of the output points), and the same
// closed oriented manifold and Euler characteristic as hull mode.
#include "dcisoFacetSurfaceSearch.h"
#include "dcisoPhantomCorpus.h"

#include <itkRegionOfInterestImageFilter.h>

#include <algorithm>
#include <cmath>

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
      EXPECT_EQ(measured.facets, measured.triangles);
      EXPECT_EQ(measured.delaunayEdges, measured.edges);
      EXPECT_EQ(conforming.filter->GetNumberOfNonConformingLoops(), 0u);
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

TEST(ConformingMode, HandsOnATriangulationOfTheVeryDoublesItWrites)
{
  // An oblique, flipped direction and an origin far from 0 (scanner coordinates): the handed-on
  // triangulation is in physical coordinates, its vertex i is output point i bit for bit, Steiner
  // points included, and every output triangle is one of its facets.
  const auto & entry = *std::find_if(Corpus().begin(), Corpus().end(), [](const auto & e) { return e.name == "bone"; });
  const double c = std::cos(0.4), s = std::sin(0.4);
  const double rows[3][3] = { { c, -s, 0 }, { s, c, 0 }, { 0, 0, -1 } };
  const CorpusEntry oblique = Reoriented(entry, "oblique, flipped", rows);
  for (const auto pair : dciso::AllConnectednessPairs)
  {
    SCOPED_TRACE(dciso::ToString(pair));
    const Surface surface = Extract(oblique, pair, TriangulationMode::Conforming);
    const auto delaunay = surface.filter->GetDelaunayTriangulation();
    ASSERT_TRUE(delaunay);
    const auto & p = surface.arrays.points;
    ASSERT_EQ(delaunay->NumberOfVertices(), p.size() / 3);
    std::size_t different = 0;
    for (std::uint32_t v = 0; v < p.size() / 3; ++v)
    {
      const auto q = delaunay->VertexPoint(v);
      different += q[0] != p[3 * v] || q[1] != p[3 * v + 1] || q[2] != p[3 * v + 2];
    }
    EXPECT_EQ(different, 0u);
    const auto & t = surface.arrays.triangles;
    EXPECT_EQ(dciso::MeasureDelaunayConformity(*delaunay, t).facets, t.size() / 3);
    // Physical: the points lie around the far origin, not around the index box.
    EXPECT_LT(p[0], -80.0);
    EXPECT_GT(surface.report.volume, 0.0) << "a flipped direction must keep the triangles outward";
  }
}

TEST(ConformingMode, HullModeIsNotAlwaysConformingWhichIsWhyThisModeExists)
{
  // docs/conformity.md's measurement: on a grey ellipsoid, (6,18) hull triangles are often not Delaunay.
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

TEST(ConformingMode, EveryTriangleIsADelaunayFacetOnSeededNoiseAndTies)
{
  // Beyond the corpus: 24 more noise volumes (grey, blurred, and integer-valued with values on
  // the level), all four pairs. These are the inputs that need Steiner points.
  int withSteinerPoints = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed)
  {
    for (int kind = 0; kind < 3; ++kind)
    {
      auto noise = itk::NoiseImageSource<ImageType>::New();
      noise->SetSeed(seed);
      noise->SetMinimum(0);
      noise->SetMaximum(kind == 2 ? 5 : 1000);
      if (kind == 1)
      {
        noise->SetBlurSigma(0.8);
      }
      auto image = dciso::RenderPhantom(noise.GetPointer(), { 13, 12, 11 });
      if (kind == 2)
      {
        for (std::size_t i = 0; i < image->GetBufferedRegion().GetNumberOfPixels(); ++i)
        {
          image->GetBufferPointer()[i] = std::floor(image->GetBufferPointer()[i]);
        }
      }
      const CorpusEntry entry{ "noise", image, kind == 2 ? 2.0 : 500.0 };
      for (const auto pair : dciso::AllConnectednessPairs)
      {
        SCOPED_TRACE("seed " + std::to_string(seed) + " kind " + std::to_string(kind) + " pair " +
                     dciso::ToString(pair));
        const Surface hull = Extract(entry, pair, TriangulationMode::Hull);
        const Surface conforming = Extract(entry, pair, TriangulationMode::Conforming);
        const auto measured = dciso::MeasureDelaunayConformity(conforming.arrays.points, conforming.arrays.triangles);
        EXPECT_EQ(measured.facets, measured.triangles);
        EXPECT_EQ(conforming.filter->GetNumberOfNonConformingLoops(), 0u);
        EXPECT_TRUE(conforming.report.IsClosedOrientedManifold()) << conforming.report.Summary();
        EXPECT_EQ(conforming.report.eulerCharacteristic, hull.report.eulerCharacteristic);
        EXPECT_EQ(conforming.report.numberOfReferencedPoints, conforming.report.numberOfPoints);
        withSteinerPoints += conforming.filter->GetNumberOfSteinerPoints() > 0 ? 1 : 0;
      }
    }
  }
  EXPECT_GT(withSteinerPoints, 0); // the refinement was exercised
}

TEST(FacetSurfaceSearch, SpansASquareOverTheRightPoleOnly)
{
  // The flattened octahedron: the equator 0, 2, 1, 3 has no Delaunay diagonal, so no disk of facets
  // spans it on its own; with a pole as interior point, the fan around that pole is the disk.
  const std::vector<double> points{ 1, 0, 0, -1, 0, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0.9, 0, 0, -0.9 };
  const auto dt = dciso::DelaunayTriangulation::Build(points.data(), 6);
  dciso::FacetSurfaceProblem problem;
  problem.boundary = { { 0, 2 }, { 2, 1 }, { 1, 3 }, { 3, 0 } };
  problem.vertices = { 0, 2, 1, 3 };
  problem.faces = { 0, 0, 0, 0 };
  std::vector<std::array<std::uint32_t, 3>> triangles;
  EXPECT_FALSE(dciso::FindFacetSurface(problem, *dt, triangles));
  for (const std::uint32_t pole : { 4u, 5u })
  {
    auto withPole = problem;
    withPole.vertices.push_back(pole);
    withPole.faces.push_back(0);
    ASSERT_TRUE(dciso::FindFacetSurface(withPole, *dt, triangles)) << pole;
    ASSERT_EQ(triangles.size(), 4u);
    for (const auto & [u, v] : problem.boundary)
    {
      // Each boundary edge is in one triangle, traversed u -> v.
      int found = 0;
      for (const auto & t : triangles)
      {
        for (int k = 0; k < 3; ++k)
        {
          found += (t[k] == u && t[(k + 1) % 3] == v) ? 1 : 0;
        }
        EXPECT_TRUE(dt->IsFacet(t[0], t[1], t[2]));
        EXPECT_NE(std::find(t.begin(), t.end(), pole), t.end());
      }
      EXPECT_EQ(found, 1);
    }
  }
  // Both poles: every vertex must be used, so the disk climbs to one pole and comes down through
  // the polar axis (4, 5), the only Delaunay edge between them: 6 facets, V - E + F = 6 - 11 + 6.
  auto both = problem;
  both.vertices.insert(both.vertices.end(), { 4u, 5u });
  both.faces.resize(6, 0);
  ASSERT_TRUE(dciso::FindFacetSurface(both, *dt, triangles));
  EXPECT_EQ(triangles.size(), 6u);
  int onAxis = 0;
  for (const auto & t : triangles)
  {
    EXPECT_TRUE(dt->IsFacet(t[0], t[1], t[2]));
    onAxis += (std::count(t.begin(), t.end(), 4u) + std::count(t.begin(), t.end(), 5u)) == 2 ? 1 : 0;
  }
  EXPECT_EQ(onAxis, 2);
  // Both poles, but (4, 5) forbidden as if both lay on one cube face: no disk is left.
  both.faces = { 0, 0, 0, 0, 1, 1 };
  EXPECT_FALSE(dciso::FindFacetSurface(both, *dt, triangles));
  // The same, with (4, 5) forbidden as an edge of the surface around the patch.
  both.faces.assign(6, 0);
  both.forbidden = { { 5, 4 } };
  EXPECT_FALSE(dciso::FindFacetSurface(both, *dt, triangles));
  // One forbidden spoke rules out the fan around that pole only.
  auto withPole = problem;
  withPole.vertices.push_back(4);
  withPole.faces.push_back(0);
  withPole.forbidden = { { 0, 4 } };
  EXPECT_FALSE(dciso::FindFacetSurface(withPole, *dt, triangles));
  withPole.vertices.back() = 5;
  EXPECT_TRUE(dciso::FindFacetSurface(withPole, *dt, triangles));
  // An annulus is asked for: none exists on these points.
  auto annulus = problem;
  annulus.vertices.push_back(4);
  annulus.faces.push_back(0);
  annulus.eulerCharacteristic = 0;
  EXPECT_FALSE(dciso::FindFacetSurface(annulus, *dt, triangles));
}

TEST(FacetSurfaceSearch, GivesOnePieceOnly)
{
  // Two facets far apart, each its own boundary: two disks (V - E + F = 6 - 6 + 2 = 2) close both
  // boundaries, but they are two pieces, not the connected surface of Euler characteristic 2 asked
  // for (a sphere with two holes has 0; nothing here has 2 and one piece).
  const std::vector<double> points{ 0, 0, 0, 1, 0, 0, 0, 1, 0, 10, 0, 0, 11, 0, 0, 10, 1, 0, 5, 5, 5 };
  const auto dt = dciso::DelaunayTriangulation::Build(points.data(), 7);
  ASSERT_TRUE(dt->IsFacet(0, 1, 2));
  ASSERT_TRUE(dt->IsFacet(3, 4, 5));
  dciso::FacetSurfaceProblem problem;
  problem.boundary = { { 0, 1 }, { 1, 2 }, { 2, 0 }, { 3, 4 }, { 4, 5 }, { 5, 3 } };
  problem.vertices = { 0, 1, 2, 3, 4, 5 };
  problem.faces.assign(6, 0);
  problem.eulerCharacteristic = 2;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  EXPECT_FALSE(dciso::FindFacetSurface(problem, *dt, triangles));
  // Each boundary alone is the disk of its facet.
  problem.boundary.resize(3);
  problem.vertices.resize(3);
  problem.faces.resize(3);
  problem.eulerCharacteristic = 1;
  ASSERT_TRUE(dciso::FindFacetSurface(problem, *dt, triangles));
  EXPECT_EQ(triangles.size(), 1u);
}

/** The entry in conforming mode: every triangle a Delaunay facet (on an independent
 * triangulation), no loop left, and hull mode's closed oriented manifold and Euler characteristic. */
Surface ExpectConforming(const CorpusEntry & entry, ConnectednessPair pair)
{
  const Surface hull = Extract(entry, pair, TriangulationMode::Hull);
  Surface conforming = Extract(entry, pair, TriangulationMode::Conforming);
  EXPECT_EQ(conforming.filter->GetNumberOfNonConformingLoops(), 0u);
  const auto measured = dciso::MeasureDelaunayConformity(conforming.arrays.points, conforming.arrays.triangles);
  EXPECT_EQ(measured.facets, measured.triangles);
  EXPECT_TRUE(conforming.report.IsClosedOrientedManifold()) << conforming.report.Summary();
  EXPECT_EQ(conforming.report.eulerCharacteristic, hull.report.eulerCharacteristic);
  EXPECT_EQ(conforming.report.numberOfReferencedPoints, conforming.report.numberOfPoints);
  return conforming;
}

/** Noise n^3 (what `dciso phantom noise --size n,n,n --seed S --spacing ...` writes) in conforming
 * mode, as ExpectConforming checks it. */
Surface ExpectConformingNoise(std::uint64_t seed,
                              ConnectednessPair pair,
                              unsigned n = 48,
                              const std::array<double, 3> & spacing = { 1, 1, 1 })
{
  auto noise = itk::NoiseImageSource<ImageType>::New();
  noise->SetSeed(seed);
  noise->SetMinimum(0);
  noise->SetMaximum(1000);
  return ExpectConforming({ "noise", dciso::RenderPhantom(noise.GetPointer(), { n, n, n }, spacing), 500.0 }, pair);
}

/** The voxels `first` to `first + size - 1` of `image`, at the same physical points. */
ImageType::Pointer Crop(const ImageType * image, const ImageType::IndexType & first, const ImageType::SizeType & size)
{
  auto roi = itk::RegionOfInterestImageFilter<ImageType, ImageType>::New();
  roi->SetInput(image);
  roi->SetRegionOfInterest(ImageType::RegionType(first, size));
  roi->Update();
  ImageType::Pointer crop = roi->GetOutput();
  crop->DisconnectPipeline();
  return crop;
}

/** The noisy bone with 2.5 mm slices: `dciso phantom bone --size 128,128,32 --spacing 0.5,0.5,2.5
 * --noise 2 --blur 0.7 --seed S` (level 100). */
ImageType::Pointer ThickSliceBone(std::uint64_t seed)
{
  auto bone = itk::TrabecularBoneImageSource<ImageType>::New();
  dciso::TrabecularParameters p; // the defaults of `dciso phantom bone` for this extent
  p.containerRadius = 0.45 * 63.5;
  p.period = p.containerRadius / 3.0;
  p.porosity = 0.7;
  p.noiseAmplitude = 0.3;
  bone->SetTrabecularParameters(p);
  bone->SetBlurSigma(0.7);
  bone->SetNoiseSigma(2.0);
  bone->SetSeed(seed);
  return dciso::RenderPhantom(bone.GetPointer(), { 128, 128, 32 }, { 0.5, 0.5, 2.5 });
}

TEST(ConformingMode, ConformsNoiseInItsRoundsOfEdgeSplitsAndRepairsWithoutALastResort)
{
  // Seed 1, (6,18): the rounds' two strategies alone make every triangle a facet. The C-edges that
  // are not Delaunay edges are split (about 200), and the loops are repaired with points inside
  // their cubes (the Steiner points beyond the splits); no merge and no subdivision is needed.
  // With the splits switched off, 77 merges and 4 subdivisions take their place; with the repairs
  // switched off, the merges do too.
  const Surface conforming = ExpectConformingNoise(1, ConnectednessPair::Pair6_18);
  const auto & filter = *conforming.filter;
  EXPECT_GT(filter.GetNumberOfEdgeSplits(), 0u);
  EXPECT_GT(filter.GetNumberOfSteinerPoints(), filter.GetNumberOfEdgeSplits());
  EXPECT_EQ(filter.GetNumberOfMergedPatches(), 0u);
  EXPECT_EQ(filter.GetNumberOfSubdividedPatches(), 0u);
}

TEST(ConformingMode, GrowsAThinTubeFromTheCornerItsCycleHugs)
{
  // Seed 6, (6,26): a tube whose end cycle has C-vertices 0.008 voxel from its corner. No Steiner
  // point along the diagonal makes a facet with that cycle's edges; the stacks grown about the
  // corner do. (Without them the merge finds another surface: the count is what tells them apart.)
  EXPECT_GT(ExpectConformingNoise(6, ConnectednessPair::Pair6_26).filter->GetNumberOfCornerRingRepairs(), 0u);
}

TEST(ConformingMode, MergesNeighbouringLoopsWhereOneLoopHasNoSurfaceOfFacets)
{
  // After the Steiner refinement, one thin tube under (6,26) or (26,6) still had triangles that
  // are not facets: the last resort triangulates it again together with the loops around it.
  for (const auto & [seed, pair] : { std::pair<std::uint64_t, ConnectednessPair>{ 5, ConnectednessPair::Pair6_26 },
                                     { 4, ConnectednessPair::Pair26_6 } })
  {
    SCOPED_TRACE("seed " + std::to_string(seed) + " pair " + dciso::ToString(pair));
    EXPECT_GT(ExpectConformingNoise(seed, pair).filter->GetNumberOfMergedPatches(), 0u);
  }
}

TEST(ConformingMode, MergesWithNewPointsWhereTheLoopsAroundHaveNoSurfaceOfFacetsEither)
{
  // Seed 7, (6,26): two tubes left after the rounds. For one, no patch of 1 to 8 loops around it
  // has a surface of facets on its vertices without the tube's 6 Steiner points (the searches are
  // exhaustive there). New points in its cube, with the loops they break in the patch, give one.
  // (Without them the subdivision finds another surface: the count is what tells them apart.)
  EXPECT_GT(ExpectConformingNoise(7, ConnectednessPair::Pair6_26).filter->GetNumberOfMergesWithNewPoints(), 0u);
}

TEST(ConformingMode, SubdividesATubeThatNoMergeCanTriangulateWithFacets)
{
  // Seed 22, (26,6): two thin tubes along a cube diagonal are left after the merges (their patches
  // outgrow 64 vertices). Subdividing their triangles, with the loops the new points break, makes
  // every piece a facet.
  const Surface conforming = ExpectConformingNoise(22, ConnectednessPair::Pair26_6);
  EXPECT_GT(conforming.filter->GetNumberOfSubdividedPatches(), 0u);
  EXPECT_GT(conforming.filter->GetNumberOfMergedPatches(), 0u);
}

TEST(ConformingMode, SubdividesAgainOnConcentricShellsWhereMidpointSplitsRunOutOfPoints)
{
  // Noise 40^3, seed 19, at 0.7 x 1 x 1.6 mm, (6,26): the subdivision with midpoint splits runs
  // out of its 20,000 points on one patch and leaves a loop; so does a subdivision across flat
  // neighbours with midpoint splits. The one that splits each edge from an old vertex at a power
  // of two from it (Ruppert's concentric shells) makes every piece a facet. Without the shells,
  // this test fails.
  const Surface conforming = ExpectConformingNoise(19, ConnectednessPair::Pair6_26, 40, { 0.7, 1.0, 1.6 });
  EXPECT_GT(conforming.filter->GetNumberOfSubdividedPatches(), 0u);
}

TEST(ConformingMode, SubdividesAgainAcrossFlatNeighboursWhereEdgeSplitsLeftNeedles)
{
  // Noise 32^3, seed 16, at 0.7 x 1 x 1.6 mm, (6,26): both subdivisions on the triangles as the
  // rounds left them (midpoints, then shells) run out of points, and one loop is left. With the
  // flat neighbours of one loop joined for the flips, the third makes every piece a facet.
  // Without the joining, this test fails.
  const Surface conforming = ExpectConformingNoise(16, ConnectednessPair::Pair6_26, 32, { 0.7, 1.0, 1.6 });
  EXPECT_GT(conforming.filter->GetNumberOfSubdividedPatches(), 0u);
}

TEST(ConformingMode, SubdividesOnConcentricShellsWhereMidpointSplitsRunAway)
{
  // 8 x 8 x 7 voxels, from (100, 46, 2), of the noisy anisotropic bone of issue 17 (`dciso phantom
  // bone --size 128,128,12 --spacing 0.5,0.5,1.25 --noise 2 --blur 0.7 --radius 28.575 --period
  // 9.525 --center 31.75,31.75,7.5`, level 100), (26,6). The merge leaves one loop, and midpoint
  // splits make it conform only after 17,739 points: 34,644 triangles in one cube, with edges of
  // 1e-4 mm. A midpoint subdivision of more than 2,000 points is weighed against the concentric
  // shells now (RefinementLimits::WeighedSubdivisionPoints): those across flat neighbours need
  // 435 points, 514 for the whole surface. Without the weighing, this test fails (17,818).
  auto bone = itk::TrabecularBoneImageSource<ImageType>::New();
  dciso::TrabecularParameters p;
  p.containerRadius = 28.575;
  p.period = 9.525;
  p.porosity = 0.7;
  p.noiseAmplitude = 0.3;
  bone->SetTrabecularParameters(p);
  bone->SetCenter({ 31.75, 31.75, 7.5 });
  bone->SetBlurSigma(0.7);
  bone->SetNoiseSigma(2.0);
  bone->SetSeed(1);
  const auto slab = dciso::RenderPhantom(bone.GetPointer(), { 128, 128, 12 }, { 0.5, 0.5, 1.25 });
  const Surface conforming = ExpectConforming({ "bone crop", Crop(slab, { { 100, 46, 2 } }, { { 8, 8, 7 } }), 100.0 },
                                              ConnectednessPair::Pair26_6);
  EXPECT_GT(conforming.filter->GetNumberOfSubdividedPatches(), 0u);
  EXPECT_LT(conforming.filter->GetNumberOfSteinerPoints(), 2000u);
}

TEST(ConformingMode, UntanglesTheDisksOfOneCubeThatCrossBeforeSubdividingThem)
{
  // 40 x 40 x 32 voxels, from (64, 64, 0), of the noisy bone with 2.5 mm slices (`dciso phantom
  // bone --size 128,128,32 --spacing 0.5,0.5,2.5 --noise 2 --blur 0.7 --seed 4`, level 100),
  // (6,18). Grid cube (19, 18, 22) of the crop holds two disks. The repair of one made its disk of
  // facets around a Steiner point inside the cube; the other, split along the cube's faces and
  // never repaired, passes through it (3 pairs of triangles cross). Two triangles that cross are
  // never both facets, and a subdivision keeps its patch's shape, so every subdivision of that
  // disk failed, and so did every merge: one loop was left, and the surface crossed itself. The
  // first disk, made again over its boundary alone (its Steiner point taken out) so that the two
  // do not cross, is subdivided with the second, and every piece becomes a facet. Without the
  // untangling, this test fails (1 loop, 22 triangles that are not facets).
  const auto slices = ThickSliceBone(4);
  const Surface conforming = ExpectConforming(
    { "bone crop", Crop(slices, { { 64, 64, 0 } }, { { 40, 40, 32 } }), 100.0 }, ConnectednessPair::Pair6_18);
  EXPECT_EQ(conforming.filter->GetNumberOfUntangledLoops(), 1u);
  EXPECT_GT(conforming.filter->GetNumberOfSubdividedPatches(), 0u);
}

TEST(ConformingMode, WeighsTheRulesFromTheShellsAcrossFlatNeighboursWhereMidpointSplitsRunOn)
{
  // 24 x 24 x 12 voxels, from (48, 64, 5), of the noisy bone with 2.5 mm slices (seed 1, the
  // Anisotropic benchmark's), (18,6). One loop needs a subdivision: midpoint splits give up there
  // after their 20,000 points, the concentric shells conform with 13,269 and the shells across
  // flat neighbours with 47. Once the midpoint splits pass 2,000 points they are taken back and
  // the rules are weighed from the shells across flat neighbours on, each with fewer points than
  // the best so far: 2,093 points are taken back in all. Weighing them from the midpoint splits
  // on, with 20,000 points for each, this test fails (33,269 points taken back, the same surface).
  const auto slices = ThickSliceBone(1);
  const Surface conforming = ExpectConforming(
    { "bone crop", Crop(slices, { { 48, 64, 5 } }, { { 24, 24, 12 } }), 100.0 }, ConnectednessPair::Pair18_6);
  EXPECT_EQ(conforming.filter->GetNumberOfSubdividedPatches(), 1u);
  EXPECT_LT(conforming.filter->GetNumberOfSubdivisionPointsTakenBack(), 20000u);
}

TEST(ConformingMode, KeepsTheSubdivisionWithFewestPointsAmongTheShells)
{
  // Noise 12^3, seed 2, at 0.7 x 1 x 1.6 mm, (26,6): one loop's midpoint subdivision needs 5,139
  // points, the concentric shells 3,707 and the shells across flat neighbours fewer still. Each
  // rule gets fewer points than the best before it, and the fewest are kept: 367 Steiner points
  // for the surface. Keeping the first rule that conforms (the shells), this test fails (3,985, of
  // them 2,761 in one cube).
  const Surface conforming = ExpectConformingNoise(2, ConnectednessPair::Pair26_6, 12, { 0.7, 1.0, 1.6 });
  EXPECT_GT(conforming.filter->GetNumberOfSubdividedPatches(), 0u);
  EXPECT_LT(conforming.filter->GetNumberOfSteinerPoints(), 1000u);
}

TEST(ConformingMode, WeighsTheShellsWhereMidpointSplitsGaveUp)
{
  // Noise 24^3, seed 26, at 0.7 x 1 x 1.6 mm, (26,6): a loop's midpoint subdivision gives up after
  // its 20,000 points, and the concentric shells conform with 16,540 points in one cube. With the
  // rules weighed (the midpoint splits stopped at 2,000 points, then the shells across flat
  // neighbours and the shells, each with fewer points than the best so far), the surface has 2,368
  // Steiner points, at most 97 in one cube. When the shells were not weighed, this test failed
  // (18,817).
  const Surface conforming = ExpectConformingNoise(26, ConnectednessPair::Pair26_6, 24, { 0.7, 1.0, 1.6 });
  EXPECT_GT(conforming.filter->GetNumberOfSubdividedPatches(), 0u);
  EXPECT_LT(conforming.filter->GetNumberOfSteinerPoints(), 5000u);
}

TEST(ConformingMode, MergesWiderRegionsWhereEverySubdivisionLeftALoop)
{
  // Noise 40^3, seed 6, at 0.7 x 1 x 1.6 mm, (26,6): after the rounds, the merges (regions of up
  // to 64 vertices, 200,000 nodes) and the three subdivisions, one loop is left, and a second
  // attempt that refuses crossing repairs leaves one too. The wide merge (regions of up to 96
  // vertices, 1,000,000 nodes) triangulates it again with facets in the first attempt. Without
  // the wide merge, this test fails.
  ExpectConformingNoise(6, ConnectednessPair::Pair26_6, 40, { 0.7, 1.0, 1.6 });
}

TEST(ConformingMode, RefinesAgainRefusingRepairsWhoseSurfaceCrossesAnotherLoopOfItsCube)
{
  // Integer ties (uniform noise 0 to 5, rounded: `dciso phantom noise --size 24,24,24 --seed 20
  // --spacing 0.7,1,1.6 --pixel-type uchar --range 0,5`), level 2, (18,6): after the rounds, the
  // merges, the untangling and the subdivisions, one loop is left. Where loops are left, the
  // refinement runs again from the start, refusing the repairs whose surface crosses another loop
  // of its cube, and there every loop conforms. Without the second attempt, this test fails. (Its
  // case until 2026-12-22, the first 24^3 voxels of seed 4 at 40^3, conformed only because the
  // crossing test read the position of a point on trial from the slot of the last point taken back;
  // with the point's own position both attempts leave a loop there.)
  auto ties = itk::NoiseImageSource<ImageType>::New();
  ties->SetSeed(20);
  ties->SetMinimum(0);
  ties->SetMaximum(5);
  auto image = dciso::RenderPhantom(ties.GetPointer(), { 24, 24, 24 }, { 0.7, 1.0, 1.6 });
  for (std::size_t i = 0; i < image->GetBufferedRegion().GetNumberOfPixels(); ++i)
  {
    image->GetBufferPointer()[i] = std::round(image->GetBufferPointer()[i]); // as in an integer image
  }
  ExpectConforming({ "ties", image, 2.0 }, ConnectednessPair::Pair18_6);
}

namespace
{
/** A triangulation stand-in for the search: every triangle of vertices 0 to n - 1 is a facet,
 * except those listed (as sorted triples). */
class AllTrianglesBut final : public dciso::FacetQuery
{
public:
  AllTrianglesBut(std::uint32_t n, std::vector<std::array<std::uint32_t, 3>> missing)
    : m_N(n)
    , m_Missing(std::move(missing))
  {
  }
  bool IsFacet(std::uint32_t a, std::uint32_t b, std::uint32_t c) const override
  {
    std::array<std::uint32_t, 3> t{ a, b, c };
    std::sort(t.begin(), t.end());
    return t[0] != t[1] && t[1] != t[2] && t[2] < m_N &&
           std::find(m_Missing.begin(), m_Missing.end(), t) == m_Missing.end();
  }
  void FacetsOnEdge(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t> & out) const override
  {
    out.clear();
    for (std::uint32_t w = 0; w < m_N; ++w)
    {
      if (IsFacet(a, b, w))
      {
        out.push_back(w);
      }
    }
  }

private:
  std::uint32_t m_N;
  std::vector<std::array<std::uint32_t, 3>> m_Missing;
};

/** The disk problem of a hexagon (boundary 0 to 5) with three points inside (6, 7, 8); which of their
 * triangles are facets is the stand-in triangulation's to say. */
dciso::FacetSurfaceProblem HexagonWithThreeInside()
{
  dciso::FacetSurfaceProblem problem;
  for (std::uint32_t k = 0; k < 6; ++k)
  {
    problem.boundary.emplace_back(k, (k + 1) % 6);
  }
  problem.vertices = { 0, 1, 2, 3, 4, 5, 6, 7, 8 };
  problem.faces.assign(9, 0);
  return problem;
}
} // namespace

TEST(FacetSurfaceSearch, GivesARecordedSearchAgainOnlyWhileTheTriangulationAnswersAsBefore)
{
  // No surface has Euler characteristic 3: the search makes its whole node limit.
  dciso::FacetSurfaceProblem problem = HexagonWithThreeInside();
  problem.eulerCharacteristic = 3;
  const std::size_t limit = 4 * dciso::FacetSurfaceSearchMemo::MinimumNodes;
  const AllTrianglesBut all(9, {});
  dciso::FacetSurfaceSearchMemo memo;
  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::size_t nodes = 0;
  EXPECT_FALSE(dciso::FindFacetSurface(problem, all, triangles, limit, &nodes, &memo));
  EXPECT_EQ(nodes, limit);
  EXPECT_EQ(memo.Replays(), 0u);
  // The same search again: given from the memo, with the same outcome and node count.
  nodes = 0;
  EXPECT_FALSE(dciso::FindFacetSurface(problem, all, triangles, limit, &nodes, &memo));
  EXPECT_EQ(nodes, limit);
  EXPECT_EQ(memo.Replays(), 1u);
  EXPECT_EQ(memo.NodesSaved(), limit);
  // Another limit is another search.
  EXPECT_FALSE(dciso::FindFacetSurface(problem, all, triangles, limit + 1, &nodes, &memo));
  EXPECT_EQ(memo.Replays(), 1u);
  // The same problem where boundary edge (0, 1) has no facet: the search ends at its first node,
  // not after the recorded search's limit.
  const AllTrianglesBut noFacetOnTheFirstEdge(
    9, { { 0, 1, 2 }, { 0, 1, 3 }, { 0, 1, 4 }, { 0, 1, 5 }, { 0, 1, 6 }, { 0, 1, 7 }, { 0, 1, 8 } });
  EXPECT_FALSE(dciso::FindFacetSurface(problem, noFacetOnTheFirstEdge, triangles, limit, &nodes, &memo));
  EXPECT_EQ(nodes, 1u);
  EXPECT_EQ(memo.Replays(), 1u);
}

TEST(FacetSurfaceSearch, GivesARecordedSurfaceAgainAndSearchesAgainWhereAFacetItUsedIsGone)
{
  // A disk over the hexagon and the three points inside, with few facets: found after a few
  // hundred nodes (a memo that records searches of any size).
  const dciso::FacetSurfaceProblem problem = HexagonWithThreeInside();
  const std::vector<std::array<std::uint32_t, 3>> facets{
    { 0, 1, 3 }, { 0, 1, 6 }, { 0, 1, 8 }, { 0, 2, 7 }, { 0, 2, 8 }, { 0, 3, 5 }, { 0, 4, 8 }, { 0, 5, 8 }, { 0, 6, 8 },
    { 0, 7, 8 }, { 1, 2, 5 }, { 1, 2, 7 }, { 1, 3, 4 }, { 1, 3, 6 }, { 1, 3, 7 }, { 1, 3, 8 }, { 1, 4, 5 }, { 1, 4, 8 },
    { 1, 5, 6 }, { 1, 5, 7 }, { 1, 6, 8 }, { 2, 3, 6 }, { 2, 3, 7 }, { 2, 3, 8 }, { 2, 4, 5 }, { 2, 4, 6 }, { 2, 5, 6 },
    { 2, 5, 7 }, { 2, 5, 8 }, { 2, 6, 7 }, { 2, 6, 8 }, { 2, 7, 8 }, { 3, 4, 5 }, { 3, 4, 7 }, { 3, 4, 8 }, { 3, 5, 6 },
    { 3, 6, 8 }, { 3, 7, 8 }, { 4, 5, 6 }, { 4, 5, 8 }, { 5, 6, 7 }, { 5, 6, 8 }, { 6, 7, 8 }
  };
  std::vector<std::array<std::uint32_t, 3>> missing;
  for (std::uint32_t a = 0; a < 9; ++a)
    for (std::uint32_t b = a + 1; b < 9; ++b)
      for (std::uint32_t c = b + 1; c < 9; ++c)
        if (std::find(facets.begin(), facets.end(), std::array<std::uint32_t, 3>{ a, b, c }) == facets.end())
          missing.push_back({ a, b, c });
  const AllTrianglesBut some(9, missing);
  const std::size_t limit = 100000;
  std::vector<std::array<std::uint32_t, 3>> fresh, first, again;
  std::size_t freshNodes = 0, nodes = 0;
  ASSERT_TRUE(dciso::FindFacetSurface(problem, some, fresh, limit, &freshNodes));
  ASSERT_GT(freshNodes, 100u);
  dciso::FacetSurfaceSearchMemo memo(1);
  ASSERT_TRUE(dciso::FindFacetSurface(problem, some, first, limit, &nodes, &memo));
  EXPECT_EQ(first, fresh);
  EXPECT_EQ(nodes, freshNodes);
  EXPECT_EQ(memo.Replays(), 0u);
  ASSERT_TRUE(dciso::FindFacetSurface(problem, some, again, limit, &nodes, &memo));
  EXPECT_EQ(again, fresh);
  EXPECT_EQ(nodes, freshNodes);
  EXPECT_EQ(memo.Replays(), 1u);
  // Without one of the surface's facets, the search runs again and finds what a search without a
  // memo finds (another surface, or none).
  std::array<std::uint32_t, 3> used = fresh.front();
  std::sort(used.begin(), used.end());
  missing.push_back(used);
  const AllTrianglesBut fewer(9, missing);
  std::vector<std::array<std::uint32_t, 3>> without, withMemo;
  std::size_t withoutNodes = 0;
  const bool found = dciso::FindFacetSurface(problem, fewer, without, limit, &withoutNodes);
  EXPECT_EQ(dciso::FindFacetSurface(problem, fewer, withMemo, limit, &nodes, &memo), found);
  EXPECT_EQ(withMemo, without);
  EXPECT_EQ(nodes, withoutNodes);
  EXPECT_NE(nodes, freshNodes);
  EXPECT_EQ(memo.Replays(), 1u);
}
