// The whole iso-surface against its peers, on the same volumes in the same run: our hull mode (as
// arrays, and as the itk::Mesh of the ITK filter), our conforming mode and the bare CGAL
// triangulation of its vertices, vtkFlyingEdges3D, vtkMarchingCubes and ITK's
// BinaryMask3DMeshSource (on the thresholded volume). Rows:
// Surface/<method>/<phantom>/n:<size>/threads:<work units>.
#include "dcisoBenchmarkSupport.h"

#include "dcisoDelaunayTriangulation.h"
#include "dcisoConformingIsoSurface.h"
#include "itkDelaunayConformingIsoSurfaceFilter.h"

#include <itkBinaryMask3DMeshSource.h>
#include <itkMesh.h>
#include <itkMultiThreaderBase.h>
#include <vtkFlyingEdges3D.h>
#include <vtkMarchingCubes.h>
#include <vtkPolyData.h>
#include <vtkSMPTools.h>

namespace dciso::bench
{
namespace
{
/** A threader of `threads` work units, or null for one (the extractor then runs in place). */
itk::MultiThreaderBase::Pointer Threader(unsigned threads)
{
  itk::MultiThreaderBase::Pointer threader;
  if (threads > 1)
  {
    threader = itk::MultiThreaderBase::New();
    threader->SetMaximumNumberOfThreads(threads);
    threader->SetNumberOfWorkUnits(threads);
  }
  return threader;
}

IsoSurfaceMesh Extract(const ImageType * image, TriangulationMode mode, itk::MultiThreaderBase * threader)
{
  const auto n = image->GetLargestPossibleRegion().GetSize();
  IsoSurfaceParameters p;
  p.level = Level;
  p.pair = ConnectednessPair::Pair6_18;
  p.mode = mode;
  return ExtractConformingIsoSurface<float>(image->GetBufferPointer(), { n[0], n[1], n[2] }, p, threader, nullptr);
}

/** Our construction, hull mode, as arrays (what the algorithm costs). */
void BM_HullCore(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  const auto threader = Threader(unsigned(state.range(1)));
  std::size_t triangles = 0;
  double seconds = 0;
  for (auto _ : state)
  {
    const auto start = StartIterationOnFreshPages(state);
    const auto mesh = Extract(image, TriangulationMode::Hull, threader.GetPointer());
    triangles = mesh.NumberOfTriangles();
    benchmark::DoNotOptimize(mesh.triangles.data());
    seconds += SecondsSince(start);
  }
  SetSurfaceCounters(state, image, double(triangles), seconds);
}

/** The ITK filter in hull mode, including the itk::Mesh it builds. */
void BM_HullFilter(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  std::size_t triangles = 0;
  double seconds = 0;
  for (auto _ : state)
  {
    const auto start = StartIterationOnFreshPages(state);
    auto filter = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
    filter->SetInput(image);
    filter->SetLevel(Level);
    filter->SetTriangulationMode(TriangulationMode::Hull);
    filter->SetNumberOfWorkUnits(unsigned(state.range(1)));
    filter->Update();
    triangles = filter->GetOutput()->GetNumberOfCells();
    seconds += SecondsSince(start);
  }
  SetSurfaceCounters(state, image, double(triangles), seconds);
}

/** The conforming mode: hull surface, Delaunay triangulation of all C-vertices, facet programme,
 * Steiner refinement, conformity count. */
void BM_ConformingCore(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  const auto threader = Threader(unsigned(state.range(1)));
  std::size_t triangles = 0, steiner = 0, residual = 0;
  double share = 0, triangulation = 0, refinement = 0;
  double seconds = 0;
  for (auto _ : state)
  {
    const auto start = StartIterationOnFreshPages(state);
    const auto mesh = Extract(image, TriangulationMode::Conforming, threader.GetPointer());
    triangles = mesh.NumberOfTriangles();
    steiner = mesh.steinerPoints;
    share = mesh.conformity.FacetShare();
    residual = mesh.residualNonConformingLoops;
    triangulation = mesh.triangulationSeconds;
    refinement = mesh.refinementSeconds;
    seconds += SecondsSince(start);
  }
  SetSurfaceCounters(state, image, double(triangles), seconds);
  state.counters["steiner_points"] = double(steiner);
  state.counters["facet_share"] = share;
  state.counters["residual_loops"] = double(residual);
  state.counters["triangulation_s"] = triangulation;
  state.counters["refinement_s"] = refinement;
}

/** The peer of the conforming mode: CGAL's Delaunay triangulation of the same C-vertices alone
 * (from 500 k points on 2 threads, CGAL's parallel insertion, as in the conforming mode). */
void BM_DelaunayOfVertices(benchmark::State & state, Phantom phantom)
{
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  const auto mesh = Extract(image, TriangulationMode::Hull, nullptr);
  const std::vector<double> points(mesh.points.begin(), mesh.points.end());
  std::size_t cells = 0;
  double seconds = 0;
  for (auto _ : state)
  {
    const auto start = StartIterationOnFreshPages(state);
    cells = DelaunayTriangulation::Build(points.data(), points.size() / 3, false, unsigned(state.range(1)))
              ->NumberOfFiniteCells();
    seconds += SecondsSince(start);
  }
  SetSurfaceCounters(state, image, double(mesh.NumberOfTriangles()), seconds);
  state.counters["vertices"] = double(points.size() / 3);
  state.counters["cells_per_vertex"] = double(cells) / double(points.size() / 3);
}

template<typename TVtkFilter>
void BM_Vtk(benchmark::State & state, Phantom phantom)
{
  vtkSMPTools::Initialize(int(state.range(1)));
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  auto data = AsVtk(image);
  vtkIdType triangles = 0;
  double seconds = 0;
  for (auto _ : state)
  {
    const auto start = StartIterationOnFreshPages(state);
    auto filter = vtkSmartPointer<TVtkFilter>::New();
    filter->SetInputData(data);
    filter->SetValue(0, Level);
    filter->ComputeNormalsOff();
    filter->ComputeScalarsOff();
    filter->Update();
    triangles = filter->GetOutput()->GetNumberOfPolys();
    seconds += SecondsSince(start);
  }
  SetSurfaceCounters(state, image, double(triangles), seconds);
  state.SetLabel(std::string("VTK SMP backend ") + vtkSMPTools::GetBackend());
}

/** ITK's BinaryMask3DMeshSource on the thresholded volume (one thread: it has no others). */
void BM_BinaryMask(benchmark::State & state, Phantom phantom)
{
  using MaskType = itk::Image<unsigned char, 3>;
  using MeshType = itk::Mesh<double, 3>;
  const auto * image = PhantomImage(phantom, unsigned(state.range(0)));
  auto mask = MaskType::New();
  mask->CopyInformation(image);
  mask->SetRegions(image->GetLargestPossibleRegion());
  mask->Allocate();
  const std::size_t voxels = image->GetLargestPossibleRegion().GetNumberOfPixels();
  for (std::size_t i = 0; i < voxels; ++i)
  {
    mask->GetBufferPointer()[i] = image->GetBufferPointer()[i] >= Level ? 1 : 0;
  }
  std::size_t triangles = 0;
  double seconds = 0;
  for (auto _ : state)
  {
    const auto start = StartIterationOnFreshPages(state);
    auto source = itk::BinaryMask3DMeshSource<MaskType, MeshType>::New();
    source->SetInput(mask);
    source->SetObjectValue(1);
    source->Update();
    triangles = source->GetOutput()->GetNumberOfCells();
    seconds += SecondsSince(start);
  }
  SetSurfaceCounters(state, image, double(triangles), seconds);
}

/** Peers of a row take the same arguments; the slow ones run once per size from 256^3 up. */
void Register(const std::string & method,
              void (*function)(benchmark::State &, Phantom),
              Phantom phantom,
              std::initializer_list<int> threads,
              bool slow)
{
  for (const int n : { 64, 128, 256, 384 })
  {
    for (const int t : threads)
    {
      auto * b =
        benchmark::RegisterBenchmark(("Surface/" + method + "/" + PhantomName(phantom)).c_str(), function, phantom);
      b->ArgNames({ "n", "threads" })
        ->Args({ n, t })
        ->Unit(benchmark::kMillisecond)
        ->Complexity(benchmark::oN)
        ->UseRealTime();
      if (slow && n >= 256)
      {
        b->Iterations(1);
      }
    }
  }
}
} // namespace

void RegisterSurfaceBenchmarks()
{
  for (const Phantom phantom : { Ellipsoid, Bone })
  {
    Register("hull-core", BM_HullCore, phantom, { 1, 2 }, false);
    Register("hull-filter", BM_HullFilter, phantom, { 1, 2 }, false);
    Register("vtkFlyingEdges3D", BM_Vtk<vtkFlyingEdges3D>, phantom, { 1, 2 }, false);
    Register("vtkMarchingCubes", BM_Vtk<vtkMarchingCubes>, phantom, { 1 }, false);
    Register("itkBinaryMask3DMeshSource", BM_BinaryMask, phantom, { 1 }, true);
    // Each conforming row next to the bare triangulation of the same vertices.
    Register("conforming-core", BM_ConformingCore, phantom, { 1, 2 }, true);
    Register("delaunay-of-vertices", BM_DelaunayOfVertices, phantom, { 1, 2 }, true);
  }
}

} // namespace dciso::bench
