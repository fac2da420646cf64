// The conforming surface on a noisy bone phantom sampled as clinical CT is (0.5 x 0.5 x 1.25 mm
// voxels, and 2.5 mm slices) beside the same extent on isotropic 0.5 mm voxels, under each
// connectedness pair, in the same run. Issue 17's goal: the anisotropic rows within 3 times their
// isotropic peer. Rows: Anisotropic/<pair>/voxels:<spacing>, one iteration each; the object is the
// one of `dciso phantom bone --size 128,128,64 --spacing 0.5,0.5,1.25 --noise 2 --blur 0.7` (and
// `--size 128,128,160 --spacing 0.5,0.5,0.5`, `--size 128,128,32 --spacing 0.5,0.5,2.5`), level
// 100.
#include "dcisoBenchmarkSupport.h"

#include "dcisoConformingIsoSurface.h"
#include "itkImplicitShapeImageSource.h"

#include <algorithm>
#include <array>
#include <map>
#include <string>

namespace dciso::bench
{
namespace
{
struct Sampling
{
  const char * name;
  std::array<unsigned, 3> size;
  std::array<double, 3> spacing;
};

constexpr Sampling Clinical{ "0.5x0.5x1.25", { 128, 128, 64 }, { 0.5, 0.5, 1.25 } };
constexpr Sampling Isotropic{ "0.5x0.5x0.5", { 128, 128, 160 }, { 0.5, 0.5, 0.5 } };
/** Thick slices, as CT reconstructed at 2.5 mm is. Not run under (26,6): one surface takes about
 * 17 minutes there (docs/conformity.md), longer than the rest of the suite. */
constexpr Sampling ThickSlices{ "0.5x0.5x2.5", { 128, 128, 32 }, { 0.5, 0.5, 2.5 } };

/** The bone phantom as `dciso phantom bone` renders it on this grid: a cylinder of radius 0.45
 * times the smallest extent (centre to centre), gyroid period a third of it, porosity 0.7. */
const ImageType * BoneImage(const Sampling & sampling)
{
  static std::map<std::string, ImageType::Pointer> cache;
  auto & image = cache[sampling.name];
  if (!image)
  {
    double smallestExtent = HUGE_VAL;
    ImageType::SizeType size;
    ImageType::SpacingType spacing;
    for (unsigned a = 0; a < 3; ++a)
    {
      size[a] = sampling.size[a];
      spacing[a] = sampling.spacing[a];
      smallestExtent = std::min(smallestExtent, sampling.spacing[a] * (sampling.size[a] - 1.0));
    }
    auto source = itk::TrabecularBoneImageSource<ImageType>::New();
    dciso::TrabecularParameters p;
    p.containerRadius = 0.45 * smallestExtent;
    p.period = p.containerRadius / 3.0;
    p.porosity = 0.7;
    p.noiseAmplitude = 0.3;
    source->SetTrabecularParameters(p);
    source->SetSize(size);
    source->SetSpacing(spacing);
    source->SetBlurSigma(0.7);
    source->SetNoiseSigma(2.0);
    source->Update();
    image = source->GetOutput();
    image->DisconnectPipeline();
  }
  return image;
}

void BM_Anisotropic(benchmark::State & state, ConnectednessPair pair, const Sampling * sampling)
{
  const ImageType * image = BoneImage(*sampling);
  IsoSurfaceParameters p;
  p.level = Level;
  p.pair = pair;
  p.mode = TriangulationMode::Conforming;
  p.geometry = IndexToPhysical::FromSpacing({ sampling->spacing[0], sampling->spacing[1], sampling->spacing[2] });
  const auto n = image->GetLargestPossibleRegion().GetSize();
  IsoSurfaceMesh mesh;
  double seconds = 0;
  for (auto _ : state)
  {
    const auto start = StartIterationOnFreshPages(state);
    mesh = ExtractConformingIsoSurface<float>(image->GetBufferPointer(), { n[0], n[1], n[2] }, p, nullptr, nullptr);
    seconds += SecondsSince(start);
  }
  SetSurfaceCounters(state, image, double(mesh.NumberOfTriangles()), seconds);
  state.counters["steiner_points"] = double(mesh.steinerPoints);
  state.counters["facet_share"] = mesh.conformity.FacetShare();
  state.counters["residual_loops"] = double(mesh.residualNonConformingLoops);
  state.counters["merged_patches"] = double(mesh.mergedPatches);
  state.counters["refinement_s"] = mesh.refinementSeconds;
}
} // namespace

void RegisterAnisotropicBenchmarks()
{
  const std::pair<const char *, ConnectednessPair> pairs[] = { { "6,18", ConnectednessPair::Pair6_18 },
                                                               { "6,26", ConnectednessPair::Pair6_26 },
                                                               { "18,6", ConnectednessPair::Pair18_6 },
                                                               { "26,6", ConnectednessPair::Pair26_6 } };
  for (const auto & [name, pair] : pairs)
  {
    for (const Sampling * sampling : { &Clinical, &Isotropic, &ThickSlices })
    {
      if (sampling == &ThickSlices && pair == ConnectednessPair::Pair26_6)
      {
        continue;
      }
      benchmark::RegisterBenchmark(
        ("Anisotropic/" + std::string(name) + "/voxels:" + sampling->name).c_str(), BM_Anisotropic, pair, sampling)
        ->Unit(benchmark::kMillisecond)
        ->Iterations(1)
        ->UseRealTime();
    }
  }
}

} // namespace dciso::bench
