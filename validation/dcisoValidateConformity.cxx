// Delaunay conformity of the iso-surface on every phantom and every connectedness pair: hull mode
// (the paper's rule), conforming mode, and marching cubes (vtkFlyingEdges3D) on the same volume.
// Every share is measured with CGAL's exact predicates on a Delaunay triangulation of the
// surface's own vertices. Prints a Markdown table (docs/conformity.md is its output). Exits 1 if a
// conforming surface is not a closed oriented manifold with the hull-mode Euler characteristic,
// or if one of its triangles is not a facet of an independent triangulation of its points.
#include "dcisoDelaunayTriangulation.h"
#include "dcisoConformingIsoSurface.h"
#include "dcisoSurfaceMeshAnalysis.h"
#include "dcisoValidationPeers.h"
#include "itkImplicitShapeImageSource.h"

#include <vtkSMPTools.h>

#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using ImageType = itk::Image<float, 3>;

struct Phantom
{
  std::string name;
  ImageType::Pointer image;
  double level;
};

std::vector<Phantom> MakePhantoms(double scale)
{
  auto n = [scale](double v) { return static_cast<unsigned>(std::lround(v * scale)); };
  std::vector<Phantom> phantoms;
  for (const auto rendering :
       { dciso::PhantomRendering::Grey, dciso::PhantomRendering::Binary, dciso::PhantomRendering::PartialVolume })
  {
    auto e = itk::EllipsoidImageSource<ImageType>::New();
    e->SetSemiAxes({ 20 * scale, 14 * scale, 10 * scale });
    e->SetRendering(rendering);
    phantoms.push_back({ dciso::ToString(rendering) + " ellipsoid " + std::to_string(n(48)) + "^3",
                         dciso::RenderPhantom(e.GetPointer(), { n(48), n(48), n(48) }),
                         e->GetLevel() });
  }
  {
    auto e = itk::EllipsoidImageSource<ImageType>::New();
    e->SetSemiAxes({ 20 * scale, 14 * scale, 10 * scale });
    phantoms.push_back({ "grey ellipsoid, spacing 0.5 x 0.5 x 2",
                         dciso::RenderPhantom(e.GetPointer(), { n(96), n(72), n(14) }, { 0.5, 0.5, 2.0 }),
                         100 });
  }
  for (const unsigned genus : { 1u, 2u })
  {
    auto t = itk::TorusImageSource<ImageType>::New();
    t->SetMajorRadius(14 * scale);
    t->SetMinorRadius(6 * scale);
    t->SetGenus(genus);
    phantoms.push_back({ genus == 1 ? "torus" : "double torus",
                         dciso::RenderPhantom(t.GetPointer(), { n(genus == 1 ? 48 : 88), n(48), n(20) }),
                         100 });
  }
  {
    auto b = itk::TrabecularBoneImageSource<ImageType>::New();
    dciso::TrabecularParameters p;
    p.containerRadius = 22 * scale;
    p.period = 12 * scale;
    b->SetTrabecularParameters(p);
    b->SetBlurSigma(0.7);
    b->SetNoiseSigma(2.0);
    phantoms.push_back(
      { "bone (grey, blur, noise)", dciso::RenderPhantom(b.GetPointer(), { n(48), n(48), n(48) }), 100 });
  }
  {
    auto noise = itk::NoiseImageSource<ImageType>::New();
    phantoms.push_back({ "uniform noise", dciso::RenderPhantom(noise.GetPointer(), { n(20), n(20), n(20) }), 500 });
  }
  {
    auto ties = itk::NoiseImageSource<ImageType>::New();
    ties->SetMinimum(0);
    ties->SetMaximum(5);
    auto image = dciso::RenderPhantom(ties.GetPointer(), { n(20), n(20), n(20) });
    for (std::size_t i = 0; i < image->GetBufferedRegion().GetNumberOfPixels(); ++i)
    {
      image->GetBufferPointer()[i] = std::floor(image->GetBufferPointer()[i]);
    }
    phantoms.push_back({ "integers 0..4, level 2 (ties)", image, 2 });
  }
  return phantoms;
}

std::string Percent(double share)
{
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f %%", 100.0 * share);
  return buffer;
}

/** Flying edges on the same volume (padded, physical points, coincident points merged). */
dciso::DelaunayConformity MarchingCubesConformity(const Phantom & phantom)
{
  const auto size = phantom.image->GetLargestPossibleRegion().GetSize();
  const auto & spacing = phantom.image->GetSpacing();
  const auto surface =
    dciso::validation::ExtractPeerSurface(dciso::validation::Peer::FlyingEdges,
                                          phantom.image->GetBufferPointer(),
                                          { size[0], size[1], size[2] },
                                          phantom.level,
                                          dciso::IndexToPhysical::FromSpacing({ spacing[0], spacing[1], spacing[2] }));
  return dciso::MeasureDelaunayConformity(surface.points, surface.triangles);
}
} // namespace

int main(int argc, char * argv[])
{
  double scale = 1.0;
  for (int i = 1; i < argc; ++i)
  {
    if (std::strcmp(argv[i], "--scale") == 0 && i + 1 < argc)
    {
      scale = std::atof(argv[++i]);
    }
    else
    {
      std::cerr << "usage: dciso-validate-conformity [--scale S]\n";
      return 2;
    }
  }
  vtkSMPTools::Initialize(1);
  std::cout << "| phantom | pair | triangles | hull: facets | hull: edges | conforming: facets | Steiner points | "
               "non-conforming loops | chi (hull = conforming) | marching cubes: facets |\n";
  std::cout << "|---|---|---|---|---|---|---|---|---|---|\n";
  int failures = 0;
  for (const auto & phantom : MakePhantoms(scale))
  {
    const auto size = phantom.image->GetLargestPossibleRegion().GetSize();
    const std::array<double, 3> spacing{ phantom.image->GetSpacing()[0],
                                         phantom.image->GetSpacing()[1],
                                         phantom.image->GetSpacing()[2] };
    const std::string mc = Percent(MarchingCubesConformity(phantom).FacetShare());
    for (const auto pair : dciso::AllConnectednessPairs)
    {
      dciso::IsoSurfaceParameters p;
      p.level = phantom.level;
      p.pair = pair;
      p.geometry = dciso::IndexToPhysical::FromSpacing(spacing);
      const auto hull = dciso::ExtractIsoSurface<float>(
        phantom.image->GetBufferPointer(), { size[0], size[1], size[2] }, p, nullptr, nullptr);
      // The extractor's points are physical: the doubles it writes.
      const std::vector<double> scaled(hull.points.begin(), hull.points.end());
      const std::vector<std::uint32_t> hullTriangles(hull.triangles.begin(), hull.triangles.end());
      const auto hullConformity = dciso::MeasureDelaunayConformity(scaled, hullTriangles);
      p.mode = dciso::TriangulationMode::Conforming;
      const auto conforming = dciso::ExtractConformingIsoSurface<float>(
        phantom.image->GetBufferPointer(), { size[0], size[1], size[2] }, p, nullptr, nullptr);
      const auto hullReport =
        dciso::AnalyzeSurfaceMesh(std::vector<double>(hull.points.begin(), hull.points.end()), hullTriangles);
      const auto conformingReport =
        dciso::AnalyzeSurfaceMesh(std::vector<double>(conforming.points.begin(), conforming.points.end()),
                                  std::vector<std::uint32_t>(conforming.triangles.begin(), conforming.triangles.end()));
      const bool sameTopology = hullReport.eulerCharacteristic == conformingReport.eulerCharacteristic &&
                                conformingReport.IsClosedOrientedManifold();
      // The share printed is measured again on an independent triangulation of the output points;
      // it must agree with the extractor's own count, and be 100 %.
      const std::vector<double> conformingScaled(conforming.points.begin(), conforming.points.end());
      const auto measured = dciso::MeasureDelaunayConformity(
        conformingScaled, std::vector<std::uint32_t>(conforming.triangles.begin(), conforming.triangles.end()));
      const bool allFacets = measured.facets == measured.triangles && measured.facets == conforming.conformity.facets;
      if (!allFacets)
      {
        std::cerr << phantom.name << " " << dciso::ToString(pair) << ": " << measured.triangles - measured.facets
                  << " triangles are not Delaunay facets (the extractor counted "
                  << conforming.conformity.triangles - conforming.conformity.facets << ")\n";
      }
      failures += (sameTopology ? 0 : 1) + (allFacets ? 0 : 1);
      std::cout << "| " << phantom.name << " | " << dciso::ToString(pair) << " | " << hull.NumberOfTriangles() << " | "
                << Percent(hullConformity.FacetShare()) << " | " << Percent(hullConformity.EdgeShare()) << " | "
                << Percent(measured.FacetShare()) << " | " << conforming.steinerPoints << " | "
                << conforming.residualNonConformingLoops << " | " << hullReport.eulerCharacteristic
                << (sameTopology ? " = " : " != ") << conformingReport.eulerCharacteristic << " | " << mc << " |\n";
    }
  }
  return failures == 0 ? 0 : 1;
}
