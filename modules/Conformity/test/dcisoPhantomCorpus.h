#ifndef dcisoPhantomCorpus_h
#define dcisoPhantomCorpus_h
// The shape corpus the conforming-mode tests run over (geometry-central's MeshAssetSuite idea).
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

/** The same voxels under another header: `rows` as the direction and an origin far from 0, as in
 * scanner coordinates. */
inline CorpusEntry Reoriented(const CorpusEntry & entry, const std::string & name, const double (&rows)[3][3])
{
  auto image = ImageType::New();
  image->Graft(entry.image);
  ImageType::DirectionType d;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      d[i][j] = rows[i][j];
    }
  }
  image->SetDirection(d);
  const double origin[3] = { -118.7, -132.2, 22.8 };
  image->SetOrigin(origin);
  return { entry.name + ", " + name, image, entry.level };
}

struct Surface
{
  dciso::test::MeshArrays arrays;
  dciso::SurfaceMeshReport report;
  itk::DelaunayConformingIsoSurfaceFilter<ImageType>::Pointer filter;
};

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

#endif
