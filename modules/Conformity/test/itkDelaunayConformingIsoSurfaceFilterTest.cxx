#include "itkDelaunayConformingIsoSurfaceFilter.h"

#include "dcisoDigitalTopology.h"
#include "dcisoIsoSurfaceTestSupport.h"
#include "itkImplicitShapeImageSource.h"

#include <itkCommand.h>

#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

// Every member of the filter compiles (another mesh type than the library's instantiation).
template class itk::DelaunayConformingIsoSurfaceFilter<itk::Image<float, 3>, itk::Mesh<float, 3>>;

using dciso::ConnectednessPair;
using dciso::test::Analyze;
using dciso::test::MakeImage;
using dciso::test::SurfaceMesh;

namespace
{
constexpr double Pi = 3.14159265358979323846;

template<typename TImage>
SurfaceMesh::Pointer Surface(const TImage * image, double level, ConnectednessPair pair, unsigned threads = 0)
{
  auto filter = itk::DelaunayConformingIsoSurfaceFilter<TImage>::New();
  filter->SetInput(image);
  filter->SetLevel(level);
  filter->SetConnectednessPair(pair);
  filter->SetTriangulationMode(dciso::TriangulationMode::Hull); // the paper's construction
  if (threads > 0)
  {
    filter->SetNumberOfWorkUnits(threads);
  }
  filter->Update();
  SurfaceMesh::Pointer mesh = filter->GetOutput();
  mesh->DisconnectPipeline();
  return mesh;
}

/** Closed, oriented, manifold, outward, clean, and chi = 2 chi(digital object). */
template<typename TImage>
void ExpectTopologicallyRight(const TImage * image, double level, ConnectednessPair pair, const std::string & what)
{
  const auto mesh = Surface(image, level, pair);
  const auto report = Analyze(mesh);
  const auto flags = dciso::test::InnerFlags(image, level);
  const long long digital = dciso::DigitalEulerCharacteristic(flags, dciso::test::SizeOf(image), pair);
  SCOPED_TRACE(what + " pair " + dciso::ToString(pair));
  EXPECT_TRUE(report.IsClosedOrientedManifold()) << report.Summary();
  EXPECT_EQ(report.degenerateTriangles, 0u);
  EXPECT_EQ(report.duplicatePoints, 0u);
  EXPECT_EQ(report.numberOfReferencedPoints, report.numberOfPoints) << "every C-vertex is used";
  EXPECT_EQ(report.eulerCharacteristic, 2 * digital);
  if (report.numberOfTriangles > 0)
  {
    EXPECT_GT(report.volume, 0.0) << "triangles must point outward";
  }
}

template<typename TImage>
typename TImage::Pointer EllipsoidImage(std::array<unsigned, 3> size,
                                        std::array<double, 3> spacing,
                                        dciso::Vector3 axes,
                                        dciso::PhantomRendering rendering = dciso::PhantomRendering::Grey)
{
  auto source = itk::EllipsoidImageSource<TImage>::New();
  typename itk::EllipsoidImageSource<TImage>::SizeType s;
  typename itk::EllipsoidImageSource<TImage>::SpacingType sp;
  for (int i = 0; i < 3; ++i)
  {
    s[i] = size[i];
    sp[i] = spacing[i];
  }
  source->SetSize(s);
  source->SetSpacing(sp);
  source->SetSemiAxes(axes);
  source->SetRendering(rendering);
  source->Update();
  typename TImage::Pointer image = source->GetOutput();
  image->DisconnectPipeline();
  return image;
}

double EllipsoidArea(dciso::Vector3 axes)
{
  auto source = itk::EllipsoidImageSource<itk::Image<float, 3>>::New();
  source->SetSemiAxes(axes);
  return nlohmann::json::parse(source->GetSidecarJSON())["surface_area"].get<double>();
}
} // namespace

TEST(IsoSurfaceFilter, EverySingleBlockConfigurationForEveryPair)
{
  std::mt19937 random(5);
  std::uniform_real_distribution<float> u(0.05f, 1.0f);
  for (const auto pair : dciso::AllConnectednessPairs)
  {
    for (unsigned c = 0; c < 256; ++c)
    {
      std::vector<float> grey(8), binary(8);
      for (int i = 0; i < 8; ++i)
      {
        const bool inner = (c >> i) & 1u;
        grey[i] = inner ? 0.5f + u(random) : 0.5f - u(random);
        binary[i] = inner ? 1.0f : 0.0f;
      }
      ExpectTopologicallyRight(
        MakeImage<float>({ 2, 2, 2 }, grey).GetPointer(), 0.5, pair, "grey block " + std::to_string(c));
      ExpectTopologicallyRight(
        MakeImage<float>({ 2, 2, 2 }, binary).GetPointer(), 0.5, pair, "binary block " + std::to_string(c));
    }
  }
}

TEST(IsoSurfaceFilter, NoiseBinaryAndTiesAreClosedManifoldsWithTheDigitalTopology)
{
  std::mt19937 random(17);
  for (const auto pair : dciso::AllConnectednessPairs)
  {
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    std::vector<float> noise(14 * 13 * 12);
    for (float & v : noise)
    {
      v = uniform(random);
    }
    ExpectTopologicallyRight(MakeImage<float>({ 14, 13, 12 }, noise).GetPointer(), 0.5, pair, "grey noise");

    // Integer values equal to the level: t is 0 or 1 and must be clamped.
    std::uniform_int_distribution<int> small(0, 4);
    std::vector<short> ties(12 * 12 * 12);
    for (short & v : ties)
    {
      v = static_cast<short>(small(random));
    }
    ExpectTopologicallyRight(MakeImage<short>({ 12, 12, 12 }, ties).GetPointer(), 2.0, pair, "integer ties");

    std::bernoulli_distribution coin(0.5);
    std::vector<unsigned char> binary(16 * 15 * 14);
    for (unsigned char & v : binary)
    {
      v = coin(random);
    }
    ExpectTopologicallyRight(MakeImage<unsigned char>({ 16, 15, 14 }, binary).GetPointer(), 0.5, pair, "binary");
    ExpectTopologicallyRight(
      MakeImage<unsigned char>({ 16, 15, 14 }, binary).GetPointer(), 1.0, pair, "binary at level 1 (ties)");
  }
}

TEST(IsoSurfaceFilter, ObjectsTouchingTheBorderAreClosed)
{
  const std::vector<unsigned short> full(5 * 4 * 3, 7);
  for (const auto pair : dciso::AllConnectednessPairs)
  {
    ExpectTopologicallyRight(MakeImage<unsigned short>({ 5, 4, 3 }, full).GetPointer(), 7.0, pair, "full image");
    // An ellipsoid larger than its image: cut by all six faces.
    auto cut = EllipsoidImage<itk::Image<float, 3>>({ 20, 20, 20 }, { 1, 1, 1 }, { 14, 12, 11 });
    ExpectTopologicallyRight(cut.GetPointer(), 100.0, pair, "ellipsoid cut by the border");
  }
  // A full box of 5x4x3 voxels closes half a voxel out: the box [-0.5, 4.5] x [-0.5, 3.5] x [-0.5, 2.5]
  // (volume 60) with its edges chamfered (right triangles of legs 1/2 along the 4 * (4 + 3 + 2)
  // units between extreme voxel centres) and its 8 corners cut down to tetrahedra of legs 1/2.
  const auto report =
    Analyze(Surface(MakeImage<unsigned short>({ 5, 4, 3 }, full).GetPointer(), 7.0, ConnectednessPair::Pair6_18));
  const double chamfered = 60.0 - 36.0 * 0.125 - 8.0 * (0.125 - 0.125 / 6.0);
  EXPECT_NEAR(report.volume, chamfered, 1e-9);
}

TEST(IsoSurfaceFilter, AnisotropicSpacingAndFlippedDirectionsPointOutward)
{
  auto image = EllipsoidImage<itk::Image<float, 3>>({ 40, 40, 12 }, { 0.5, 0.5, 2.0 }, { 8, 6, 5 });
  const auto reference = Analyze(Surface(image.GetPointer(), 100.0, ConnectednessPair::Pair6_18));
  EXPECT_TRUE(reference.IsClosedOrientedManifold());
  const double volume = 4.0 / 3.0 * Pi * 8 * 6 * 5;
  EXPECT_NEAR(reference.volume / volume, 1.0, 0.03);

  // Same voxels with a flipped (det = -1) and a rotated direction: same volume and area, outward.
  itk::Image<float, 3>::DirectionType flip;
  flip.SetIdentity();
  flip[0][0] = -1;
  itk::Image<float, 3>::DirectionType rotation;
  rotation.Fill(0);
  rotation[0][2] = 1;
  rotation[1][0] = 1;
  rotation[2][1] = 1;
  for (const auto & direction : { flip, rotation })
  {
    image->SetDirection(direction);
    for (const auto pair : dciso::AllConnectednessPairs)
    {
      const auto report = Analyze(Surface(image.GetPointer(), 100.0, pair));
      EXPECT_TRUE(report.IsClosedOrientedManifold()) << report.Summary();
      EXPECT_GT(report.volume, 0.0);
      EXPECT_NEAR(report.volume / reference.volume, 1.0, 0.01);
    }
  }
}

TEST(IsoSurfaceFilter, GreyEllipsoidAreaAndVolumeConvergeToTheAnalyticValues)
{
  for (const auto & spacing : { std::array<double, 3>{ 1, 1, 1 }, std::array<double, 3>{ 0.8, 1.0, 1.6 } })
  {
    double previousError = std::numeric_limits<double>::infinity();
    for (const double across : { 12.0, 24.0, 48.0 })
    {
      // Semi-axes in mm such that the major axis spans `across` voxels.
      const double a = 0.5 * across * spacing[0];
      dciso::Vector3 axes{ a, 0.75 * a, 0.5 * a };
      std::array<unsigned, 3> size;
      for (int i = 0; i < 3; ++i)
      {
        size[i] = static_cast<unsigned>(std::ceil(2.0 * axes[i] / spacing[i])) + 4;
      }
      auto image = EllipsoidImage<itk::Image<float, 3>>(size, spacing, axes);
      const auto mesh = Surface(image.GetPointer(), 100.0, ConnectednessPair::Pair18_6);
      const auto report = Analyze(mesh);
      const double volume = 4.0 / 3.0 * Pi * axes[0] * axes[1] * axes[2];
      const double area = EllipsoidArea(axes);
      const double error = std::abs(report.volume / volume - 1.0) + std::abs(report.area / area - 1.0);
      SCOPED_TRACE("across " + std::to_string(across) + " voxels, spacing z " + std::to_string(spacing[2]));
      EXPECT_LT(error, previousError);
      previousError = error;
      if (across == 48.0)
      {
        EXPECT_NEAR(report.volume / volume, 1.0, 0.01);
        EXPECT_NEAR(report.area / area, 1.0, 0.01);
      }
      // Every vertex within one voxel of the surface (radial distance bounds the true distance).
      double worst = 0;
      for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
      {
        itk::Point<double, 3> c;
        for (int i = 0; i < 3; ++i)
        {
          c[i] = 0.5 * (size[i] - 1) * spacing[i];
        }
        const auto d = it.Value() - c;
        const double r = std::sqrt(d[0] * d[0] / (axes[0] * axes[0]) + d[1] * d[1] / (axes[1] * axes[1]) +
                                   d[2] * d[2] / (axes[2] * axes[2]));
        worst = std::max(worst, d.GetNorm() * std::abs(1.0 - 1.0 / r));
      }
      EXPECT_LT(worst, std::min({ spacing[0], spacing[1], spacing[2] }));
    }
  }
}

TEST(IsoSurfaceFilter, TorusAndDoubleTorusHaveGenusOneAndTwoForEveryPair)
{
  for (const unsigned genus : { 1u, 2u })
  {
    auto source = itk::TorusImageSource<itk::Image<float, 3>>::New();
    itk::Size<3> size;
    size[0] = genus == 1 ? 40 : 72;
    size[1] = 40;
    size[2] = 16;
    source->SetSize(size);
    source->SetMajorRadius(11);
    source->SetMinorRadius(4.5);
    source->SetGenus(genus);
    source->Update();
    for (const auto pair : dciso::AllConnectednessPairs)
    {
      const auto report = Analyze(Surface(source->GetOutput(), source->GetLevel(), pair));
      EXPECT_TRUE(report.IsClosedOrientedManifold()) << report.Summary();
      EXPECT_EQ(report.eulerCharacteristic, genus == 1 ? 0 : -2) << dciso::ToString(pair);
      EXPECT_EQ(report.connectedComponents, 1u);
    }
  }
}

TEST(IsoSurfaceFilter, ResultDoesNotDependOnTheNumberOfThreads)
{
  auto image = EllipsoidImage<itk::Image<float, 3>>({ 50, 41, 33 }, { 1, 1, 1 }, { 20, 16, 12 });
  const auto one = dciso::test::ToArrays(Surface(image.GetPointer(), 100.0, ConnectednessPair::Pair6_26, 1));
  const auto many = dciso::test::ToArrays(Surface(image.GetPointer(), 100.0, ConnectednessPair::Pair6_26, 7));
  EXPECT_GT(one.triangles.size(), 1000u);
  EXPECT_EQ(one.points, many.points);
  EXPECT_EQ(one.triangles, many.triangles);
}

TEST(IsoSurfaceFilter, SelectsOneLabelOfALabelMap)
{
  // Labels 1 | 2 | 3 in three slabs along x; label 2 alone is a 2x4x4 box.
  std::vector<unsigned char> labels(6 * 4 * 4);
  for (std::size_t i = 0; i < labels.size(); ++i)
  {
    labels[i] = static_cast<unsigned char>(1 + (i % 6) / 2);
  }
  auto image = MakeImage<unsigned char>({ 6, 4, 4 }, labels);
  auto filter = itk::DelaunayConformingIsoSurfaceFilter<itk::Image<unsigned char, 3>>::New();
  filter->SetInput(image);
  filter->SelectLabelOn();
  filter->SetLabel(2);
  filter->SetTriangulationMode(dciso::TriangulationMode::Hull);
  filter->Update();
  const auto report = Analyze(filter->GetOutput());
  EXPECT_TRUE(report.IsClosedOrientedManifold());
  EXPECT_EQ(report.eulerCharacteristic, 2);
  // Midpoint vertices: the box of 2x4x4 voxel centres grown by half a voxel, minus cut corners.
  EXPECT_LT(report.volume, 2.0 * 4 * 4);
  EXPECT_GT(report.volume, 0.8 * 2.0 * 4 * 4);
  // Its mirror along x is also label 2: the surface is centred on x = 2.5.
  double sumX = 0;
  for (auto it = filter->GetOutput()->GetPoints()->Begin(); it != filter->GetOutput()->GetPoints()->End(); ++it)
  {
    sumX += it.Value()[0];
  }
  EXPECT_NEAR(sumX / filter->GetOutput()->GetNumberOfPoints(), 2.5, 1e-9);
}

TEST(IsoSurfaceFilter, RejectsBadInputWithClearErrors)
{
  auto image = EllipsoidImage<itk::Image<float, 3>>({ 10, 10, 10 }, { 1, 1, 1 }, { 3, 3, 3 });
  auto filter = itk::DelaunayConformingIsoSurfaceFilter<itk::Image<float, 3>>::New();
  filter->SetInput(image);
  filter->SetLevel(100);
  EXPECT_THROW(filter->SetConnectednessPair("6,6"), itk::ExceptionObject);

  itk::Image<float, 3>::DirectionType sheared;
  sheared.SetIdentity();
  sheared[0][1] = 0.5;
  image->SetDirection(sheared);
  try
  {
    filter->Update();
    FAIL() << "a sheared direction must be rejected";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("not orthogonal"), std::string::npos) << e.GetDescription();
  }
  image->SetDirection(itk::Image<float, 3>::DirectionType::GetIdentity());
  image->GetBufferPointer()[123] = std::numeric_limits<float>::quiet_NaN();
  image->Modified();
  try
  {
    filter->Update();
    FAIL() << "NaN voxels must be rejected";
  }
  catch (const itk::ExceptionObject & e)
  {
    EXPECT_NE(std::string(e.GetDescription()).find("NaN"), std::string::npos) << e.GetDescription();
  }
  // An infinite voxel inside the ball, and one outside next to its surface: no C-vertex can be
  // interpolated towards them.
  for (const std::size_t voxel : { std::size_t(555), std::size_t(552) })
  {
    image->GetBufferPointer()[123] = 0;
    image->GetBufferPointer()[voxel] =
      voxel == 555 ? std::numeric_limits<float>::infinity() : -std::numeric_limits<float>::infinity();
    image->Modified();
    try
    {
      filter->Update();
      FAIL() << "infinite voxels must be rejected";
    }
    catch (const itk::ExceptionObject & e)
    {
      EXPECT_NE(std::string(e.GetDescription()).find("1 non-finite voxels"), std::string::npos) << e.GetDescription();
    }
    image->GetBufferPointer()[voxel] = 100;
  }
  image->GetBufferPointer()[123] = 0;
  image->Modified();
  filter->SetLevel(1e9); // above every value: an empty mesh, not an error at this level
  filter->Update();
  EXPECT_EQ(filter->GetOutput()->GetNumberOfCells(), 0u);
}

TEST(IsoSurfaceFilter, ClassifiesExactlyAsValueGreaterOrEqualToTheLevel)
{
  // Levels between representable values, at them, and beyond the type's range.
  const std::vector<short> shorts{ -32768, -3, -2, 0, 1, 2, 3, 32767 };
  const std::vector<float> floats{ -1e30f, 0.1f, 0.2f, 1.0f, std::nextafter(1.0f, 2.0f), 3.0f, 1e30f, 7.0f };
  for (const double level : { -40000.0, -2.5, -2.0, 0.0, 0.5, 2.0, 2.0000001, 32767.0, 40000.0 })
  {
    auto mesh = Surface(MakeImage<short>({ 8, 1, 1 }, shorts).GetPointer(), level, ConnectednessPair::Pair6_18);
    std::size_t inner = 0;
    for (short v : shorts)
    {
      inner += double(v) >= level;
    }
    // A row of separated or joined voxels: the surface has a vertex on each x-edge crossing and
    // 4 + 4 around each inner voxel's y- and z-edges; compare the count of z-edge vertices.
    std::size_t zVertices = 0;
    for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
    {
      zVertices += std::abs(it.Value()[2]) > 0.25 && it.Value()[1] == 0.0;
    }
    EXPECT_EQ(zVertices, 2 * inner) << "short, level " << level;
  }
  for (const double level : { 0.1, double(0.1f), 1.0, 1.0000000001, 2.9999999, 1e31 })
  {
    auto mesh = Surface(MakeImage<float>({ 8, 1, 1 }, floats).GetPointer(), level, ConnectednessPair::Pair6_18);
    std::size_t inner = 0;
    for (float v : floats)
    {
      inner += double(v) >= level;
    }
    std::size_t zVertices = 0;
    for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
    {
      zVertices += std::abs(it.Value()[2]) > 0.25 && it.Value()[1] == 0.0;
    }
    EXPECT_EQ(zVertices, 2 * inner) << "float, level " << level;
  }
}

TEST(IsoSurfaceFilter, ConformsByDefault)
{
  auto filter = itk::DelaunayConformingIsoSurfaceFilter<itk::Image<float, 3>>::New();
  EXPECT_EQ(filter->GetTriangulationMode(), dciso::TriangulationMode::Conforming);
  filter->SetInput(EllipsoidImage<itk::Image<float, 3>>({ 20, 20, 20 }, { 1, 1, 1 }, { 8, 6, 4 }));
  filter->SetLevel(100);
  filter->Update();
  EXPECT_EQ(filter->GetNumberOfDelaunayFacets(), filter->GetOutput()->GetNumberOfCells());
  EXPECT_TRUE(filter->GetDelaunayTriangulation());
}

TEST(IsoSurfaceFilter, TriangleCellsLiveAsLongAsTheirContainer)
{
  // The triangles sit in one block owned by the cells container (dciso::CellBlockContainer). A
  // mesh that shares the container keeps them alive after the filter and its output are gone, and
  // when that mesh goes last, nothing deletes them one by one (with the allocation method left at
  // cell by cell, the mesh would free pointers into the block: glibc aborts).
  using TriangleType = itk::TriangleCell<SurfaceMesh::CellType>;
  auto copy = SurfaceMesh::New();
  std::vector<std::array<SurfaceMesh::PointIdentifier, 3>> expected;
  {
    auto filter = itk::DelaunayConformingIsoSurfaceFilter<itk::Image<float, 3>>::New();
    filter->SetInput(EllipsoidImage<itk::Image<float, 3>>({ 24, 24, 24 }, { 1, 1, 1 }, { 10, 7, 5 }));
    filter->SetLevel(100.0);
    filter->Update();
    const SurfaceMesh::CellsContainer * cells = filter->GetOutput()->GetCells();
    for (auto it = cells->Begin(); it != cells->End(); ++it)
    {
      ASSERT_EQ(it.Value()->GetType(), itk::CellGeometryEnum::TRIANGLE_CELL);
      ASSERT_NE(dynamic_cast<const TriangleType *>(it.Value()), nullptr);
      const auto * ids = it.Value()->PointIdsBegin();
      expected.push_back({ ids[0], ids[1], ids[2] });
    }
    copy->SetCellsAllocationMethod(filter->GetOutput()->GetCellsAllocationMethod());
    copy->SetCells(filter->GetOutput()->GetCells());
  }
  ASSERT_GT(expected.size(), 100u);
  std::size_t i = 0;
  for (auto it = copy->GetCells()->Begin(); it != copy->GetCells()->End(); ++it, ++i)
  {
    const auto * ids = it.Value()->PointIdsBegin();
    EXPECT_EQ((std::array<SurfaceMesh::PointIdentifier, 3>{ ids[0], ids[1], ids[2] }), expected[i]);
  }
  copy = nullptr;
}

TEST(IsoSurfaceFilter, InterpolatesValuesNearTheEndsOfTheDoubleRangeWithoutOverflow)
{
  // The grey ellipsoid minus its level, steepened and clamped to [-100, 100] (so that many edges
  // join -100 to 100), and the same scaled by 2^1017 (up to +-1.4e308, where the difference of two
  // such values overflows). Scaling by a power of two is exact: the C-vertices must be the same.
  using DoubleImage = itk::Image<double, 3>;
  const auto grey = EllipsoidImage<itk::Image<float, 3>>({ 16, 16, 16 }, { 1, 1, 1 }, { 6, 5, 4 });
  auto surfaceOf = [&](double scale)
  {
    auto image = DoubleImage::New();
    image->SetRegions(grey->GetLargestPossibleRegion());
    image->Allocate();
    for (std::size_t i = 0; i < grey->GetLargestPossibleRegion().GetNumberOfPixels(); ++i)
    {
      image->GetBufferPointer()[i] =
        std::clamp(10.0 * (double(grey->GetBufferPointer()[i]) - 100.0), -100.0, 100.0) * scale;
    }
    auto filter = itk::DelaunayConformingIsoSurfaceFilter<DoubleImage>::New();
    filter->SetInput(image);
    filter->SetLevel(0.0);
    filter->Update();
    return dciso::ToArrays(filter->GetOutput());
  };
  const auto plain = surfaceOf(1.0), huge = surfaceOf(std::ldexp(1.0, 1017));
  ASSERT_GT(plain.triangles.size(), 300u);
  EXPECT_EQ(huge.triangles, plain.triangles);
  EXPECT_EQ(huge.points, plain.points);
}

TEST(IsoSurfaceFilter, ReportsProgressOverEveryPhase)
{
  // Conforming mode: the surface takes the first few per cent, the triangulation most of the rest,
  // then the cubes' facet programme and the refinement; the bar must not be full before them.
  auto filter = itk::DelaunayConformingIsoSurfaceFilter<itk::Image<float, 3>>::New();
  filter->SetInput(EllipsoidImage<itk::Image<float, 3>>({ 24, 24, 24 }, { 1, 1, 1 }, { 10, 7, 5 }));
  filter->SetLevel(100.0);
  std::vector<float> progress;
  auto observer = itk::CStyleCommand::New();
  observer->SetClientData(&progress);
  observer->SetCallback(
    [](itk::Object * caller, const itk::EventObject &, void * data)
    { static_cast<std::vector<float> *>(data)->push_back(static_cast<itk::ProcessObject *>(caller)->GetProgress()); });
  filter->AddObserver(itk::ProgressEvent(), observer);
  filter->Update();
  ASSERT_GE(progress.size(), 4u);
  EXPECT_TRUE(std::is_sorted(progress.begin(), progress.end()));
  auto any = [&](float low, float high)
  { return std::any_of(progress.begin(), progress.end(), [&](float p) { return p > low && p < high; }); };
  EXPECT_TRUE(any(0.0f, 0.05f)) << "no progress during the surface";
  EXPECT_TRUE(any(0.85f, 0.995f)) << "no progress between the triangulation and the end";
  EXPECT_FALSE(any(0.05f, 0.85f)) << "the surface's phase went past its share";
  EXPECT_EQ(progress.back(), 1.0f);
}
