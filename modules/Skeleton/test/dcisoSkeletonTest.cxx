// The Voronoi skeleton over the shape corpus and all four pairs: the homotopy type of the solid
// (Euler characteristic V - E + F equal to the surface's divided by 2), before and after pruning.
#include "dcisoInnerCells.h"
#include "dcisoMedialBalls.h"
#include "dcisoSkeletonSampling.h"
#include "dcisoThicknessImage.h"
#include "dcisoVoronoiSkeleton.h"
#include "itkInnerDelaunayTetrahedraFilter.h"
#include "itkVoronoiSkeletonFilter.h"

#include "dcisoPhantomCorpus.h"

#include <itkCommand.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <utility>

namespace
{
struct Stages
{
  Surface surface;
  std::shared_ptr<const dciso::InnerCells> inner;
  dciso::VoronoiSkeleton skeleton;
};

Stages RunStages(const CorpusEntry & entry, ConnectednessPair pair)
{
  Stages s;
  s.surface = Extract(entry, pair, TriangulationMode::Conforming);
  auto volume = itk::InnerDelaunayTetrahedraFilter<dciso::SurfaceMesh>::New();
  volume->SetInput(s.surface.filter->GetOutput());
  volume->SetDelaunayTriangulation(s.surface.filter->GetDelaunayTriangulation());
  volume->Update();
  s.inner = volume->GetInnerCells();
  s.skeleton = dciso::BuildVoronoiSkeleton(*s.inner, s.surface.arrays.points.data());
  return s;
}
} // namespace

TEST(VoronoiSkeleton, HasTheHomotopyTypeOfTheSolidBeforeAndAfterPruning)
{
  for (const auto & entry : Corpus())
  {
    for (const auto pair : dciso::AllConnectednessPairs)
    {
      SCOPED_TRACE(entry.name + " pair " + dciso::ToString(pair));
      const Stages s = RunStages(entry, pair);
      const long long solid = s.surface.report.eulerCharacteristic / 2;
      EXPECT_EQ(s.skeleton.EulerCharacteristic(), solid)
        << s.skeleton.NumberOfVertices() << " vertices, " << s.skeleton.NumberOfEdges() << " edges, "
        << s.skeleton.NumberOfPolygons() << " polygons";
      for (const auto score : { dciso::PruningScore::Lambda, dciso::PruningScore::Angle })
      {
        dciso::PruningStatistics statistics;
        // Not 60 degrees: binary data give many angles of exactly 60 (lattice triangles), where
        // the last bit of the arithmetic would decide.
        const double threshold = score == dciso::PruningScore::Lambda ? 2.0 : 65.0;
        const auto pruned = dciso::PruneSkeleton(s.skeleton, score, threshold, &statistics);
        EXPECT_EQ(pruned.EulerCharacteristic(), solid);
        EXPECT_GT(statistics.removedPolygons, 0u);
        EXPECT_LT(pruned.NumberOfPolygons(), s.skeleton.NumberOfPolygons());
      }
    }
  }
}

namespace
{
/** Renumbers the cells of `cells` by a random permutation, and turns each cell's corners by a
 * random even permutation (its orientation unchanged): an order CGAL could have given. */
void Shuffle(dciso::InnerCells & cells, std::mt19937 & random)
{
  const std::size_t n = cells.cells.NumberOfCells();
  std::vector<std::uint32_t> newId(n);
  std::iota(newId.begin(), newId.end(), 0u);
  std::shuffle(newId.begin(), newId.end(), random);
  dciso::InnerCells shuffled = cells;
  const int evenPermutations[12][4] = { { 0, 1, 2, 3 }, { 0, 2, 3, 1 }, { 0, 3, 1, 2 }, { 1, 0, 3, 2 },
                                        { 1, 2, 0, 3 }, { 1, 3, 2, 0 }, { 2, 0, 1, 3 }, { 2, 1, 3, 0 },
                                        { 2, 3, 0, 1 }, { 3, 0, 2, 1 }, { 3, 1, 0, 2 }, { 3, 2, 1, 0 } };
  for (std::size_t c = 0; c < n; ++c)
  {
    const int * turn = evenPermutations[random() % 12];
    for (int k = 0; k < 4; ++k)
    {
      const std::uint32_t m = cells.cells.neighbours[4 * c + turn[k]];
      shuffled.cells.vertices[4 * newId[c] + k] = cells.cells.vertices[4 * c + turn[k]];
      shuffled.cells.neighbours[4 * newId[c] + k] = m == dciso::DelaunayCells::Infinite ? m : newId[m];
    }
    shuffled.inner[newId[c]] = cells.inner[c];
  }
  cells = std::move(shuffled);
}
} // namespace

// CGAL's order of the cells, and of the corners of each, changes from run to run: the same image
// gave skeletons of 276,588 and 276,585 vertices in two runs of `dciso run` before the inner cells
// were put in an order of their vertex ids. The skeleton of the cells in CGAL's order and in a
// shuffled one must be the same, bit for bit; without the canonical order the circumcentres'
// rounding and the pruning's ties differ.
TEST(InnerCells, GiveTheSameSkeletonWhateverCgalsOrderOfCellsAndCorners)
{
  std::mt19937 random(7);
  for (const auto & entry : Corpus())
  {
    if (entry.name != "bone" && entry.name != "integer ties" && entry.name != "noise")
      continue;
    SCOPED_TRACE(entry.name);
    const Surface surface = Extract(entry, ConnectednessPair::Pair6_18, TriangulationMode::Conforming);
    const auto & points = surface.arrays.points;
    const auto & triangles = surface.arrays.triangles;
    auto skeletonOf = [&](bool shuffle)
    {
      auto cells =
        dciso::ClassifyInnerCells(*surface.filter->GetDelaunayTriangulation(), triangles.data(), triangles.size() / 3);
      if (shuffle)
        Shuffle(*cells, random);
      dciso::KeepOnlyInnerCells(*cells);
      dciso::ComputeCellGeometry(cells->cells, points.data(), cells->inner.data());
      const auto skeleton = dciso::BuildVoronoiSkeleton(*cells, points.data());
      return std::make_pair(skeleton, dciso::PruneSkeleton(skeleton, dciso::PruningScore::Lambda, 2.0));
    };
    const auto [skeleton, pruned] = skeletonOf(false);
    for (int trial = 0; trial < 2; ++trial)
    {
      const auto [other, otherPruned] = skeletonOf(true);
      for (const auto & [a, b] : { std::make_pair(&skeleton, &other), std::make_pair(&pruned, &otherPruned) })
      {
        EXPECT_EQ(a->points, b->points);
        EXPECT_EQ(a->radii, b->radii);
        EXPECT_EQ(a->polygonOffsets, b->polygonOffsets);
        EXPECT_EQ(a->polygonVertices, b->polygonVertices);
        EXPECT_EQ(a->edges, b->edges);
      }
    }
  }
}

namespace
{
/** Surface, inner cells, skeleton pruned with the default lambda, and its balls on the grid. */
struct MedialAxis
{
  Stages stages;
  dciso::VoronoiSkeleton pruned;
  dciso::VoxelGrid grid;
  std::vector<std::uint8_t> inner;
  dciso::MedialBallRaster raster;
};

MedialAxis ComputeMedialAxis(const CorpusEntry & entry)
{
  MedialAxis m;
  m.stages = RunStages(entry, ConnectednessPair::Pair6_18);
  const auto & spacing = entry.image->GetSpacing();
  const double h = std::max({ spacing[0], spacing[1], spacing[2] });
  m.pruned = dciso::PruneSkeleton(m.stages.skeleton, dciso::PruningScore::Lambda, dciso::DefaultPruningLambda(h));
  m.grid.size = dciso::test::SizeOf(entry.image.GetPointer());
  m.grid.geometry = dciso::IndexToPhysical::FromSpacing({ spacing[0], spacing[1], spacing[2] });
  m.inner = dciso::test::InnerFlags(entry.image.GetPointer(), entry.level);
  m.raster = dciso::RasterizeMedialBalls(m.stages.skeleton, m.grid, m.inner);
  return m;
}

/** A grey image of a solid given by a signed distance d(x) in mm (positive inside): the level set
 * 100 of 100 + 20 d / h is the solid's boundary. */
template<typename F>
CorpusEntry SignedDistanceImage(const std::string & name, std::array<unsigned, 3> size, double h, F && distance)
{
  auto image = ImageType::New();
  ImageType::SizeType s{ { size[0], size[1], size[2] } };
  image->SetRegions(s);
  const double spacing[3] = { h, h, h };
  image->SetSpacing(spacing);
  image->Allocate();
  for (unsigned z = 0; z < size[2]; ++z)
    for (unsigned y = 0; y < size[1]; ++y)
      for (unsigned x = 0; x < size[0]; ++x)
        image->GetBufferPointer()[x + size[0] * (y + size[1] * z)] =
          static_cast<float>(100 + 20 * distance(x * h, y * h, z * h) / h);
  return { name, image, 100 };
}

/** The mean deviation of the thickness from `expected` over the inner voxels `keep` selects, and
 * the share of them within `tolerance` of it. */
template<typename F>
std::pair<double, double> ThicknessError(const MedialAxis & m, double expected, double tolerance, F && keep)
{
  double sum = 0;
  std::size_t n = 0, within = 0;
  for (std::size_t z = 0; z < m.grid.size[2]; ++z)
    for (std::size_t y = 0; y < m.grid.size[1]; ++y)
      for (std::size_t x = 0; x < m.grid.size[0]; ++x)
      {
        const std::size_t o = x + m.grid.size[0] * (y + m.grid.size[1] * z);
        if (m.inner[o] && keep(x, y, z))
        {
          sum += m.raster.thickness[o];
          within += std::abs(m.raster.thickness[o] - expected) <= tolerance;
          ++n;
        }
      }
  return { n ? sum / n - expected : HUGE_VAL, n ? double(within) / n : 0.0 };
}
} // namespace

/** The share of voxels whose thickness must lie within a voxel of the truth: the surface is
 * polygonal, and a voxel just inside it can be reached only by a smaller ball. */
constexpr double MostVoxels = 0.95;

TEST(LocalThickness, OfASlabACylinderAndASphereIsTheirAnalyticThickness)
{
  const double h = 0.5;
  {
    // A slab 6 mm thick across the image: T on the middle 80 % of its extent, within a voxel.
    const unsigned n = 60;
    const double z0 = 0.5 * (24 - 1) * h + 0.13;
    const auto slab =
      SignedDistanceImage("slab", { n, n, 24 }, h, [&](double, double, double z) { return 3.0 - std::abs(z - z0); });
    const MedialAxis m = ComputeMedialAxis(slab);
    const auto [mean, within] = ThicknessError(m,
                                               6.0,
                                               h,
                                               [&](std::size_t x, std::size_t y, std::size_t) {
                                                 return x >= n / 10 && x < n - n / 10 && y >= n / 10 && y < n - n / 10;
                                               });
    EXPECT_LT(std::abs(mean), h) << "mean thickness off by " << mean << " mm";
    EXPECT_GE(within, MostVoxels) << "voxels within a voxel of the thickness";
  }
  {
    // A cylinder of radius 4 mm along z: 2r on the middle 80 % of its length.
    const unsigned n = 24, length = 50;
    const double c = 0.5 * (n - 1) * h + 0.11;
    const auto cylinder = SignedDistanceImage(
      "cylinder", { n, n, length }, h, [&](double x, double y, double) { return 4.0 - std::hypot(x - c, y - c); });
    const MedialAxis m = ComputeMedialAxis(cylinder);
    const auto [mean, within] = ThicknessError(
      m, 8.0, h, [&](std::size_t, std::size_t, std::size_t z) { return z >= length / 10 && z < length - length / 10; });
    EXPECT_LT(std::abs(mean), h) << "mean thickness off by " << mean << " mm";
    EXPECT_GE(within, MostVoxels) << "voxels within a voxel of the thickness";
  }
  {
    // A sphere of radius 5 mm: 2R everywhere.
    auto sphere = itk::EllipsoidImageSource<ImageType>::New();
    sphere->SetRadius(5.0);
    const CorpusEntry entry{ "sphere", dciso::RenderPhantom(sphere.GetPointer(), { 26, 26, 26 }, { h, h, h }), 100 };
    const MedialAxis m = ComputeMedialAxis(entry);
    const auto [mean, within] = ThicknessError(m, 10.0, h, [](std::size_t, std::size_t, std::size_t) { return true; });
    EXPECT_LT(std::abs(mean), h) << "mean thickness off by " << mean << " mm";
    EXPECT_GE(within, MostVoxels) << "voxels within a voxel of the thickness";
    EXPECT_EQ(m.pruned.EulerCharacteristic(), 1);
    // As an ITK image on the input's grid: the centre voxel holds 2R too.
    const auto image = dciso::MakeThicknessImage(m.raster, m.grid);
    EXPECT_EQ(image->GetSpacing()[0], h);
    EXPECT_EQ(image->GetLargestPossibleRegion().GetSize()[2], 26u);
    EXPECT_NEAR(image->GetPixel({ { 13, 13, 13 } }), 10.0, h);
  }
}

TEST(LocalThickness, OfTheBonePhantomIsThePlateThicknessItsGeneratorMeans)
{
  // Gyroid plates 0.58 mm thick (the generator's mean of 2 tau / |grad g| over its samples in the
  // plates) at 0.125 mm voxels, the container centred in the image. Measured: the mean local
  // thickness is 4.6 % above it there, 14 % at 0.25 mm voxels (plates 2.3 voxels thick).
  auto bone = itk::TrabecularBoneImageSource<ImageType>::New();
  const double h = 0.125;
  const unsigned n = 68;
  dciso::TrabecularParameters p;
  p.containerRadius = 4;
  p.period = 6;
  p.porosity = 0.7;
  p.noiseAmplitude = 0.0;
  p.center = { 0.5 * (n - 1) * h, 0.5 * (n - 1) * h, 0.5 * (n - 1) * h };
  bone->SetTrabecularParameters(p);
  const CorpusEntry entry{ "bone", dciso::RenderPhantom(bone.GetPointer(), { n, n, n }, { h, h, h }), 100 };
  nlohmann::json facts;
  dciso::MakeTrabecularBone(p)->DescribeFacts(facts);
  const double plate = facts["plate_thickness_mean"].get<double>();
  const MedialAxis m = ComputeMedialAxis(entry);
  const auto statistics = dciso::SummarizeThickness(m.raster, m.inner);
  EXPECT_NEAR(statistics.mean / plate, 1.0, 0.10)
    << "mean " << statistics.mean << " mm against the generator's plate " << plate << " mm";
  EXPECT_LT(statistics.voxelsWithoutBall, statistics.voxels / 100);
}

TEST(SkeletonPruning, CollapsesKeepTheHomotopyTypeWhereThresholdingAloneDoesNot)
{
  // Removing every polygon and edge that scores below the threshold is not a collapse: on the
  // ellipsoid it changes the Euler characteristic. Peeling only free faces does not.
  const auto & entry = Corpus().front();
  const Stages s = RunStages(entry, ConnectednessPair::Pair6_18);
  const double threshold = dciso::DefaultPruningLambda(1.0);
  const auto & k = s.skeleton;
  std::size_t polygonsKept = 0, edgesKept = 0;
  for (std::size_t f = 0; f < k.NumberOfPolygons(); ++f)
  {
    polygonsKept += k.polygonLambda[f] >= threshold;
  }
  for (std::size_t e = 0; e < k.NumberOfEdges(); ++e)
  {
    edgesKept += k.edgeLambda[e] >= threshold;
  }
  const long long thresholded = static_cast<long long>(k.NumberOfVertices()) - static_cast<long long>(edgesKept) +
                                static_cast<long long>(polygonsKept);
  EXPECT_NE(thresholded, 1) << "thresholding alone kept the ball's Euler characteristic here";
  dciso::PruningStatistics statistics;
  const auto pruned = dciso::PruneSkeleton(k, dciso::PruningScore::Lambda, threshold, &statistics);
  EXPECT_EQ(pruned.EulerCharacteristic(), 1);
  EXPECT_GT(statistics.removedPolygons, k.NumberOfPolygons() / 10);
  // Every remaining polygon or dangling edge either scores at least the threshold or has no free
  // side left to be peeled from.
  EXPECT_EQ(pruned.NumberOfPolygons() + statistics.removedPolygons, k.NumberOfPolygons());
  EXPECT_EQ(pruned.NumberOfEdges() + statistics.removedEdges, k.NumberOfEdges());
  EXPECT_EQ(pruned.NumberOfVertices() + statistics.removedVertices, k.NumberOfVertices());
}

TEST(SkeletonPruning, InTheSkeletonsOwnArraysGivesTheSameSkeletonAsACopy)
{
  // The in-place compaction (a skeleton handed over with std::move) moves every element forward
  // in its own arrays; it must give the out-of-place result, array for array, whether the pruning
  // removes little or most of the skeleton.
  for (const auto & entry : Corpus())
  {
    if (entry.name != "bone" && entry.name != "integer ties" && entry.name != "noise")
      continue;
    const Stages s = RunStages(entry, ConnectednessPair::Pair6_18);
    for (const double threshold : { 0.3, 1.0, 3.0 })
    {
      SCOPED_TRACE(entry.name + " lambda " + std::to_string(threshold));
      dciso::PruningStatistics copied, moved;
      const auto a = dciso::PruneSkeleton(s.skeleton, dciso::PruningScore::Lambda, threshold, &copied);
      dciso::VoronoiSkeleton handedOver = s.skeleton;
      const auto b = dciso::PruneSkeleton(std::move(handedOver), dciso::PruningScore::Lambda, threshold, &moved);
      EXPECT_GT(copied.removedPolygons, 0u);
      EXPECT_EQ(copied.removedPolygons, moved.removedPolygons);
      EXPECT_EQ(copied.removedVertices, moved.removedVertices);
      EXPECT_EQ(a.points, b.points);
      EXPECT_EQ(a.radii, b.radii);
      EXPECT_EQ(a.edges, b.edges);
      EXPECT_EQ(a.edgeGenerators, b.edgeGenerators);
      EXPECT_EQ(a.edgeLambda, b.edgeLambda);
      EXPECT_EQ(a.edgeAngle, b.edgeAngle);
      EXPECT_EQ(a.polygonOffsets, b.polygonOffsets);
      EXPECT_EQ(a.polygonVertices, b.polygonVertices);
      EXPECT_EQ(a.polygonSides, b.polygonSides);
      EXPECT_EQ(a.polygonGenerators, b.polygonGenerators);
      EXPECT_EQ(a.polygonLambda, b.polygonLambda);
      EXPECT_EQ(a.polygonAngle, b.polygonAngle);
      // The sides are renumbered in the compaction, not searched: a fresh index must agree.
      dciso::VoronoiSkeleton indexed = b;
      indexed.IndexPolygonSides();
      EXPECT_EQ(indexed.polygonSides, b.polygonSides);
    }
  }
}

TEST(SkeletonAngles, MeasuredOnceTheLambdaPruningRanAreTheWholeSkeletonsAngles)
{
  // `dciso run` measures the angles of what the lambda pruning keeps, from the elements'
  // generators: they must be the values measured on the whole skeleton, to the last bit, in the
  // copy and in the in-place pruning.
  for (const auto & entry : Corpus())
  {
    if (entry.name != "bone" && entry.name != "integer ties" && entry.name != "noise")
      continue;
    SCOPED_TRACE(entry.name);
    const Stages s = RunStages(entry, ConnectednessPair::Pair6_18);
    const double * points = s.surface.arrays.points.data();
    const auto deferred = dciso::BuildVoronoiSkeleton(*s.inner, points, dciso::SkeletonAngles::Deferred);
    ASSERT_TRUE(s.skeleton.HasAngles());
    EXPECT_FALSE(deferred.HasAngles());
    EXPECT_THROW(dciso::PruneSkeleton(deferred, dciso::PruningScore::Angle, 60.0), std::logic_error);
    EXPECT_EQ(deferred.edgeGenerators, s.skeleton.edgeGenerators);
    const auto whole = dciso::PruneSkeleton(s.skeleton, dciso::PruningScore::Lambda, 1.0);
    auto copied = dciso::PruneSkeleton(deferred, dciso::PruningScore::Lambda, 1.0);
    auto moved = dciso::PruneSkeleton(dciso::VoronoiSkeleton(deferred), dciso::PruningScore::Lambda, 1.0);
    ASSERT_GT(whole.NumberOfEdges(), 0u);
    ASSERT_GT(whole.NumberOfPolygons(), 0u);
    for (auto * pruned : { &copied, &moved })
    {
      EXPECT_FALSE(pruned->HasAngles());
      dciso::MeasureSkeletonAngles(*pruned, points);
      EXPECT_EQ(pruned->edges, whole.edges);
      EXPECT_EQ(pruned->edgeAngle, whole.edgeAngle);
      EXPECT_EQ(pruned->polygonVertices, whole.polygonVertices);
      EXPECT_EQ(pruned->polygonAngle, whole.polygonAngle);
    }
  }
}

// Every member compiles.
template class itk::VoronoiSkeletonFilter<dciso::SurfaceMesh>;
template class itk::SkeletonPruningFilter<dciso::SurfaceMesh>;

/** Counts the runs of a filter (its StartEvents) from the moment it is attached. */
class RunCounter : public itk::Command
{
public:
  ITK_DISALLOW_COPY_AND_MOVE(RunCounter);
  using Pointer = itk::SmartPointer<RunCounter>;
  itkNewMacro(RunCounter);
  int runs{ 0 };
  void Execute(itk::Object *, const itk::EventObject &) override { ++runs; }
  void Execute(const itk::Object *, const itk::EventObject &) override { ++runs; }

protected:
  RunCounter() = default;
};

RunCounter::Pointer CountRuns(itk::Object * filter)
{
  auto counter = RunCounter::New();
  filter->AddObserver(itk::StartEvent(), counter);
  return counter;
}

TEST(SkeletonFilters, RunAsAnItkPipelineFromTheSurfaceToThePrunedSkeleton)
{
  const auto & entry =
    *std::find_if(Corpus().begin(), Corpus().end(), [](const auto & e) { return e.name == "torus"; });
  const Stages s = RunStages(entry, ConnectednessPair::Pair18_6);
  // A filter runs again only when something upstream changed: the surface ran once already.
  const auto surfaceRuns = CountRuns(s.surface.filter);
  auto volume = itk::InnerDelaunayTetrahedraFilter<dciso::SurfaceMesh>::New();
  volume->SetInput(s.surface.filter->GetOutput());
  volume->SetDelaunayTriangulation(s.surface.filter->GetDelaunayTriangulation());
  auto skeleton = itk::VoronoiSkeletonFilter<dciso::SurfaceMesh>::New();
  skeleton->SetInput(volume->GetOutput());
  const auto volumeRuns = CountRuns(volume), skeletonRuns = CountRuns(skeleton);
  volume->Update();
  skeleton->SetInnerCells(volume->GetInnerCells());
  skeleton->Update();
  const auto * mesh = skeleton->GetOutput();
  const auto & k = *skeleton->GetSkeleton();
  EXPECT_EQ(k.EulerCharacteristic(), 0); // a solid torus
  EXPECT_EQ(mesh->GetNumberOfPoints(), k.NumberOfVertices());
  EXPECT_EQ(mesh->GetNumberOfCells(), k.NumberOfPolygons() + k.NumberOfDanglingEdges());
  EXPECT_EQ(mesh->GetPointData()->Size(), k.NumberOfVertices());
  // Every point datum is the radius of an empty ball through the cell's points: positive.
  for (auto it = mesh->GetPointData()->Begin(); it != mesh->GetPointData()->End(); ++it)
  {
    ASSERT_GT(it.Value(), 0.0);
  }
  auto pruning = itk::SkeletonPruningFilter<dciso::SurfaceMesh>::New();
  pruning->SetInput(skeleton->GetOutput());
  pruning->SetSkeleton(skeleton->GetSkeleton());
  pruning->Update();
  EXPECT_DOUBLE_EQ(pruning->GetAppliedThreshold(), dciso::DefaultPruningLambda(1.0));
  const auto & pruned = *pruning->GetPrunedSkeleton();
  EXPECT_EQ(pruned.EulerCharacteristic(), 0);
  EXPECT_EQ(pruning->GetOutput()->GetNumberOfCells(), pruned.NumberOfPolygons() + pruned.NumberOfDanglingEdges());
  EXPECT_EQ(pruning->GetStatistics().removedPolygons, k.NumberOfPolygons() - pruned.NumberOfPolygons());
  // The kept flags name the pruned skeleton's vertices, in order.
  const auto & kept = pruning->GetKeptVertices();
  ASSERT_EQ(kept.size(), k.NumberOfVertices());
  for (std::size_t v = 0, i = 0; v < kept.size(); ++v)
  {
    if (kept[v])
    {
      ASSERT_LT(i, pruned.NumberOfVertices());
      EXPECT_EQ(pruned.radii[i++], k.radii[v]);
    }
  }
  EXPECT_EQ(std::size_t(std::count(kept.begin(), kept.end(), 1)), pruned.NumberOfVertices());
  pruning->SetScore(dciso::PruningScore::Angle);
  pruning->SetThreshold(45.0);
  pruning->Update();
  EXPECT_EQ(pruning->GetPrunedSkeleton()->EulerCharacteristic(), 0);
  EXPECT_DOUBLE_EQ(pruning->GetAppliedThreshold(), 45.0);
  EXPECT_EQ(surfaceRuns->runs, 0) << "a downstream update ran the surface filter again";
  EXPECT_EQ(volumeRuns->runs, 1);
  EXPECT_EQ(skeletonRuns->runs, 1);
}

TEST(VoronoiSkeleton, MergesTheCircumcentresOfCosphericalCellsSoThatNoEdgeHasZeroLength)
{
  // Binary and integer data put C-vertices on exactly cospherical sets: several inner cells share
  // one circumsphere, hence one Voronoi vertex. Kept apart, they would be joined by edges of
  // length 0 (the Euler characteristic would not show it: one vertex and one edge more).
  for (const char * name : { "binary ellipsoid", "integer ties" })
  {
    const auto & entry =
      *std::find_if(Corpus().begin(), Corpus().end(), [&](const auto & e) { return e.name == name; });
    for (const auto pair : dciso::AllConnectednessPairs)
    {
      SCOPED_TRACE(std::string(name) + " pair " + dciso::ToString(pair));
      const Stages s = RunStages(entry, pair);
      std::size_t cospherical = 0;
      for (std::size_t c = 0; c < s.inner->cells.NumberOfCells(); ++c)
      {
        cospherical += s.inner->inner[c] && s.inner->cells.cospherical[c] != 0;
      }
      EXPECT_GT(cospherical, 0u) << "the input has no cospherical inner cells: the test would prove nothing";
      std::size_t zeroLength = 0;
      for (const auto & e : s.skeleton.edges)
      {
        const double * p = &s.skeleton.points[3 * e[0]];
        const double * q = &s.skeleton.points[3 * e[1]];
        zeroLength += p[0] == q[0] && p[1] == q[1] && p[2] == q[2];
      }
      EXPECT_EQ(zeroLength, 0u);
      EXPECT_LT(s.skeleton.NumberOfVertices(), s.inner->numberOfInnerCells);
    }
  }
}

// The distance to a point set, used for the sheet-to-skeleton Hausdorff distance, against a scan
// of every point: for a set small enough to be scanned and for one searched by rings of buckets,
// with queries inside the set's extent and far beyond it (many empty rings).
TEST(PointSetDistance, IsTheDistanceToTheNearestPoint)
{
  std::mt19937 random(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const std::size_t count : { std::size_t(3), std::size_t(5000) })
  {
    std::vector<std::array<double, 3>> points(count);
    for (auto & p : points)
      p = { 4 * unit(random), 2 * unit(random), unit(random) };
    const dciso::PointSetDistance distance(points, 0.25);
    for (int q = 0; q < 300; ++q)
    {
      const double scale = q % 3 == 0 ? 12.0 : 5.0;
      const std::array<double, 3> x{ scale * unit(random), scale * unit(random), scale * unit(random) };
      double expected = HUGE_VAL;
      for (const auto & p : points)
        expected = std::min(expected, std::hypot(x[0] - p[0], x[1] - p[1], x[2] - p[2]));
      ASSERT_NEAR(distance.Distance(x), expected, 1e-12 * (1 + expected)) << count << " points, query " << q;
    }
  }
}

namespace
{
// Random balls of 0.3 to 9 mm (small and large ones, overlapping, some reaching out of the grid)
// on random inner voxels of an anisotropic grid under an oblique direction. Random radii put no
// voxel centre on a sphere to rounding, and make no two balls equal.
struct RandomBalls
{
  dciso::VoxelGrid grid;
  std::vector<std::uint8_t> inner;
  dciso::VoronoiSkeleton balls;

  RandomBalls()
  {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    grid.size = { 141, 23, 17 }; // rows of three 64-bit words
    const double c = std::cos(0.4), s = std::sin(0.4);
    grid.geometry =
      dciso::IndexToPhysical({ -12.5, 40.25, 3.0 }, { 0.7, 1.0, 1.6 }, { { { c, -s, 0 }, { s, c, 0 }, { 0, 0, 1 } } });
    inner.resize(grid.NumberOfVoxels());
    for (auto & v : inner)
      v = unit(random) < 0.7 ? 1 : 0;
    for (int b = 0; b < 1500; ++b)
    {
      const auto p = grid.geometry.Apply({ unit(random) * 140, unit(random) * 22, unit(random) * 16 });
      for (const double x : p)
        balls.points.push_back(x);
      balls.radii.push_back(b % 3 == 0 ? 3 + 6 * unit(random) : 0.3 + 2.5 * unit(random));
    }
  }

  /** Is ball b centred in an inner voxel (the balls the raster uses)? */
  bool CentredInside(const dciso::VoronoiSkeleton & s, std::size_t b) const
  {
    const auto home = grid.geometry.Inverse({ s.points[3 * b], s.points[3 * b + 1], s.points[3 * b + 2] });
    std::array<long, 3> h;
    for (int a = 0; a < 3; ++a)
    {
      h[a] = std::lround(home[a]);
      if (h[a] < 0 || h[a] >= long(grid.size[a]))
        return false;
    }
    return inner[h[0] + grid.size[0] * (h[1] + grid.size[1] * h[2])] != 0;
  }

  /** Calls f(o) for each voxel o whose centre lies in ball b of s. */
  template<typename F>
  void ForEachVoxelIn(const dciso::VoronoiSkeleton & s, std::size_t b, F && f) const
  {
    const std::array<double, 3> centre{ s.points[3 * b], s.points[3 * b + 1], s.points[3 * b + 2] };
    for (std::size_t o = 0; o < grid.NumberOfVoxels(); ++o)
    {
      const std::size_t x = o % grid.size[0], y = o / grid.size[0] % grid.size[1], z = o / grid.size[0] / grid.size[1];
      const auto p = grid.geometry.Apply({ double(x), double(y), double(z) });
      if (std::hypot(p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]) <= s.radii[b])
        f(o);
    }
  }
};
} // namespace

// The rasterisation of the medial balls against a direct test of every voxel against every ball.
// Thickness is the largest diameter of a ball centred in an inner voxel that holds the voxel's
// centre; covered, whether one does; largestBall, which ball that is.
TEST(MedialBalls, RasterIsTheLargestBallAtEveryVoxel)
{
  const RandomBalls r;
  const auto & grid = r.grid;
  std::vector<float> thickness(grid.NumberOfVoxels(), 0.0f);
  std::vector<std::uint8_t> covered(grid.NumberOfVoxels(), 0);
  std::vector<std::uint32_t> largest(grid.NumberOfVoxels(), dciso::MedialBallRaster::NoBall);
  std::size_t used = 0;
  for (std::size_t b = 0; b < r.balls.NumberOfVertices(); ++b)
  {
    if (!r.CentredInside(r.balls, b))
      continue;
    ++used;
    r.ForEachVoxelIn(r.balls,
                     b,
                     [&](std::size_t o)
                     {
                       covered[o] = 1;
                       if (largest[o] == dciso::MedialBallRaster::NoBall ||
                           r.balls.radii[b] > r.balls.radii[largest[o]])
                         largest[o] = std::uint32_t(b);
                       if (r.inner[o])
                         thickness[o] = std::max(thickness[o], static_cast<float>(2 * r.balls.radii[b]));
                     });
  }
  // On one thread, and on three (slabs of 16 slices: two slabs here, split at slice 16).
  std::size_t coveredVoxels = 0;
  for (const unsigned threads : { 1u, 3u })
  {
    const auto raster = dciso::RasterizeMedialBalls(r.balls, grid, r.inner, threads);
    EXPECT_EQ(raster.ballsUsed, used);
    coveredVoxels = 0;
    for (std::size_t o = 0; o < grid.NumberOfVoxels(); ++o)
    {
      coveredVoxels += covered[o];
      ASSERT_EQ(raster.covered[o], covered[o]) << "voxel " << o << ", " << threads << " threads";
      ASSERT_EQ(raster.thickness[o], thickness[o]) << "voxel " << o << ", " << threads << " threads";
      ASSERT_EQ(raster.largestBall[o], largest[o]) << "voxel " << o << ", " << threads << " threads";
    }
  }
  EXPECT_GT(coveredVoxels, grid.NumberOfVoxels() / 2);
  EXPECT_LT(coveredVoxels, grid.NumberOfVoxels());
}

// The reconstruction after a pruning, from the whole skeleton's raster, against a direct test of
// every voxel against every kept ball. Half the balls are kept, at random: the voxels whose
// largest ball went are painted again, and some of them are still covered (by a smaller kept
// ball) while others are not. With the repainting switched off (each voxel whose largest ball
// went left uncovered), the flags differ.
TEST(MedialBalls, UnionOfTheKeptBallsIsPaintedAgainWhereTheLargestBallWent)
{
  const RandomBalls r;
  const auto & grid = r.grid;
  std::mt19937 random(5);
  std::vector<std::uint8_t> kept(r.balls.NumberOfVertices());
  dciso::VoronoiSkeleton pruned;
  for (std::size_t b = 0; b < kept.size(); ++b)
  {
    kept[b] = random() % 2;
    if (kept[b])
    {
      pruned.points.insert(pruned.points.end(), r.balls.points.begin() + 3 * b, r.balls.points.begin() + 3 * b + 3);
      pruned.radii.push_back(r.balls.radii[b]);
    }
  }
  std::vector<std::uint8_t> covered(grid.NumberOfVoxels(), 0);
  for (std::size_t b = 0; b < pruned.NumberOfVertices(); ++b)
  {
    if (r.CentredInside(pruned, b))
      r.ForEachVoxelIn(pruned, b, [&](std::size_t o) { covered[o] = 1; });
  }
  for (const unsigned threads : { 1u, 3u })
  {
    const auto whole = dciso::RasterizeMedialBalls(r.balls, grid, r.inner, threads);
    const auto again = dciso::CoveredByKeptBalls(whole, kept, pruned, grid, r.inner, threads);
    std::size_t stillCovered = 0, uncovered = 0;
    for (std::size_t o = 0; o < grid.NumberOfVoxels(); ++o)
    {
      ASSERT_EQ(again[o], covered[o]) << "voxel " << o << ", " << threads << " threads";
      const bool lost = whole.covered[o] && !kept[whole.largestBall[o]];
      stillCovered += lost && covered[o];
      uncovered += lost && !covered[o];
    }
    EXPECT_GT(stillCovered, 100u);
    EXPECT_GT(uncovered, 100u);
  }
  std::vector<std::uint8_t> wrong(kept.size() + 1, 1);
  EXPECT_THROW(
    dciso::CoveredByKeptBalls(dciso::RasterizeMedialBalls(r.balls, grid, r.inner), wrong, pruned, grid, r.inner),
    std::invalid_argument);
  auto inconsistent = dciso::RasterizeMedialBalls(r.balls, grid, r.inner);
  inconsistent.largestBall.assign(grid.NumberOfVoxels(), dciso::MedialBallRaster::NoBall);
  EXPECT_THROW(dciso::CoveredByKeptBalls(inconsistent, kept, pruned, grid, r.inner), std::invalid_argument);
}

// The same on real skeletons (the corpus: ellipsoids, the torus, bone, noise), pruned by lambda:
// the reconstruction from the whole skeleton's raster is the raster of the pruned skeleton itself.
TEST(MedialBalls, UnionOfTheKeptBallsIsThePrunedSkeletonsOwnUnion)
{
  std::size_t lostInCorpus = 0;
  for (const auto & entry : Corpus())
  {
    SCOPED_TRACE(entry.name);
    const Stages s = RunStages(entry, ConnectednessPair::Pair6_18);
    dciso::VoxelGrid grid;
    grid.size = dciso::test::SizeOf(entry.image.GetPointer());
    const auto & spacing = entry.image->GetSpacing();
    grid.geometry = dciso::IndexToPhysical::FromSpacing({ spacing[0], spacing[1], spacing[2] });
    const auto inner = dciso::test::InnerFlags(entry.image.GetPointer(), entry.level);
    std::vector<std::uint8_t> kept;
    const auto pruned = dciso::PruneSkeleton(s.skeleton, dciso::PruningScore::Lambda, 2.0, nullptr, &kept);
    ASSERT_EQ(kept.size(), s.skeleton.NumberOfVertices());
    const auto whole = dciso::RasterizeMedialBalls(s.skeleton, grid, inner);
    const auto again = dciso::CoveredByKeptBalls(whole, kept, pruned, grid, inner);
    const auto direct = dciso::RasterizeMedialBalls(pruned, grid, inner);
    std::size_t lost = 0;
    for (std::size_t o = 0; o < inner.size(); ++o)
    {
      ASSERT_EQ(again[o], direct.covered[o]) << "voxel " << o;
      lost += whole.covered[o] && !kept[whole.largestBall[o]];
    }
    lostInCorpus += lost;
  }
  // Measured: bone 583 voxels, noise 581, integer ties 338, the anisotropic ellipsoid 16; none on
  // the smooth isotropic shapes, where the pruning takes no ball that is the largest anywhere.
  EXPECT_GT(lostInCorpus, 1000u) << "too few voxels lost their largest ball to try the repainting";
}
