// The iso-surface against its peers on the same volumes, in the same run, on one thread:
// vtkFlyingEdges3D and vtkMarchingCubes. Counters: voxels per second (items_per_second),
// ns_per_cube (per 8-cube of the grid), triangles.
#include "dcisoDelaunayTriangulation.h"
#include "dcisoIsoSurfaceExtractor.h"
#include "dcisoMedialBalls.h"
#include "dcisoVoronoiSkeleton.h"
#include "itkDelaunayConformingIsoSurfaceFilter.h"
#include "itkImplicitShapeImageSource.h"
#include "itkInnerDelaunayTetrahedraFilter.h"

#include <itkMultiThreaderBase.h>
#include <vtkFlyingEdges3D.h>
#include <vtkFloatArray.h>
#include <vtkImageData.h>
#include <vtkMarchingCubes.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

#include <benchmark/benchmark.h>

#include <chrono>
#include <map>
#include <memory>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace
{
using ImageType = itk::Image<float, 3>;

enum Phantom
{
  Ellipsoid = 0,
  Bone = 1
};

/** Phantoms are rendered once per size and kept for the whole run. */
const ImageType * PhantomImage(Phantom phantom, unsigned n)
{
  static std::map<std::pair<int, unsigned>, ImageType::Pointer> cache;
  auto & image = cache[{ phantom, n }];
  if (!image)
  {
    ImageType::SizeType size;
    size.Fill(n);
    itk::ImplicitShapeImageSource<ImageType>::Pointer source;
    if (phantom == Ellipsoid)
    {
      auto s = itk::EllipsoidImageSource<ImageType>::New();
      s->SetSemiAxes({ 0.45 * n, 0.35 * n, 0.25 * n });
      source = s;
    }
    else
    {
      auto s = itk::TrabecularBoneImageSource<ImageType>::New();
      dciso::TrabecularParameters p;
      p.containerRadius = 0.48 * n;
      p.period = n / 8.0;
      p.porosity = 0.7;
      s->SetTrabecularParameters(p);
      s->SetBlurSigma(0.7);
      s->SetNoiseSigma(2.0);
      source = s;
    }
    source->SetSize(size);
    source->Update();
    image = source->GetOutput();
    image->DisconnectPipeline();
  }
  return image;
}

/** Hands the memory freed by earlier benchmarks back to the system, so that the next one starts
 * from fresh pages, as a new `dciso` process does. Without it, whichever of the conforming mode and
 * its peer ran second reused the pages of the first one's triangulation (2 GB on bone 256^3), and
 * on this machine that alone moved the one-thread ratio between 1.16 and 1.37. */
void StartFromFreshPages()
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

vtkSmartPointer<vtkImageData> AsVtk(const ImageType * image)
{
  const auto n = image->GetLargestPossibleRegion().GetSize();
  auto data = vtkSmartPointer<vtkImageData>::New();
  data->SetDimensions(int(n[0]), int(n[1]), int(n[2]));
  auto scalars = vtkSmartPointer<vtkFloatArray>::New();
  scalars->SetArray(const_cast<float *>(image->GetBufferPointer()), vtkIdType(n[0] * n[1] * n[2]), 1);
  data->GetPointData()->SetScalars(scalars);
  return data;
}

double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/** Counters of a surface benchmark whose timed loop took `loopSeconds` in all. ns_per_cube is a
 * plain number of nanoseconds: as an inverted rate Google Benchmark printed 4.66 ns as "4.66s". */
void SetCounters(benchmark::State & state, const ImageType * image, double triangles, double loopSeconds)
{
  const auto n = image->GetLargestPossibleRegion().GetSize();
  const double voxels = double(n[0]) * n[1] * n[2];
  const double cubes = double(n[0] - 1) * (n[1] - 1) * (n[2] - 1);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * voxels));
  state.counters["ns_per_cube"] = loopSeconds * 1e9 / (double(state.iterations()) * cubes);
  state.counters["triangles"] = triangles;
  state.SetComplexityN(static_cast<int64_t>(voxels));
}

/** Our construction, hull mode, as arrays (what the algorithm costs). */
void BM_HullSurfaceCore(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(Phantom(phantom), unsigned(state.range(0)));
  const auto n = image->GetLargestPossibleRegion().GetSize();
  dciso::IsoSurfaceParameters p;
  p.level = 100.0;
  p.pair = dciso::ConnectednessPair::Pair6_18;
  std::size_t triangles = 0;
  const auto loopStart = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    const auto mesh =
      dciso::ExtractIsoSurface<float>(image->GetBufferPointer(), { n[0], n[1], n[2] }, p, nullptr, nullptr);
    triangles = mesh.NumberOfTriangles();
    benchmark::DoNotOptimize(mesh.triangles.data());
  }
  SetCounters(state, image, double(triangles), SecondsSince(loopStart));
}

/** The conforming mode: hull surface, Delaunay triangulation of all C-vertices, facet programme,
 * Steiner refinement, conformity count. */
void BM_ConformingSurfaceCore(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  const auto n = image->GetLargestPossibleRegion().GetSize();
  dciso::IsoSurfaceParameters p;
  p.level = 100.0;
  p.pair = dciso::ConnectednessPair::Pair6_18;
  p.mode = dciso::TriangulationMode::Conforming;
  std::size_t triangles = 0, steiner = 0, residual = 0;
  double share = 0, triangulation = 0, refinement = 0;
  // More than one thread: the work units the filter would use (parallel passes, and CGAL's parallel
  // insertion from 500 k vertices up).
  const auto threads = static_cast<unsigned>(state.range(1));
  itk::MultiThreaderBase::Pointer threader;
  if (threads > 1)
  {
    threader = itk::MultiThreaderBase::New();
    threader->SetMaximumNumberOfThreads(threads);
    threader->SetNumberOfWorkUnits(threads);
  }
  StartFromFreshPages();
  const auto loopStart = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    const auto mesh = dciso::ExtractIsoSurface<float>(
      image->GetBufferPointer(), { n[0], n[1], n[2] }, p, threader.GetPointer(), nullptr);
    triangles = mesh.NumberOfTriangles();
    steiner = mesh.steinerPoints;
    share = mesh.conformity.FacetShare();
    residual = mesh.residualNonConformingLoops;
    triangulation = mesh.triangulationSeconds;
    refinement = mesh.refinementSeconds;
  }
  SetCounters(state, image, double(triangles), SecondsSince(loopStart));
  state.counters["steiner_points"] = double(steiner);
  state.counters["facet_share"] = share;
  state.counters["residual_loops"] = double(residual);
  state.counters["triangulation_s"] = triangulation;
  state.counters["refinement_s"] = refinement;
}

/** The peer of the conforming mode: CGAL's Delaunay triangulation of the same C-vertices alone. */
void BM_DelaunayOfSurfaceVertices(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  const auto n = image->GetLargestPossibleRegion().GetSize();
  dciso::IsoSurfaceParameters p;
  p.level = 100.0;
  const auto mesh =
    dciso::ExtractIsoSurface<float>(image->GetBufferPointer(), { n[0], n[1], n[2] }, p, nullptr, nullptr);
  std::vector<double> points(mesh.points.begin(), mesh.points.end());
  std::size_t cells = 0;
  StartFromFreshPages();
  const auto loopStart = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    cells = dciso::DelaunayTriangulation::Build(points.data(), points.size() / 3, false, unsigned(state.range(1)))
              ->NumberOfFiniteCells();
  }
  SetCounters(state, image, double(mesh.NumberOfTriangles()), SecondsSince(loopStart));
  state.counters["vertices"] = double(points.size() / 3);
  state.counters["cells_per_vertex"] = double(cells) / double(points.size() / 3);
}

/** The ITK filter, including the itk::Mesh it builds (one heap cell per triangle). */
void BM_HullSurfaceFilter(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(Phantom(phantom), unsigned(state.range(0)));
  std::size_t triangles = 0;
  const auto loopStart = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    auto filter = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
    filter->SetInput(image);
    filter->SetLevel(100.0);
    filter->SetTriangulationMode(dciso::TriangulationMode::Hull);
    filter->SetNumberOfWorkUnits(1);
    filter->Update();
    triangles = filter->GetOutput()->GetNumberOfCells();
  }
  SetCounters(state, image, double(triangles), SecondsSince(loopStart));
}

/** The stages after the surface (section 4), each timed, against CGAL's build of the triangulation
 * of the same surface points in the same run: inner tetrahedra, skeleton, pruning (the default,
 * capped by the mean thickness), local thickness and reconstruction. The surface is built once,
 * outside the timing. */
void BM_MedialStages(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  auto surface = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
  surface->SetInput(image);
  surface->SetLevel(100.0);
  surface->SetNumberOfWorkUnits(1);
  surface->Update();
  const std::vector<double> points = dciso::ToArrays(surface->GetOutput()).points;
  dciso::VoxelGrid grid;
  const auto n = image->GetLargestPossibleRegion().GetSize();
  grid.size = { n[0], n[1], n[2] };
  std::vector<std::uint8_t> inner(grid.NumberOfVoxels());
  for (std::size_t i = 0; i < inner.size(); ++i)
  {
    inner[i] = image->GetBufferPointer()[i] >= 100.0f;
  }
  double triangulation = 0, volume = 0, skeleton = 0, pruning = 0, thickness = 0, reconstruction = 0;
  std::size_t polygons = 0;
  StartFromFreshPages();
  const auto loopStart = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(dciso::DelaunayTriangulation::Build(points.data(), points.size() / 3)->NumberOfVertices());
    triangulation = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    auto tetrahedra = itk::InnerDelaunayTetrahedraFilter<dciso::SurfaceMesh>::New();
    tetrahedra->SetInput(surface->GetOutput());
    tetrahedra->SetDelaunayTriangulation(surface->GetDelaunayTriangulation());
    tetrahedra->Update();
    volume = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    const auto k = dciso::BuildVoronoiSkeleton(*tetrahedra->GetInnerCells(), points.data());
    skeleton = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    const auto raster = dciso::RasterizeMedialBalls(k, grid, inner);
    const double mean = dciso::SummarizeThickness(raster, inner).mean;
    thickness = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    const auto pruned = dciso::PruneSkeleton(k, dciso::PruningScore::Lambda, dciso::DefaultPruningLambda(1.0, mean));
    pruning = SecondsSince(start);
    start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(
      dciso::CompareReconstruction(dciso::RasterizeMedialBalls(pruned, grid, inner), inner).both);
    reconstruction = SecondsSince(start);
    polygons = pruned.NumberOfPolygons();
  }
  SetCounters(state, image, double(surface->GetOutput()->GetNumberOfCells()), SecondsSince(loopStart));
  state.counters["vertices"] = double(points.size() / 3);
  state.counters["triangulation_s"] = triangulation;
  state.counters["volume_s"] = volume;
  state.counters["skeleton_s"] = skeleton;
  state.counters["pruning_s"] = pruning;
  state.counters["thickness_s"] = thickness;
  state.counters["reconstruction_s"] = reconstruction;
  state.counters["pruned_polygons"] = double(polygons);
  state.counters["medial_over_triangulation"] =
    (volume + skeleton + pruning + thickness + reconstruction) / std::max(triangulation, 1e-9);
}

template<typename TVtkFilter>
void BM_Vtk(benchmark::State & state, Phantom phantom)
{
  vtkSMPTools::Initialize(1);
  const auto * image = PhantomImage(Phantom(phantom), unsigned(state.range(0)));
  auto data = AsVtk(image);
  vtkIdType triangles = 0;
  const auto loopStart = std::chrono::steady_clock::now();
  for (auto _ : state)
  {
    auto filter = vtkSmartPointer<TVtkFilter>::New();
    filter->SetInputData(data);
    filter->SetValue(0, 100.0);
    filter->ComputeNormalsOff();
    filter->ComputeScalarsOff();
    filter->Update();
    triangles = filter->GetOutput()->GetNumberOfPolys();
  }
  SetCounters(state, image, double(triangles), SecondsSince(loopStart));
}

} // namespace

int main(int argc, char ** argv)
{
  const std::pair<const char *, Phantom> phantoms[] = { { "ellipsoid", Ellipsoid }, { "bone", Bone } };
  for (const auto & [name, phantom] : phantoms)
  {
    const std::string suffix = std::string("/") + name;
    for (auto * b :
         { benchmark::RegisterBenchmark(("HullSurfaceCore" + suffix).c_str(), BM_HullSurfaceCore, phantom),
           benchmark::RegisterBenchmark(("HullSurfaceFilter" + suffix).c_str(), BM_HullSurfaceFilter, phantom),
           benchmark::RegisterBenchmark(("vtkFlyingEdges3D" + suffix).c_str(), BM_Vtk<vtkFlyingEdges3D>, phantom),
           benchmark::RegisterBenchmark(("vtkMarchingCubes" + suffix).c_str(), BM_Vtk<vtkMarchingCubes>, phantom) })
    {
      b->ArgName("n")
        ->Arg(64)
        ->Arg(128)
        ->Arg(256)
        ->Unit(benchmark::kMillisecond)
        ->Complexity(benchmark::oN)
        ->UseRealTime();
    }
    // CGAL's parallel insertion (Parallel_tag, TBB, lock grid) on 2 threads, against 1, and the
    // conforming mode on 2 work units against it: wall time.
    for (auto * b : { benchmark::RegisterBenchmark(
                        ("DelaunayOfSurfaceVertices" + suffix).c_str(), BM_DelaunayOfSurfaceVertices, phantom),
                      benchmark::RegisterBenchmark(
                        ("ConformingSurfaceCore" + suffix).c_str(), BM_ConformingSurfaceCore, phantom) })
    {
      b->ArgNames({ "n", "threads" })->Args({ 256, 2 })->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
    }
    // Conforming mode against the triangulation it needs, same vertices, same run.
    for (auto * b :
         { benchmark::RegisterBenchmark(("ConformingSurfaceCore" + suffix).c_str(), BM_ConformingSurfaceCore, phantom),
           benchmark::RegisterBenchmark(
             ("DelaunayOfSurfaceVertices" + suffix).c_str(), BM_DelaunayOfSurfaceVertices, phantom) })
    {
      b->ArgNames({ "n", "threads" })
        ->Args({ 64, 1 })
        ->Args({ 256, 1 })
        ->Unit(benchmark::kMillisecond)
        ->UseRealTime()
        ->Iterations(1);
    }
  }
  for (const auto & [name, phantom] : phantoms)
  {
    benchmark::RegisterBenchmark((std::string("MedialStages/") + name).c_str(), BM_MedialStages, phantom)
      ->ArgName("n")
      ->Arg(64)
      ->Arg(256)
      ->Unit(benchmark::kMillisecond)
      ->UseRealTime()
      ->Iterations(1);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
