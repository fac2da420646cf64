// Runs the dciso executable as a user would, and checks exit codes, messages and outputs.
#include "dcisoImageIO.h"
#include "dcisoProcessTestSupport.h"

#include <itkImageFileWriter.h>
#include <itkVectorImage.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/wait.h>

namespace fs = std::filesystem;

namespace
{
using dciso::test::Result;
using dciso::test::Scratch;
using dciso::test::Slurp;

Result RunDciso(const std::string & arguments)
{
  return dciso::test::Run(DCISO_EXECUTABLE, arguments);
}

/** A bad input: non-zero exit, a message holding `fragment`, no crash, and `output` not written. */
void ExpectRefused(const std::string & arguments,
                   int exitCode,
                   const std::string & fragment,
                   const fs::path & output = {})
{
  const Result r = RunDciso(arguments);
  SCOPED_TRACE(arguments);
  EXPECT_EQ(r.exitCode, exitCode) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << "stderr was: " << r.err;
  if (!output.empty())
  {
    EXPECT_FALSE(fs::exists(output));
  }
  for (const auto & entry : fs::directory_iterator(Scratch()))
  {
    EXPECT_EQ(entry.path().filename().string().find(".dciso-partial"), std::string::npos) << "leftover temp file";
  }
}

std::string P(const std::string & name)
{
  return (Scratch() / name).string();
}
} // namespace

TEST(CommandLine, PhantomWritesTheImageAndItsAnalyticSidecar)
{
  const Result r =
    RunDciso("phantom ellipsoid --size 64,64,40 --spacing 0.5,0.5,1.5 --semi-axes 12,8,5 -o " + P("e.nrrd"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  ASSERT_TRUE(fs::exists(P("e.nrrd")));
  const auto facts = nlohmann::json::parse(Slurp(P("e.json")));
  EXPECT_NEAR(facts["volume"].get<double>(), 4.0 / 3.0 * M_PI * 12 * 8 * 5, 1e-9);
  EXPECT_EQ(facts["size"][2], 40);
  EXPECT_DOUBLE_EQ(facts["spacing"][2].get<double>(), 1.5);
  const Result info = RunDciso("info " + P("e.nrrd"));
  EXPECT_EQ(info.exitCode, 0) << info.err;
  EXPECT_NE(info.out.find("64 x 64 x 40 voxels"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("0.5 x 0.5 x 1.5 mm"), std::string::npos) << info.out;
  EXPECT_NE(info.out.find("(rotation)"), std::string::npos) << info.out;
  for (const char * shape : { "sphere", "torus", "double-torus", "bone", "noise" })
  {
    const Result s =
      RunDciso(std::string("phantom ") + shape + " --size 24,24,24 --quiet -o " + P(std::string(shape) + ".nii.gz"));
    EXPECT_EQ(s.exitCode, 0) << shape << ": " << s.err;
    EXPECT_TRUE(fs::exists(P(std::string(shape) + ".json"))) << shape;
  }
}

TEST(CommandLine, SurfaceWritesAMeshAndAReport)
{
  ASSERT_EQ(RunDciso("phantom torus --size 48,48,20 --radii 12,5 -o " + P("t.nrrd")).exitCode, 0);
  const Result r = RunDciso("surface " + P("t.nrrd") + " --level 100 --connectivity 18,6 -o " + P("t.vtp") +
                            " --report " + P("t-report.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto report = nlohmann::json::parse(Slurp(P("t-report.json")));
  EXPECT_EQ(report["euler_characteristic"], 0);
  EXPECT_EQ(report["euler_characteristic_digital"], 0);
  EXPECT_TRUE(report["closed_oriented_manifold"].get<bool>());
  const double volume = 2 * M_PI * M_PI * 12 * 25;
  EXPECT_NEAR(report["enclosed_volume_mm3"].get<double>() / volume, 1.0, 0.03);
  EXPECT_GT(fs::file_size(P("t.vtp")), 1000u);
  // The default is the conforming mode: every triangle a Delaunay facet on this torus.
  EXPECT_EQ(report["triangulation"], "conforming");
  EXPECT_EQ(report["delaunay_facets"], report["triangles"]);
  EXPECT_DOUBLE_EQ(report["delaunay_facet_share"].get<double>(), 1.0);
  EXPECT_EQ(report["non_conforming_loops"], 0);
  EXPECT_EQ(report["crossing_triangle_pairs"], 0); // facets of one triangulation never cross
  EXPECT_EQ(report["merged_patches"], 0);          // the last resort is for thin noise tubes, not a torus
  EXPECT_EQ(report["subdivided_patches"], 0);
  // More work units than cores: the same surface, and nothing on stderr (TBB warns when asked for
  // more threads than it may run).
  const Result many = RunDciso("surface " + P("t.nrrd") + " --level 100 --connectivity 18,6 --threads 64 --quiet -o " +
                               P("t64.vtp") + " --report " + P("t64-report.json"));
  ASSERT_EQ(many.exitCode, 0) << many.err;
  EXPECT_EQ(many.err, "");
  const auto report64 = nlohmann::json::parse(Slurp(P("t64-report.json")));
  EXPECT_EQ(report64["triangles"], report["triangles"]);
  EXPECT_EQ(report64["delaunay_facets"], report["triangles"]);
  // Hull mode reports its (lower) conformity, measured on a fresh triangulation.
  ASSERT_EQ(RunDciso("phantom ellipsoid --size 24,24,24 --semi-axes 10,7,5 -o " + P("e.nrrd")).exitCode, 0);
  ASSERT_EQ(RunDciso("surface " + P("e.nrrd") + " --level 100 --triangulation hull -o " + P("e.vtp") + " --report " +
                     P("e-report.json"))
              .exitCode,
            0);
  const auto hull = nlohmann::json::parse(Slurp(P("e-report.json")));
  EXPECT_LT(hull["delaunay_facet_share"].get<double>(), 0.9);
  EXPECT_EQ(hull.count("steiner_points"), 0u);

  ASSERT_EQ(RunDciso("phantom ellipsoid --size 30,30,30 --rendering binary -o " + P("lab.nrrd")).exitCode, 0);
  const Result l = RunDciso("surface " + P("lab.nrrd") + " --label 1 -o " + P("lab.stl") + " --quiet");
  EXPECT_EQ(l.exitCode, 0) << l.err;
  EXPECT_TRUE(fs::exists(P("lab.stl")));
}

TEST(CommandLine, ConformsWhereAMergeReachesAWholeComponentOfTheSurface)
{
  // Integer values 0..4 (level 2, exact ties) on voxels of 0.7 x 1 x 1.6 mm, under (18,6): a merge
  // grew to a closed component of the surface, with no boundary, and the CLI crashed there. Such
  // a component is now left to the subdivision.
  ASSERT_EQ(RunDciso("phantom noise --size 24,24,24 --seed 4 --spacing 0.7,1,1.6 --pixel-type uchar --range 0,5 -o " +
                     P("q.nrrd"))
              .exitCode,
            0);
  const Result r = RunDciso("surface " + P("q.nrrd") + " --level 2 --connectivity 18,6 --quiet -o " + P("q.vtp") +
                            " --report " + P("q-report.json"));
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const auto report = nlohmann::json::parse(Slurp(P("q-report.json")));
  EXPECT_TRUE(report["closed_oriented_manifold"].get<bool>());
  EXPECT_EQ(report["euler_characteristic"], report["euler_characteristic_digital"]);
  EXPECT_EQ(report["delaunay_facets"], report["triangles"]);
  EXPECT_EQ(report["non_conforming_loops"], 0);
  EXPECT_GT(report["subdivided_patches"].get<int>(), 0);
}

TEST(CommandLine, UsageErrorsExitTwoAndNameTheArgument)
{
  ExpectRefused("frobnicate", 2, "unknown command 'frobnicate'");
  ExpectRefused(
    "surface x.nrrd --level 1 --level 2 -o " + P("u.vtp"), 2, "option '--level' is given twice", P("u.vtp"));
  ExpectRefused("phantom ellipsoid --size 64,64 -o " + P("u.nrrd"), 2, "'--size' expects 3", P("u.nrrd"));
  ExpectRefused("phantom ellipsoid --sise 4,4,4 -o " + P("u.nrrd"), 2, "unknown option '--sise'", P("u.nrrd"));
  ExpectRefused("phantom cube -o " + P("u.nrrd"), 2, "unknown phantom 'cube'", P("u.nrrd"));
  ExpectRefused("phantom ellipsoid --pixel-type int -o " + P("u.nrrd"), 2, "invalid pixel type 'int'", P("u.nrrd"));
  ExpectRefused(
    "surface x.nrrd --level 1 --connectivity 6,6 -o " + P("u.vtp"), 2, "invalid connectedness pair '6,6'", P("u.vtp"));
  ExpectRefused("surface x.nrrd --level abc -o " + P("u.vtp"), 2, "'--level' expects a number", P("u.vtp"));
  ExpectRefused("surface x.nrrd --level 1 -o " + P("u.xyz"), 2, "use .vtp", P("u.xyz"));
  ExpectRefused("surface x.nrrd -o " + P("u.vtp"), 2, "exactly one of --level C or --label N", P("u.vtp"));
  EXPECT_EQ(RunDciso("surface --help").exitCode, 0);
  EXPECT_EQ(RunDciso("phantom --help").exitCode, 0);
}

TEST(CommandLine, BadInputIsRefusedClearlyWithoutPartialFiles)
{
  const std::string out = P("bad.vtp");
  ExpectRefused("surface " + P("missing.nrrd") + " --level 1 -o " + out, 1, "no such file", out);
  std::ofstream(P("garbage.nrrd")) << "NRRD0004\nnot really\n";
  ExpectRefused("surface " + P("garbage.nrrd") + " --level 1 -o " + out, 1, "cannot read image", out);

  // 2D, 4D and vector images.
  {
    auto flat = itk::Image<float, 2>::New();
    flat->SetRegions(itk::Image<float, 2>::SizeType{ { 5, 5 } });
    flat->Allocate(true);
    auto w = itk::ImageFileWriter<itk::Image<float, 2>>::New();
    w->SetInput(flat);
    w->SetFileName(P("flat.nrrd"));
    w->Update();
    auto movie = itk::Image<float, 4>::New();
    movie->SetRegions(itk::Image<float, 4>::SizeType{ { 3, 3, 3, 3 } });
    movie->Allocate(true);
    auto w4 = itk::ImageFileWriter<itk::Image<float, 4>>::New();
    w4->SetInput(movie);
    w4->SetFileName(P("movie.nrrd"));
    w4->Update();
    auto vectors = itk::VectorImage<float, 3>::New();
    vectors->SetRegions(itk::VectorImage<float, 3>::SizeType{ { 3, 3, 3 } });
    vectors->SetNumberOfComponentsPerPixel(3);
    vectors->Allocate(true);
    auto wv = itk::ImageFileWriter<itk::VectorImage<float, 3>>::New();
    wv->SetInput(vectors);
    wv->SetFileName(P("vectors.nrrd"));
    wv->Update();
  }
  ExpectRefused("surface " + P("flat.nrrd") + " --level 1 -o " + out, 1, "2D image", out);
  ExpectRefused("surface " + P("movie.nrrd") + " --level 1 -o " + out, 1, "4D image", out);
  ExpectRefused("surface " + P("vectors.nrrd") + " --level 1 -o " + out, 1, "3 components per voxel", out);
  ExpectRefused("info " + P("vectors.nrrd"), 1, "3 components per voxel");

  // NaN voxels.
  {
    auto image = itk::Image<float, 3>::New();
    image->SetRegions(itk::Image<float, 3>::SizeType{ { 4, 4, 4 } });
    image->Allocate(true);
    image->GetBufferPointer()[5] = std::numeric_limits<float>::quiet_NaN();
    dciso::WriteScalarImage<float>(image, P("nan.nrrd"));
  }
  ExpectRefused("surface " + P("nan.nrrd") + " --level 0 -o " + out, 1, "NaN voxels", out);

  // Level outside the data range, and an empty result.
  ASSERT_EQ(RunDciso("phantom sphere --size 16,16,16 -o " + P("s.nrrd")).exitCode, 0);
  ExpectRefused("surface " + P("s.nrrd") + " --level 1e6 -o " + out, 1, "outside the data range", out);
  ExpectRefused("surface " + P("s.nrrd") + " --level -1e6 -o " + out, 1, "outside the data range", out);
  ExpectRefused("surface " + P("s.nrrd") + " --label 3 -o " + out, 1, "the surface is empty", out);
  ASSERT_EQ(RunDciso("phantom sphere --size 16,16,16 --rendering binary -o " + P("b.nrrd")).exitCode, 0);
  ExpectRefused("surface " + P("b.nrrd") + " --label 0.5 -o " + out, 1, "the surface is empty", out);

  // A non-orthogonal direction matrix.
  std::ofstream(P("sheared.mha")) << "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nTransformMatrix = 1 0 0 0.5 1 0 "
                                     "0 0 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"
                                  << std::string(8, '\1');
  ExpectRefused("surface " + P("sheared.mha") + " --level 1 -o " + out, 1, "not orthogonal", out);
  ExpectRefused("phantom sphere --size 8,8,8 --direction 1,0.5,0,0,1,0,0,0,1 -o " + P("sh.nrrd"),
                1,
                "not orthogonal",
                P("sh.nrrd"));

  // Sizes that would not fit in memory.
  ExpectRefused(
    "phantom ellipsoid --size 100000,100000,100000 -o " + P("huge.nrrd"), 1, "GiB of memory", P("huge.nrrd"));
  std::ofstream(P("huge.mha")) << "ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\n"
                                  "ElementType = MET_FLOAT\nElementDataFile = huge.raw\n";
  ExpectRefused("surface " + P("huge.mha") + " --level 1 -o " + out, 1, "GiB of memory", out);

  // An output folder that does not exist: refused, nothing written.
  ExpectRefused("surface " + P("s.nrrd") + " --level 100 -o " + P("no-such-dir/s.vtp"), 1, "does not exist");

  // Announced commands say they are not there yet.
  // The stages after the surface need every triangle a Delaunay facet, one pruning, their formats.
  ExpectRefused("volume " + P("s.nrrd") + " --level 100 --triangulation hull -o " + P("v.vtu"),
                2,
                "needs the conforming triangulation",
                P("v.vtu"));
  ExpectRefused("volume " + P("s.nrrd") + " --level 100 -o " + P("v.stl"), 2, "use .vtu", P("v.stl"));
  ExpectRefused("skeleton " + P("s.nrrd") + " --level 100 --no-prune --prune-angle 30 -o " + P("k.vtp"),
                2,
                "at most one of",
                P("k.vtp"));
  ExpectRefused(
    "skeleton " + P("s.nrrd") + " --level 100 --prune-angle 200 -o " + P("k.vtp"), 2, "between 0 and 180", P("k.vtp"));
  ExpectRefused("thickness " + P("s.nrrd") + " --level 100", 2, "needs an output image");
  ExpectRefused("run " + P("s.nrrd") + " --level 100 -o " + P("s.nrrd"), 2, "is a file");
  ExpectRefused("skeleton " + P("missing.nrrd") + " --level 100 -o " + P("k.vtp"), 1, "missing.nrrd", P("k.vtp"));
  // A bad pruning option is a usage error before any image is read.
  ExpectRefused("run " + P("missing.nrrd") + " --level 100 --prune-angle 200 -o " + P("out"), 2, "between 0 and 180");
  ExpectRefused("thickness " + P("missing.nrrd") + " --level 100 --prune-lambda -1 -o " + P("t.nrrd"),
                2,
                "--prune-lambda",
                P("t.nrrd"));
  ExpectRefused("surface " + P("s.nrrd") + " --level 100 --triangulation delaunay -o " + out,
                2,
                "invalid triangulation mode 'delaunay'",
                out);
}

TEST(CommandLine, VolumeSkeletonThicknessAndRunWriteTheirFilesAndReports)
{
  // A torus (genus 1): the tetrahedra fill the enclosed volume, the skeleton keeps the solid's
  // Euler characteristic (0) through pruning, and the thickness is the tube's diameter.
  ASSERT_EQ(RunDciso("phantom torus --size 48,48,20 --radii 12,5 --quiet -o " + P("t.nrrd")).exitCode, 0);
  const std::string common = P("t.nrrd") + " --level 100 --connectivity 18,6 --quiet";
  const Result v = RunDciso("volume " + common + " -o " + P("t.vtu") + " --report " + P("v.json"));
  ASSERT_EQ(v.exitCode, 0) << v.err;
  const auto volume = nlohmann::json::parse(Slurp(P("v.json")));
  EXPECT_LT(volume["volume_relative_difference"].get<double>(), 1e-9);
  EXPECT_GT(volume["tetrahedra"].get<int>(), 1000);
  EXPECT_GT(fs::file_size(P("t.vtu")), 1000u);
  const Result k = RunDciso("skeleton " + common + " -o " + P("k.vtp") + " --report " + P("k.json"));
  ASSERT_EQ(k.exitCode, 0) << k.err;
  const auto skeleton = nlohmann::json::parse(Slurp(P("k.json")));
  EXPECT_EQ(skeleton["object_euler_characteristic"], 0);
  EXPECT_EQ(skeleton["skeleton"]["euler_characteristic"], 0);
  EXPECT_EQ(skeleton["pruned_skeleton"]["euler_characteristic"], 0);
  EXPECT_LT(skeleton["pruned_skeleton"]["polygons"].get<int>(), skeleton["skeleton"]["polygons"].get<int>());
  const Result none = RunDciso("skeleton " + common + " --no-prune -o " + P("k0.vtp") + " --report " + P("k0.json"));
  ASSERT_EQ(none.exitCode, 0) << none.err;
  EXPECT_EQ(nlohmann::json::parse(Slurp(P("k0.json")))["pruned_skeleton"]["polygons"],
            skeleton["skeleton"]["polygons"]);
  const Result t = RunDciso("thickness " + common + " -o " + P("th.nrrd") + " --surface-out " + P("th.vtp") +
                            " --report " + P("th.json"));
  ASSERT_EQ(t.exitCode, 0) << t.err;
  const auto thickness = nlohmann::json::parse(Slurp(P("th.json")));
  EXPECT_NEAR(thickness["thickness_mm"]["mean"].get<double>(), 10.0, 1.0); // the tube: 2 r = 10 mm
  EXPECT_GT(thickness["reconstruction"]["agreement"].get<double>(), 0.95);
  EXPECT_TRUE(fs::exists(P("th.vtp")));
  const auto info = RunDciso("info " + P("th.nrrd"));
  EXPECT_NE(info.out.find("48 x 48 x 20 voxels"), std::string::npos) << info.out;
  const Result all = RunDciso("run " + common + " -o " + P("out") + " --report " + P("run-report.json"));
  ASSERT_EQ(all.exitCode, 0) << all.err;
  EXPECT_EQ(Slurp(P("run-report.json")), Slurp(Scratch() / "out" / "report.json")); // --report: a copy
  for (const char * file : { "surface.vtp", "volume.vtu", "skeleton.vtp", "thickness.nrrd", "report.json" })
  {
    EXPECT_TRUE(fs::exists(Scratch() / "out" / file)) << file;
  }
  // `run` writes its surface from flat arrays, once ITK's cells are released: the same file as
  // `dciso surface`, which writes them.
  const Result s = RunDciso("surface " + common + " -o " + P("t-surface.vtp"));
  ASSERT_EQ(s.exitCode, 0) << s.err;
  EXPECT_EQ(Slurp(Scratch() / "out" / "surface.vtp"), Slurp(P("t-surface.vtp")));
  const auto report = nlohmann::json::parse(Slurp(Scratch() / "out" / "report.json"));
  EXPECT_EQ(report["pruned_skeleton"], skeleton["pruned_skeleton"]);
  EXPECT_EQ(report["tetrahedra"], volume["tetrahedra"]);
}
