// The whole pipeline, each stage timed, against CGAL's build of the triangulation of the same
// surface vertices in the same run: the conforming surface (which builds and keeps its own
// triangulation), the inner tetrahedra, the Voronoi skeleton, the local thickness, the pruning
// (the default, capped by the mean thickness) and the union-of-balls reconstruction. The stages
// run as `dciso run` runs them: the tetrahedra as flat cells (no ITK cells), the pruning in the
// skeleton's own arrays, the reconstruction from the thickness's raster.
// Rows: Pipeline/<phantom>/n:<size>; the off-centre ellipsoid is the centred one in general
// position (docs/skeleton.md, "The benchmark's ellipsoid flatters the raster").
#include "dcisoBenchmarkSupport.h"

#include "dcisoDelaunayTriangulation.h"
#include "dcisoMedialBalls.h"
#include "dcisoVoronoiSkeleton.h"
#include "itkDelaunayConformingIsoSurfaceFilter.h"
#include "itkInnerDelaunayTetrahedraFilter.h"

#include <utility>

namespace dciso::bench
{
namespace
{
void BM_Pipeline(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  VoxelGrid grid;
  const auto n = image->GetLargestPossibleRegion().GetSize();
  grid.size = { n[0], n[1], n[2] };
  std::vector<std::uint8_t> inner(grid.NumberOfVoxels());
  for (std::size_t i = 0; i < inner.size(); ++i)
  {
    inner[i] = image->GetBufferPointer()[i] >= Level;
  }
  double triangulation = 0, surfaceSeconds = 0, volume = 0, skeleton = 0, pruning = 0, thickness = 0,
         reconstruction = 0, vertices = 0, triangles = 0;
  std::size_t polygons = 0;
  StartFromFreshPages();
  const auto loopStart = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    auto start = std::chrono::steady_clock::now();
    auto surface = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
    surface->SetInput(image);
    surface->SetLevel(Level);
    surface->SetNumberOfWorkUnits(1);
    surface->Update();
    surfaceSeconds = SecondsSince(start);
    const std::vector<double> points = ToArrays(surface->GetOutput()).points;
    vertices = double(points.size() / 3);
    triangles = double(surface->GetOutput()->GetNumberOfCells());
    start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(DelaunayTriangulation::Build(points.data(), points.size() / 3)->NumberOfVertices());
    triangulation = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    auto tetrahedra = itk::InnerDelaunayTetrahedraFilter<SurfaceMesh>::New();
    tetrahedra->SetInput(surface->GetOutput());
    tetrahedra->SetDelaunayTriangulation(surface->GetDelaunayTriangulation());
    tetrahedra->BuildTetrahedronCellsOff(); // as `dciso run`: the stages after it read the flat cells
    tetrahedra->Update();
    volume = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    // As `dciso run`: the angles are measured once pruned (by lambda), in the skeleton's time.
    auto k = BuildVoronoiSkeleton(*tetrahedra->GetInnerCells(), points.data(), SkeletonAngles::Deferred);
    skeleton = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    const auto raster = RasterizeMedialBalls(k, grid, inner);
    const double mean = SummarizeThickness(raster, inner).mean;
    thickness = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    std::vector<std::uint8_t> kept;
    auto pruned = PruneSkeleton(std::move(k), PruningScore::Lambda, DefaultPruningLambda(1.0, mean), nullptr, &kept);
    pruning = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    MeasureSkeletonAngles(pruned, points.data());
    skeleton += SecondsSince(start);
    start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(CompareReconstruction(CoveredByKeptBalls(raster, kept, pruned, grid, inner), inner).both);
    reconstruction = SecondsSince(start);
    polygons = pruned.NumberOfPolygons();
  }
  SetSurfaceCounters(state, image, triangles, SecondsSince(loopStart));
  const double bare = std::max(triangulation, 1e-9);
  state.counters["vertices"] = vertices;
  state.counters["triangulation_s"] = triangulation;
  state.counters["surface_s"] = surfaceSeconds;
  state.counters["volume_s"] = volume;
  state.counters["skeleton_s"] = skeleton;
  state.counters["pruning_s"] = pruning;
  state.counters["thickness_s"] = thickness;
  state.counters["reconstruction_s"] = reconstruction;
  state.counters["pruned_polygons"] = double(polygons);
  // The two ratios: the surface, tetrahedra, skeleton and pruning against the bare
  // triangulation; and the stages after the surface alone.
  state.counters["pipeline_over_triangulation"] = (surfaceSeconds + volume + skeleton + pruning) / bare;
  state.counters["medial_over_triangulation"] = (volume + skeleton + pruning + thickness + reconstruction) / bare;
  state.counters["peak_rss_mb"] = PeakResidentMegabytes();
}
} // namespace

void RegisterPipelineBenchmarks()
{
  for (const Phantom phantom : { Ellipsoid, OffCentreEllipsoid, Bone })
  {
    benchmark::RegisterBenchmark(("Pipeline/" + PhantomName(phantom)).c_str(), BM_Pipeline, phantom)
      ->ArgName("n")
      ->Arg(64)
      ->Arg(256)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Iterations(1);
  }
}

} // namespace dciso::bench
