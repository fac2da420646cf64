// The file a user gets is what counts: every written triangle must be a Delaunay facet of the
// written points, under any direction matrix a NIfTI or NRRD header can hold.
//
// Each input is rendered once, with the identity direction; only its header changes (the same
// voxels under a flip, an axis permutation or an oblique rotation, with an origin far from 0), as
// when a reader gives a clinical image its orientation. `dciso surface` writes the surface, and
// `dciso-check-written-mesh` (CGAL's and VTK's readers and a fresh CGAL triangulation; none of the
// toolkit's code) checks every written triangle with is_facet. Area, volume and Euler
// characteristic must equal those of the identity run, and the surface must stay outward.
#include "dcisoProcessTestSupport.h"
#include "itkImplicitShapeImageSource.h"

#include <itkImageFileWriter.h>
#include <itkRegionOfInterestImageFilter.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <functional>
#include <fstream>
#include <map>
#include <string>
#include <vector>

namespace
{
namespace fs = std::filesystem;
using dciso::test::Result;
using dciso::test::Scratch;
using dciso::test::Slurp;
using Matrix = std::array<std::array<double, 3>, 3>;

Result RunDciso(const std::string & arguments)
{
  return dciso::test::Run(DCISO_EXECUTABLE, arguments);
}

/** What the independent checker says of a written file. */
struct Checked
{
  double triangles{ 0 }, facets{ 0 }, area{ 0 }, volume{ 0 }, euler{ 0 }, oriented{ 0 }, edgeManifold{ 0 };
  /** 1 if two triangles cross, 0 if none do, -1 if the file is not a polygon mesh. */
  double selfIntersecting{ -1 };
  std::string pointType;
  /** Edge lengths, and VTK's vtkMeshQuality: triangle angles; tetrahedra, their smallest dihedral
   * angle and largest radius ratio. */
  double shortestEdge{ 0 }, longestEdge{ 0 }, minAngle{ 0 }, maxAngle{ 0 }, tetrahedra{ 0 }, minDihedral{ 0 },
    maxRadiusRatio{ 0 };
};

Checked Check(const std::string & file)
{
  const Result r = dciso::test::Run(DCISO_CHECKER, file);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  std::istringstream words(r.out);
  std::map<std::string, std::string> fields;
  std::string key, value;
  while (words >> key >> value)
  {
    fields[key] = value;
  }
  Checked c;
  const std::pair<const char *, double Checked::*> numbers[] = {
    { "triangles", &Checked::triangles },
    { "facets", &Checked::facets },
    { "area", &Checked::area },
    { "volume", &Checked::volume },
    { "euler", &Checked::euler },
    { "oriented", &Checked::oriented },
    { "edge_manifold", &Checked::edgeManifold },
    { "self_intersecting", &Checked::selfIntersecting },
    { "shortest_edge", &Checked::shortestEdge },
    { "longest_edge", &Checked::longestEdge },
    { "min_angle_deg", &Checked::minAngle },
    { "max_angle_deg", &Checked::maxAngle },
    { "tetrahedra", &Checked::tetrahedra },
    { "min_dihedral_deg", &Checked::minDihedral },
    { "max_radius_ratio", &Checked::maxRadiusRatio },
  };
  for (const auto & [name, member] : numbers)
  {
    c.*member = std::stod(fields.at(name));
  }
  c.pointType = fields.at("point_type");
  return c;
}

struct Direction
{
  std::string name;
  Matrix matrix;
};

/** A rotation of `degrees` about `axis` (Rodrigues). */
Matrix Rotation(double degrees, std::array<double, 3> axis)
{
  const double n = std::sqrt(axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]);
  for (double & a : axis)
  {
    a /= n;
  }
  const double c = std::cos(degrees * M_PI / 180), s = std::sin(degrees * M_PI / 180);
  const auto [x, y, z] = axis;
  return { { { c + x * x * (1 - c), x * y * (1 - c) - z * s, x * z * (1 - c) + y * s },
             { y * x * (1 - c) + z * s, c + y * y * (1 - c), y * z * (1 - c) - x * s },
             { z * x * (1 - c) - y * s, z * y * (1 - c) + x * s, c + z * z * (1 - c) } } };
}

const std::vector<Direction> & Directions()
{
  static const std::vector<Direction> directions{
    { "identity", { { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } } },
    { "flipX", { { { -1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } } },
    { "flipY", { { { 1, 0, 0 }, { 0, -1, 0 }, { 0, 0, 1 } } } },
    { "flipZ", { { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, -1 } } } },
    { "LPStoRAS", { { { -1, 0, 0 }, { 0, -1, 0 }, { 0, 0, 1 } } } },
    // Signed axis permutations, as NIfTI readers give for sagittal and coronal acquisitions.
    { "permutationA", { { { 0, 0, -1 }, { 1, 0, 0 }, { 0, -1, 0 } } } },
    { "permutationB", { { { 0, 1, 0 }, { 0, 0, 1 }, { -1, 0, 0 } } } },
    { "oblique", Rotation(23, { 1, 2, 3 }) },
  };
  return directions;
}

/** The origin of every run but the identity one: far from 0, as in scanner coordinates. */
constexpr std::array<double, 3> FarOrigin{ -118.7, -132.2, 22.8 };

/** Grey data in general position: the surface under any direction is the identity run's, to
 * rounding. */
constexpr double GeneralPositionTolerance = 1e-9;
/** Binary, label and integer data put C-vertices on exactly cospherical sets, whose Delaunay
 * triangulation CGAL chooses by the lexicographic order of the written coordinates (and by their
 * rounding, with an origin far from 0). A flip or a permutation changes that order, so a loop may
 * take the other of two triangulations made of facets: the same loops, the same topology, but
 * another area and volume. Measured: at most 3.6e-3 relative over these inputs (docs/conformity.md).
 * Breaking the ties in index order instead was tried: then 500 of the written triangles are not
 * facets of a fresh CGAL triangulation, which is the user's check, and the areas still differ. */
constexpr double ExactTiesTolerance = 1e-2;

/** One input: an image (identity direction), how it is written, the selections of the surface
 * (a level, or each label of a label map), and how far area and volume may move with the header. */
struct Input
{
  std::string name;
  std::function<itk::ImageBase<3>::Pointer()> make;
  std::vector<std::string> selections;
  double tolerance;
};

using FloatImage = itk::Image<float, 3>;
using ByteImage = itk::Image<unsigned char, 3>;
using ShortImage = itk::Image<short, 3>;

FloatImage::Pointer GreyEllipsoid(std::array<unsigned, 3> size, std::array<double, 3> spacing)
{
  auto s = itk::EllipsoidImageSource<FloatImage>::New();
  s->SetSemiAxes({ 7.5, 5.5, 4.5 });
  s->SetCenter({ 9.7, 10.3, 9.4 }); // off-centre: no symmetry of the grid hides a tie
  return dciso::RenderPhantom(s.GetPointer(), size, spacing);
}

const std::vector<Input> & Inputs()
{
  static const std::vector<Input> inputs{
    { "binaryEllipsoid",
      []
      {
        auto s = itk::EllipsoidImageSource<ByteImage>::New();
        s->SetSemiAxes({ 7.5, 5.5, 4.5 });
        s->SetRendering(dciso::PhantomRendering::Binary);
        return itk::ImageBase<3>::Pointer(dciso::RenderPhantom(s.GetPointer(), { 20, 20, 16 }, { 1, 1, 1.25 }));
      },
      { "--level 1" },
      ExactTiesTolerance },
    { "labelMap",
      []
      {
        // Three labels, nested shells of a grey ellipsoid: label 2 is a hollow shell.
        const auto grey = GreyEllipsoid({ 20, 20, 16 }, { 1, 1, 1.25 });
        auto labels = ByteImage::New();
        labels->CopyInformation(grey);
        labels->SetRegions(grey->GetLargestPossibleRegion());
        labels->Allocate();
        for (std::size_t i = 0; i < grey->GetBufferedRegion().GetNumberOfPixels(); ++i)
        {
          const float v = grey->GetBufferPointer()[i];
          labels->GetBufferPointer()[i] = v >= 140 ? 3 : v >= 100 ? 2 : v >= 60 ? 1 : 0;
        }
        return itk::ImageBase<3>::Pointer(labels);
      },
      { "--label 1", "--label 2", "--label 3" },
      ExactTiesTolerance },
    { "integerTies",
      []
      {
        // Integer grey values 0..5 at level 2: many C-vertices at t = eps and cospherical sets.
        auto noise = itk::NoiseImageSource<FloatImage>::New();
        noise->SetMinimum(0);
        noise->SetMaximum(6);
        noise->SetBlurSigma(1.0);
        const auto values = dciso::RenderPhantom(noise.GetPointer(), { 14, 14, 12 }, { 1, 1, 1 });
        auto image = ShortImage::New();
        image->CopyInformation(values);
        image->SetRegions(values->GetLargestPossibleRegion());
        image->Allocate();
        for (std::size_t i = 0; i < values->GetBufferedRegion().GetNumberOfPixels(); ++i)
        {
          image->GetBufferPointer()[i] = static_cast<short>(std::lround(2.5 * values->GetBufferPointer()[i] - 5));
        }
        return itk::ImageBase<3>::Pointer(image);
      },
      { "--level 2" },
      ExactTiesTolerance },
    { "noisyBone",
      []
      {
        auto bone = itk::TrabecularBoneImageSource<FloatImage>::New();
        dciso::TrabecularParameters p;
        p.containerRadius = 10;
        p.period = 7;
        bone->SetTrabecularParameters(p);
        bone->SetBlurSigma(0.7);
        bone->SetNoiseSigma(2.0);
        return itk::ImageBase<3>::Pointer(dciso::RenderPhantom(bone.GetPointer(), { 24, 24, 20 }, { 1, 1, 1 }));
      },
      { "--level 100" },
      GeneralPositionTolerance },
    { "greyEllipsoid",
      [] {
        return itk::ImageBase<3>::Pointer(GreyEllipsoid({ 20, 20, 16 }, { 1, 1, 1.25 }));
      },
      { "--level 100" },
      GeneralPositionTolerance },
  };
  return inputs;
}

/** Writes the input's voxels under `direction` (and the far origin unless it is the identity). */
std::string WriteInput(const Input & input, const Direction & direction)
{
  auto image = input.make();
  itk::ImageBase<3>::DirectionType d;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      d[i][j] = direction.matrix[i][j];
    }
  }
  image->SetDirection(d);
  if (direction.name != "identity")
  {
    image->SetOrigin(FarOrigin.data());
  }
  const std::string path = (Scratch() / (input.name + "-" + direction.name + ".nrrd")).string();
  // The writer is templated on the image type: dispatch on the three pixel types used here.
  if (auto * f = dynamic_cast<FloatImage *>(image.GetPointer()))
  {
    itk::WriteImage(FloatImage::Pointer(f), path);
  }
  else if (auto * b = dynamic_cast<ByteImage *>(image.GetPointer()))
  {
    itk::WriteImage(ByteImage::Pointer(b), path);
  }
  else if (auto * s = dynamic_cast<ShortImage *>(image.GetPointer()))
  {
    itk::WriteImage(ShortImage::Pointer(s), path);
  }
  return path;
}

struct Surface
{
  Checked checked;
  nlohmann::json report;
};

Surface Extract(const std::string & image,
                const std::string & selection,
                const std::string & pair,
                const std::string & out)
{
  const std::string report = out + ".json";
  const Result r = RunDciso("surface " + image + " " + selection + " --connectivity " + pair + " --quiet -o " + out +
                            " --report " + report);
  EXPECT_EQ(r.exitCode, 0) << r.err;
  Surface s;
  if (r.exitCode == 0)
  {
    s.checked = Check(out);
    s.report = nlohmann::json::parse(Slurp(report));
  }
  return s;
}

double RelativeDifference(double a, double b)
{
  return std::abs(a - b) / std::max(std::abs(a), std::abs(b));
}

class WrittenConformity : public ::testing::TestWithParam<std::tuple<std::string, std::string>>
{
};

TEST_P(WrittenConformity, EveryWrittenTriangleIsAFacetOfAFreshTriangulation)
{
  const auto & [inputName, directionName] = GetParam();
  const Input & input =
    *std::find_if(Inputs().begin(), Inputs().end(), [&, &name = inputName](const Input & i) { return i.name == name; });
  const Direction & direction =
    *std::find_if(Directions().begin(),
                  Directions().end(),
                  [&, &name = directionName](const Direction & d) { return d.name == name; });
  const std::string identityImage = WriteInput(input, Directions()[0]);
  const std::string image = WriteInput(input, direction);
  // The text and binary formats that can hold doubles get the same check on the oblique and the
  // LPS-to-RAS runs.
  std::vector<std::string> formats{ ".vtp" };
  if (direction.name == "oblique" || direction.name == "LPStoRAS")
  {
    formats.insert(formats.end(), { ".ply", ".obj", ".off" });
  }
  for (const std::string & selection : input.selections)
  {
    for (const char * pair : { "6,18", "6,26", "18,6", "26,6" })
    {
      SCOPED_TRACE(input.name + " " + selection + " " + direction.name + " (" + pair + ")");
      std::string tag = selection + "-" + pair;
      std::replace(tag.begin(), tag.end(), ' ', '_');
      std::replace(tag.begin(), tag.end(), ',', '_');
      const Surface reference =
        Extract(identityImage, selection, pair, (Scratch() / ("identity" + tag + ".vtp")).string());
      for (const std::string & format : formats)
      {
        SCOPED_TRACE(format);
        const Surface s = Extract(image, selection, pair, (Scratch() / (direction.name + tag + format)).string());
        const Checked & c = s.checked;
        ASSERT_GT(c.triangles, 0);
        EXPECT_EQ(c.pointType, "double");
        EXPECT_EQ(c.facets, c.triangles) << c.triangles - c.facets << " written triangles are not Delaunay facets";
        // The report says what the file holds.
        EXPECT_DOUBLE_EQ(s.report["delaunay_facet_share"].get<double>(), c.facets / c.triangles);
        EXPECT_NE(s.report["delaunay_measured_on"].get<std::string>().find("written coordinates"), std::string::npos);
        // The same surface as in index space: area, volume and topology of the identity run, outward.
        EXPECT_EQ(c.triangles, reference.checked.triangles);
        EXPECT_EQ(c.euler, reference.checked.euler);
        EXPECT_EQ(c.euler, s.report["euler_characteristic_digital"].get<double>());
        EXPECT_LT(RelativeDifference(c.area, reference.checked.area), input.tolerance)
          << c.area << " " << reference.checked.area;
        EXPECT_LT(RelativeDifference(c.volume, reference.checked.volume), input.tolerance)
          << c.volume << " " << reference.checked.volume;
        EXPECT_GT(c.volume, 0) << "the triangles point inward";
        EXPECT_EQ(c.oriented, 1);
        EXPECT_EQ(c.edgeManifold, 1);
        // Facets of one triangulation never cross: the file is an embedded surface.
        EXPECT_EQ(c.selfIntersecting, 0);
      }
    }
  }
}

std::vector<std::tuple<std::string, std::string>> AllCases()
{
  std::vector<std::tuple<std::string, std::string>> cases;
  for (const Input & input : Inputs())
  {
    for (const Direction & direction : Directions())
    {
      cases.emplace_back(input.name, direction.name);
    }
  }
  return cases;
}

INSTANTIATE_TEST_SUITE_P(DirectionsAndInputs,
                         WrittenConformity,
                         ::testing::ValuesIn(AllCases()),
                         [](const auto & info) { return std::get<0>(info.param) + "_" + std::get<1>(info.param); });

TEST(WrittenConformityChecker, SeesTwoTetrahedraThatCrossAndTwoThatDoNot)
{
  // The checker's crossing test on two closed tetrahedra, outward, one shifted by `offset` in x.
  for (const double offset : { 0.5, 3.0 })
  {
    SCOPED_TRACE(offset);
    const std::string file = (Scratch() / ("tetrahedra" + std::to_string(int(offset * 2)) + ".off")).string();
    std::ofstream off(file);
    off << "OFF\n8 8 0\n";
    for (const double x : { 0.0, offset })
    {
      off << x << " 0 0\n" << x + 1 << " 0 0\n" << x << " 1 0\n" << x << " 0 1\n";
    }
    for (const int base : { 0, 4 })
    {
      for (const std::array<int, 3> & t : { std::array<int, 3>{ 0, 2, 1 }, { 0, 1, 3 }, { 0, 3, 2 }, { 1, 2, 3 } })
      {
        off << "3 " << base + t[0] << " " << base + t[1] << " " << base + t[2] << "\n";
      }
    }
    off.close();
    const Checked c = Check(file);
    EXPECT_EQ(c.triangles, 8);
    EXPECT_EQ(c.oriented, 1);
    EXPECT_GT(c.volume, 0);
    EXPECT_EQ(c.selfIntersecting, offset < 1 ? 1 : 0);
  }
}

TEST(WrittenConformityOfStl, TheReportMeasuresTheFloatCoordinatesThatStlStores)
{
  // .stl is float by definition: the report measures the share after that rounding, and it
  // agrees with what an independent reader of the file finds.
  const Input & input = Inputs()[0];
  const std::string image = WriteInput(input, Directions().back());
  const std::string out = (Scratch() / "oblique.stl").string();
  const Result r = RunDciso("surface " + image + " --level 1 --quiet -o " + out + " --report " + out + ".json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto report = nlohmann::json::parse(Slurp(out + ".json"));
  const Checked c = Check(out);
  EXPECT_EQ(c.pointType, "float");
  EXPECT_NE(report["delaunay_measured_on"].get<std::string>().find("float"), std::string::npos);
  EXPECT_DOUBLE_EQ(report["delaunay_facet_share"].get<double>(), c.facets / c.triangles);
  if (c.facets < c.triangles)
  {
    EXPECT_NE(r.err.find(".stl stores float"), std::string::npos) << r.err;
  }
}
} // namespace

TEST(WrittenCrossings, TheReportCountsTheTrianglesThatCrossWhereALoopIsLeftAndTheCheckerAgrees)
{
  // Integer ties (`dciso phantom noise --size 40,40,40 --seed 4 --spacing 0.7,1,1.6 --pixel-type
  // uchar --range 0,5`), its voxels (0..19, 0..19, 0..39), level 2, under (18,6): the refinement
  // leaves a loop after both its attempts (docs/conformity.md). The report counts the pairs of
  // triangles that cross on the written doubles, and CGAL's self-intersection test on the file as
  // read back must agree. Since the untangling no surface of the sweeps crosses itself (this one
  // neither); the count's positive case is tested on built triangles (CrossingTriangles in
  // DcisoDelaunayTests). (About 30 s.)
  using Image = itk::Image<unsigned char, 3>;
  auto ties = itk::NoiseImageSource<Image>::New();
  ties->SetSeed(4);
  ties->SetMinimum(0);
  ties->SetMaximum(5);
  auto whole = dciso::RenderPhantom(ties.GetPointer(), { 40, 40, 40 }, { 0.7, 1.0, 1.6 });
  auto roi = itk::RegionOfInterestImageFilter<Image, Image>::New();
  roi->SetInput(whole);
  roi->SetRegionOfInterest(Image::RegionType({ { 0, 0, 0 } }, { { 20, 20, 40 } }));
  const std::string image = (Scratch() / "loop-ties.nrrd").string();
  itk::WriteImage(roi->GetOutput(), image);
  const std::string mesh = (Scratch() / "loop-ties.vtp").string();
  const std::string report = (Scratch() / "loop-ties.json").string();
  const Result r = RunDciso("surface " + image + " --level 2 --connectivity 18,6 --threads 1 --quiet -o " + mesh +
                            " --report " + report);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto j = nlohmann::json::parse(Slurp(report));
  ASSERT_GT(j["non_conforming_loops"].get<int>(), 0);
  const Checked c = Check(mesh);
  EXPECT_EQ(c.selfIntersecting, j["crossing_triangle_pairs"].get<int>() > 0 ? 1 : 0);
  EXPECT_EQ(r.err.find("pair(s) of its triangles cross each other") != std::string::npos,
            j["crossing_triangle_pairs"].get<int>() > 0)
    << r.err;
  // A surface left in hull mode has triangles that are not facets too, but none that cross: the
  // count is made, and the checker agrees.
  const std::string hull = (Scratch() / "loop-ties-hull.vtp").string();
  const std::string hullReport = (Scratch() / "loop-ties-hull.json").string();
  ASSERT_EQ(RunDciso("surface " + image + " --level 2 --connectivity 18,6 --triangulation hull --quiet -o " + hull +
                     " --report " + hullReport)
              .exitCode,
            0);
  const auto h = nlohmann::json::parse(Slurp(hullReport));
  ASSERT_LT(h["delaunay_facet_share"].get<double>(), 0.95);
  EXPECT_EQ(h["crossing_triangle_pairs"].get<int>(), 0);
  EXPECT_EQ(Check(hull).selfIntersecting, 0);
}

namespace
{
/** VTK's angles come from acos, which loses digits near 0 and 180 degrees (about 1e-8 radians at
 * worst in double); the report's come from atan2. Measured apart: 1.2e-9 degrees at a dihedral
 * angle of 3.6e-4 degrees. */
constexpr double AngleAgreementDegrees = 1e-6;

/** The Steiner points of a surface written as .obj (the grid: origin 0, identity direction,
 * `spacing`), found by their place: a C-vertex lies on a grid edge (two of its index coordinates
 * whole numbers), a Steiner point inside a cube or on a face. Per cube (the floor of the index, a
 * point on a face going to the cube above it). */
std::map<std::array<long long, 3>, int> SteinerPointsPerCube(const std::string & obj,
                                                             const std::array<double, 3> & spacing)
{
  std::map<std::array<long long, 3>, int> cubes;
  std::istringstream lines(Slurp(obj));
  std::string line;
  while (std::getline(lines, line))
  {
    std::istringstream words(line);
    std::string tag;
    std::array<double, 3> p;
    if (!(words >> tag >> p[0] >> p[1] >> p[2]) || tag != "v")
      continue;
    std::array<long long, 3> cube;
    int whole = 0;
    for (int a = 0; a < 3; ++a)
    {
      const double index = p[a] / spacing[a], nearest = std::round(index);
      const bool onPlane = std::abs(index - nearest) <= 1e-9;
      whole += onPlane ? 1 : 0;
      cube[a] = static_cast<long long>(onPlane ? nearest : std::floor(index));
    }
    if (whole < 2)
      ++cubes[cube];
  }
  return cubes;
}
} // namespace

// The report's mesh quality is what someone else's code measures on the written files: the edges
// as read back, and VTK's vtkMeshQuality (Verdict) for the triangles' angles and the tetrahedra's
// dihedral angles and radius ratios. The Steiner points per cube are counted again from the
// written points' places alone. Uniform noise 12^3 on 0.7 x 1 x 1.6 mm voxels, seed 1, under
// (26,6): 185 Steiner points in 117 cubes.
TEST(WrittenMeshQuality, TheReportsShapeMeasuresAreVtksOnTheWrittenFiles)
{
  const std::array<double, 3> spacing{ 0.7, 1, 1.6 };
  const std::string image = (Scratch() / "noise.nrrd").string();
  ASSERT_EQ(RunDciso("phantom noise --size 12,12,12 --seed 1 --spacing 0.7,1,1.6 -o " + image).exitCode, 0);
  const std::string options = " --level 500 --connectivity 26,6 --quiet ";
  const std::string surface = (Scratch() / "surface.obj").string(), volume = (Scratch() / "volume.vtu").string();
  Result r = RunDciso("surface " + image + options + "-o " + surface + " --report " + surface + ".json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  r = RunDciso("volume " + image + options + "-o " + volume + " --report " + volume + ".json");
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto s = nlohmann::json::parse(Slurp(surface + ".json"));
  const auto v = nlohmann::json::parse(Slurp(volume + ".json"));

  const Checked written = Check(surface);
  const auto & q = s["surface_quality"];
  EXPECT_EQ(q["elements"].get<double>(), written.triangles);
  EXPECT_DOUBLE_EQ(q["shortest_edge_mm"].get<double>(), written.shortestEdge);
  EXPECT_DOUBLE_EQ(q["longest_edge_mm"].get<double>(), written.longestEdge);
  EXPECT_NEAR(q["smallest_angle_deg"].get<double>(), written.minAngle, AngleAgreementDegrees);
  EXPECT_NEAR(q["largest_angle_deg"].get<double>(), written.maxAngle, AngleAgreementDegrees);
  EXPECT_EQ(v["surface_quality"], q); // the same surface, measured by the volume command too

  const Checked tetrahedra = Check(volume);
  const auto & t = v["tetrahedra_quality"];
  ASSERT_GT(tetrahedra.tetrahedra, 0);
  EXPECT_EQ(t["elements"].get<double>(), tetrahedra.tetrahedra);
  EXPECT_EQ(v["tetrahedra"].get<double>(), tetrahedra.tetrahedra);
  EXPECT_NEAR(t["smallest_angle_deg"].get<double>(), tetrahedra.minDihedral, AngleAgreementDegrees);
  EXPECT_NEAR(t["largest_radius_ratio"].get<double>() / tetrahedra.maxRadiusRatio, 1.0, 1e-9);
  EXPECT_DOUBLE_EQ(t["shortest_edge_mm"].get<double>(), tetrahedra.shortestEdge);
  EXPECT_DOUBLE_EQ(t["longest_edge_mm"].get<double>(), tetrahedra.longestEdge);
  // The histogram counts every element once.
  double counted = 0;
  for (const auto & n : t["smallest_angle_histogram"]["counts"])
    counted += n.get<double>();
  EXPECT_EQ(counted, tetrahedra.tetrahedra);

  const auto cubes = SteinerPointsPerCube(surface, spacing);
  int points = 0, most = 0;
  std::array<long long, 3> cubeWithMost{};
  for (const auto & [cube, n] : cubes)
  {
    points += n;
    if (n > most)
    {
      most = n;
      cubeWithMost = cube;
    }
  }
  ASSERT_GT(points, 0);
  EXPECT_EQ(points, s["steiner_points"].get<int>());
  const auto & perCube = s["steiner_points_per_cube"];
  EXPECT_EQ(perCube["cubes"].get<std::size_t>(), cubes.size());
  EXPECT_EQ(perCube["most_in_one_cube"].get<int>(), most);
  using Cube = std::array<long long, 3>;
  EXPECT_EQ(perCube["cube_with_most"].get<Cube>(), cubeWithMost);
}
