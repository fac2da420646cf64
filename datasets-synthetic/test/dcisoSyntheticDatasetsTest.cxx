#include "itkImplicitShapeImageSource.h"

#include <itkCommand.h>
#include <itkImage.h>
#include <itkImageRegionConstIterator.h>
#include <itkImageRegionConstIteratorWithIndex.h>
#include <itkRegionOfInterestImageFilter.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace
{
constexpr double Pi = 3.14159265358979323846;
using FloatImage = itk::Image<float, 3>;
using ByteImage = itk::Image<unsigned char, 3>;

template<typename TSource>
void SetGeometry(TSource * source, std::array<unsigned, 3> size, std::array<double, 3> spacing)
{
  typename TSource::SizeType s;
  typename TSource::SpacingType sp;
  for (int i = 0; i < 3; ++i)
  {
    s[i] = size[i];
    sp[i] = spacing[i];
  }
  source->SetSize(s);
  source->SetSpacing(sp);
}

template<typename TImage>
double SumOfValues(const TImage * image)
{
  double sum = 0;
  for (itk::ImageRegionConstIterator<TImage> it(image, image->GetLargestPossibleRegion()); !it.IsAtEnd(); ++it)
  {
    sum += it.Get();
  }
  return sum;
}

double VoxelVolume(const itk::ImageBase<3> * image)
{
  return image->GetSpacing()[0] * image->GetSpacing()[1] * image->GetSpacing()[2];
}

/** Area of an ellipsoid by midpoint quadrature of |r_theta x r_phi| (independent of Legendre's form). */
double NumericEllipsoidArea(double a, double b, double c)
{
  const int n = 2000;
  double area = 0;
  for (int i = 0; i < n; ++i)
  {
    const double t = Pi * (i + 0.5) / n;
    for (int j = 0; j < 2 * n; ++j)
    {
      const double p = Pi * (j + 0.5) / n;
      const double x = b * c * std::sin(t) * std::sin(t) * std::cos(p);
      const double y = a * c * std::sin(t) * std::sin(t) * std::sin(p);
      const double z = a * b * std::sin(t) * std::cos(t);
      area += std::sqrt(x * x + y * y + z * z);
    }
  }
  return area * (Pi / n) * (Pi / n);
}
} // namespace

TEST(EllipsoidPhantom, SidecarHoldsTheAnalyticFacts)
{
  auto source = itk::EllipsoidImageSource<FloatImage>::New();
  SetGeometry(source.GetPointer(), { 8, 8, 8 }, { 1, 1, 1 });
  source->SetSemiAxes({ 12, 8, 5 });
  const auto facts = nlohmann::json::parse(source->GetSidecarJSON());
  EXPECT_EQ(facts["phantom"], "ellipsoid");
  EXPECT_NEAR(facts["volume"].get<double>(), 4.0 / 3.0 * Pi * 12 * 8 * 5, 1e-9);
  EXPECT_NEAR(facts["surface_area"].get<double>(), NumericEllipsoidArea(12, 8, 5), 1e-3);
  EXPECT_EQ(facts["euler_characteristic_surface"], 2);
  EXPECT_EQ(facts["medial_axis"]["type"], "elliptic_disc");
  EXPECT_NEAR(facts["medial_axis"]["semi_axes"][0].get<double>(), (144.0 - 25.0) / 12.0, 1e-12);
  EXPECT_NEAR(facts["medial_axis"]["semi_axes"][1].get<double>(), (64.0 - 25.0) / 8.0, 1e-12);
  EXPECT_DOUBLE_EQ(facts["level"].get<double>(), 100.0);

  source->SetRadius(7);
  const auto sphere = nlohmann::json::parse(source->GetSidecarJSON());
  EXPECT_EQ(sphere["phantom"], "sphere");
  EXPECT_NEAR(sphere["surface_area"].get<double>(), 4 * Pi * 49, 1e-9);
  EXPECT_EQ(sphere["medial_axis"]["type"], "point");

  source->SetSemiAxes({ 9, 5, 5 }); // prolate: closed form and the quadrature agree
  const auto prolate = nlohmann::json::parse(source->GetSidecarJSON());
  EXPECT_NEAR(prolate["surface_area"].get<double>(), NumericEllipsoidArea(9, 5, 5), 1e-3);
  EXPECT_EQ(prolate["medial_axis"]["type"], "segment");
  EXPECT_NEAR(prolate["medial_axis"]["half_length"].get<double>(), (81.0 - 25.0) / 9.0, 1e-12);
  source->SetSemiAxes({ 9, 9, 4 }); // oblate
  const auto oblate = nlohmann::json::parse(source->GetSidecarJSON());
  EXPECT_NEAR(oblate["surface_area"].get<double>(), NumericEllipsoidArea(9, 9, 4), 1e-3);
  EXPECT_EQ(oblate["medial_axis"]["type"], "disc");
}

TEST(EllipsoidPhantom, BinaryAndPartialVolumeMatchTheAnalyticVolume)
{
  const double volume = 4.0 / 3.0 * Pi * 12 * 8 * 5;
  auto binary = itk::EllipsoidImageSource<ByteImage>::New();
  SetGeometry(binary.GetPointer(), { 64, 48, 30 }, { 0.5, 0.5, 0.5 });
  binary->SetSemiAxes({ 12, 8, 5 });
  binary->SetRendering(dciso::PhantomRendering::Binary);
  binary->Update();
  const double binaryVolume = SumOfValues(binary->GetOutput()) * VoxelVolume(binary->GetOutput());
  EXPECT_NEAR(binaryVolume / volume, 1.0, 0.01);

  auto partial = itk::EllipsoidImageSource<FloatImage>::New();
  SetGeometry(partial.GetPointer(), { 64, 48, 30 }, { 0.5, 0.5, 0.5 });
  partial->SetSemiAxes({ 12, 8, 5 });
  partial->SetRendering(dciso::PhantomRendering::PartialVolume);
  partial->SetSupersampling(6);
  partial->Update();
  const double partialVolume = SumOfValues(partial->GetOutput()) * VoxelVolume(partial->GetOutput());
  EXPECT_NEAR(partialVolume / volume, 1.0, 0.002);
  EXPECT_LT(std::abs(partialVolume - volume), std::abs(binaryVolume - volume) + 1e-9);

  auto partialBytes = itk::EllipsoidImageSource<ByteImage>::New();
  partialBytes->SetRendering(dciso::PhantomRendering::PartialVolume);
  EXPECT_DOUBLE_EQ(partialBytes->GetLevel(), 127.5);
}

TEST(EllipsoidPhantom, HonoursSpacingOriginAndRotatedFlippedDirection)
{
  auto source = itk::EllipsoidImageSource<FloatImage>::New();
  SetGeometry(source.GetPointer(), { 40, 36, 16 }, { 0.6, 0.7, 1.9 });
  FloatImage::PointType origin;
  origin[0] = -3;
  origin[1] = 5;
  origin[2] = 2;
  FloatImage::DirectionType direction; // a rotation about z by 90 degrees, with z flipped
  direction.Fill(0);
  direction[0][1] = -1;
  direction[1][0] = 1;
  direction[2][2] = -1;
  source->SetOrigin(origin);
  source->SetDirection(direction);
  source->SetSemiAxes({ 9, 6, 4 });
  source->SetCenter({ -14, 17, -13 });
  source->SetRotationAngles({ 0, 0, 30 });
  source->Update();
  const FloatImage * image = source->GetOutput();
  EXPECT_EQ(image->GetSpacing()[2], 1.9);
  EXPECT_EQ(image->GetOrigin(), origin);
  EXPECT_EQ(image->GetDirection(), direction);
  const double c = std::cos(Pi / 6), s = std::sin(Pi / 6);
  std::size_t inside = 0, agree = 0;
  for (itk::ImageRegionConstIteratorWithIndex<FloatImage> it(image, image->GetLargestPossibleRegion()); !it.IsAtEnd();
       ++it)
  {
    FloatImage::PointType p;
    image->TransformIndexToPhysicalPoint(it.GetIndex(), p);
    const double dx = p[0] + 14, dy = p[1] - 17, dz = p[2] + 13;
    const double x = c * dx + s * dy, y = -s * dx + c * dy; // R^T d
    const bool analytic = x * x / 81 + y * y / 36 + dz * dz / 16 <= 1;
    inside += analytic;
    agree += analytic == (it.Get() >= 100.0f);
  }
  EXPECT_GT(inside, 100u);
  EXPECT_EQ(agree, image->GetLargestPossibleRegion().GetNumberOfPixels());
}

TEST(EllipsoidPhantom, IsTheSameForAnyNumberOfThreads)
{
  auto render = [](unsigned threads)
  {
    auto source = itk::EllipsoidImageSource<FloatImage>::New();
    SetGeometry(source.GetPointer(), { 30, 30, 30 }, { 1, 1, 1 });
    source->SetNumberOfWorkUnits(threads);
    source->SetBlurSigma(1.0);
    source->SetNoiseSigma(2.0);
    source->SetSeed(7);
    source->Update();
    FloatImage::Pointer image = source->GetOutput();
    image->DisconnectPipeline();
    return image;
  };
  const auto one = render(1), four = render(4);
  const std::size_t n = one->GetLargestPossibleRegion().GetNumberOfPixels();
  EXPECT_TRUE(std::equal(one->GetBufferPointer(), one->GetBufferPointer() + n, four->GetBufferPointer()));
}

TEST(TorusPhantom, VolumesAndTopologyFacts)
{
  auto torus = itk::TorusImageSource<ByteImage>::New();
  SetGeometry(torus.GetPointer(), { 80, 80, 30 }, { 0.5, 0.5, 0.5 });
  torus->SetMajorRadius(12);
  torus->SetMinorRadius(4);
  torus->SetRendering(dciso::PhantomRendering::Binary);
  torus->Update();
  const auto facts = nlohmann::json::parse(torus->GetSidecarJSON());
  EXPECT_EQ(facts["genus"], 1);
  EXPECT_EQ(facts["euler_characteristic_surface"], 0);
  EXPECT_NEAR(
    SumOfValues(torus->GetOutput()) * VoxelVolume(torus->GetOutput()) / facts["volume"].get<double>(), 1.0, 0.02);
  torus->SetGenus(2);
  const auto doubleFacts = nlohmann::json::parse(torus->GetSidecarJSON());
  EXPECT_EQ(doubleFacts["phantom"], "double-torus");
  EXPECT_EQ(doubleFacts["euler_characteristic_surface"], -2);
}

TEST(TrabecularPhantom, MeetsItsPorosityAndIsSeeded)
{
  auto bone = itk::TrabecularBoneImageSource<ByteImage>::New();
  SetGeometry(bone.GetPointer(), { 60, 60, 60 }, { 0.4, 0.4, 0.4 });
  dciso::TrabecularParameters p;
  p.container = "ball";
  p.containerRadius = 11;
  p.porosity = 0.75;
  bone->SetTrabecularParameters(p);
  bone->SetRendering(dciso::PhantomRendering::Binary);
  bone->SetSeed(3);
  bone->Update();
  const auto facts = nlohmann::json::parse(bone->GetSidecarJSON());
  const double boneVolume = SumOfValues(bone->GetOutput()) * VoxelVolume(bone->GetOutput());
  EXPECT_NEAR(boneVolume / facts["container_volume"].get<double>(), 0.25, 0.03);
  const double threshold = facts["gyroid_threshold"].get<double>();
  bone->SetSeed(4);
  EXPECT_NE(nlohmann::json::parse(bone->GetSidecarJSON())["gyroid_threshold"].get<double>(), threshold);
}

TEST(NoisePhantom, DeterministicRangeAndLevel)
{
  auto noise = itk::NoiseImageSource<FloatImage>::New();
  SetGeometry(noise.GetPointer(), { 10, 10, 10 }, { 1, 1, 1 });
  noise->SetMinimum(-5);
  noise->SetMaximum(5);
  noise->SetSeed(11);
  noise->Update();
  const FloatImage * image = noise->GetOutput();
  float lo = 1e9f, hi = -1e9f;
  for (std::size_t i = 0; i < 1000; ++i)
  {
    lo = std::min(lo, image->GetBufferPointer()[i]);
    hi = std::max(hi, image->GetBufferPointer()[i]);
  }
  EXPECT_GE(lo, -5.0f);
  EXPECT_LT(hi, 5.0f);
  EXPECT_GT(hi - lo, 9.0f);
  EXPECT_DOUBLE_EQ(noise->GetLevel(), 0.0);
  EXPECT_EQ(nlohmann::json::parse(noise->GetSidecarJSON())["phantom"], "noise");
}

TEST(Phantoms, RejectImpossibleRequests)
{
  auto huge = itk::EllipsoidImageSource<FloatImage>::New();
  SetGeometry(huge.GetPointer(), { 100000, 100000, 100000 }, { 1, 1, 1 });
  EXPECT_THROW(huge->Update(), itk::ExceptionObject);
  auto bad = itk::EllipsoidImageSource<FloatImage>::New();
  SetGeometry(bad.GetPointer(), { 4, 4, 4 }, { 1, 1, 1 });
  bad->SetSemiAxes({ 1, -1, 1 });
  EXPECT_THROW(bad->Update(), itk::ExceptionObject);
}

TEST(Phantoms, APartOfThePhantomHasTheWholePhantomsValues)
{
  // A filter that asks for 8^3 voxels of a 32^3 ellipsoid: the source renders all of it (the blur
  // and the noise need all of it), and the part comes out of the whole. It used to allocate the
  // requested 8^3 and write all 32^3 into it.
  using ImageType = itk::Image<float, 3>;
  auto whole = itk::EllipsoidImageSource<ImageType>::New();
  whole->SetSize({ { 32, 32, 32 } });
  whole->SetSemiAxes({ 12, 10, 8 });
  whole->SetBlurSigma(0.8);
  whole->Update();
  auto source = itk::EllipsoidImageSource<ImageType>::New();
  source->SetSize({ { 32, 32, 32 } });
  source->SetSemiAxes({ 12, 10, 8 });
  source->SetBlurSigma(0.8);
  std::vector<float> progress;
  auto observer = itk::CStyleCommand::New();
  observer->SetClientData(&progress);
  observer->SetCallback(
    [](itk::Object * caller, const itk::EventObject &, void * data)
    { static_cast<std::vector<float> *>(data)->push_back(static_cast<itk::ProcessObject *>(caller)->GetProgress()); });
  source->AddObserver(itk::ProgressEvent(), observer);
  auto roi = itk::RegionOfInterestImageFilter<ImageType, ImageType>::New();
  roi->SetInput(source->GetOutput());
  ImageType::RegionType part({ { 12, 4, 20 } }, { { 8, 8, 8 } });
  roi->SetRegionOfInterest(part);
  roi->Update();
  std::size_t compared = 0;
  for (itk::ImageRegionConstIteratorWithIndex<ImageType> it(roi->GetOutput(),
                                                            roi->GetOutput()->GetLargestPossibleRegion());
       !it.IsAtEnd();
       ++it, ++compared)
  {
    auto index = it.GetIndex();
    for (unsigned a = 0; a < 3; ++a)
    {
      index[a] += part.GetIndex()[a] - roi->GetOutput()->GetLargestPossibleRegion().GetIndex()[a];
    }
    ASSERT_EQ(it.Get(), whole->GetOutput()->GetPixel(index)) << index;
  }
  EXPECT_EQ(compared, 512u);
  // Progress moves, from the rendering to the end.
  ASSERT_FALSE(progress.empty());
  EXPECT_TRUE(std::any_of(progress.begin(), progress.end(), [](float p) { return p > 0 && p < 1; }));
  EXPECT_EQ(progress.back(), 1.0f);
}
