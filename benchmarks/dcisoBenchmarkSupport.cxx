#include "dcisoBenchmarkSupport.h"

#include "itkImplicitShapeImageSource.h"

#include <vtkFloatArray.h>
#include <vtkPointData.h>

#include <map>
#include <sys/resource.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace dciso::bench
{
std::string PhantomName(Phantom phantom)
{
  return phantom == Ellipsoid ? "ellipsoid" : phantom == Bone ? "bone" : "ellipsoid-off-centre";
}

const ImageType * PhantomImage(Phantom phantom, unsigned n)
{
  static std::map<std::pair<int, unsigned>, ImageType::Pointer> cache;
  auto & image = cache[{ phantom, n }];
  if (!image)
  {
    ImageType::SizeType size;
    size.Fill(n);
    itk::ImplicitShapeImageSource<ImageType>::Pointer source;
    if (phantom != Bone)
    {
      auto s = itk::EllipsoidImageSource<ImageType>::New();
      s->SetSemiAxes({ 0.45 * n, 0.35 * n, 0.25 * n });
      if (phantom == OffCentreEllipsoid)
      {
        const double c = (n - 1) / 2.0;
        s->SetCenter({ c + 0.3, c - 0.2, c + 0.15 });
      }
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

void StartFromFreshPages()
{
#if defined(__GLIBC__)
  malloc_trim(0);
#endif
}

std::chrono::steady_clock::time_point StartIterationOnFreshPages(benchmark::State & state)
{
  state.PauseTiming();
  StartFromFreshPages();
  state.ResumeTiming();
  return std::chrono::steady_clock::now();
}

double PeakResidentMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0; // kB on Linux
}

void SetSurfaceCounters(benchmark::State & state, const ImageType * image, double triangles, double loopSeconds)
{
  const auto n = image->GetLargestPossibleRegion().GetSize();
  const double voxels = double(n[0]) * n[1] * n[2];
  const double cubes = double(n[0] - 1) * (n[1] - 1) * (n[2] - 1);
  const double iterations = double(state.iterations());
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations() * voxels));
  state.counters["ns_per_cube"] = loopSeconds * 1e9 / (iterations * cubes);
  state.counters["triangles"] = triangles;
  state.counters["triangles_per_second"] = triangles * iterations / std::max(loopSeconds, 1e-12);
  state.SetComplexityN(static_cast<int64_t>(voxels));
}

} // namespace dciso::bench

int main(int argc, char ** argv)
{
  dciso::bench::RegisterPerCubeBenchmarks();
  dciso::bench::RegisterSurfaceBenchmarks();
  dciso::bench::RegisterPipelineBenchmarks();
  dciso::bench::RegisterAnisotropicBenchmarks();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
  {
    return 1;
  }
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
