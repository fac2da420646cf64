// The bad inputs that a tester found crashing or misleading `dciso`, one test per row of the table
// in issue 16, run as a user would run them. Each ends in exit 1 with a message that names the
// problem, or in a correct result; none crashes, and none leaves an output behind.
#include "dcisoImageIO.h"
#include "dcisoProcessTestSupport.h"

#include <itkImageFileWriter.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

namespace fs = std::filesystem;

namespace
{
using dciso::test::Result;
using dciso::test::Scratch;
using dciso::test::Slurp;
using FloatImage = itk::Image<float, 3>;

Result RunDciso(const std::string & arguments)
{
  return dciso::test::Run(DCISO_EXECUTABLE, arguments);
}

std::string P(const std::string & name)
{
  return (Scratch() / name).string();
}

/** Exit code 1, `fragment` on stderr, and no output file. */
void ExpectRefused(const std::string & arguments, const std::string & fragment, const std::string & output = "")
{
  const Result r = RunDciso(arguments);
  SCOPED_TRACE(arguments);
  EXPECT_EQ(r.exitCode, 1) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << "stderr was: " << r.err;
  if (!output.empty())
  {
    EXPECT_FALSE(fs::exists(output));
  }
}

/** A float ball of radius 6 on 16^3 voxels (0 outside, 200 inside, grey in between). */
FloatImage::Pointer Ball()
{
  EXPECT_EQ(RunDciso("phantom sphere --size 16,16,16 --radius 6 -o " + P("ball.nrrd")).exitCode, 0);
  return dciso::ReadScalarImage<float>(P("ball.nrrd"));
}

/** Written by ITK without compression (the checks of data length apply to raw data). */
template<typename TImage>
void WriteRaw(const TImage * image, const std::string & path)
{
  auto writer = itk::ImageFileWriter<TImage>::New();
  writer->SetInput(image);
  writer->SetFileName(path);
  writer->SetUseCompression(false);
  writer->Update();
}

/** Overwrites `bytes` bytes of a file at `offset`. */
void Patch(const std::string & path, std::size_t offset, const void * bytes, std::size_t count)
{
  std::fstream f(path, std::ios::in | std::ios::out | std::ios::binary);
  f.seekp(std::streamoff(offset));
  f.write(static_cast<const char *>(bytes), std::streamsize(count));
}
} // namespace

TEST(BadInput, AnInfiniteVoxelIsRefusedWithItsCount)
{
  auto ball = Ball();
  ball->GetBufferPointer()[8 + 16 * (8 + 16 * 2)] = -std::numeric_limits<float>::infinity(); // by the surface
  ball->GetBufferPointer()[8 + 16 * (8 + 16 * 8)] = std::numeric_limits<float>::infinity();  // inside
  WriteRaw(ball.GetPointer(), P("inf.nrrd"));
  ExpectRefused("surface " + P("inf.nrrd") + " --level 100 -o " + P("inf.vtp"), "has 2 infinite voxels", P("inf.vtp"));
  ExpectRefused("surface " + P("inf.nrrd") + " --level 100 --triangulation hull -o " + P("inf.vtp"),
                "has 2 infinite voxels",
                P("inf.vtp"));
}

TEST(BadInput, ATruncatedFileSaysWhereItsDataEnd)
{
  const auto ball = Ball();
  for (const std::string name : { "cut.nii", "cut.mha", "cut.nrrd" })
  {
    WriteRaw(ball.GetPointer(), P(name));
    const auto size = fs::file_size(P(name));
    fs::resize_file(P(name), size - 8000); // 16^3 floats are 16,384 bytes
    ExpectRefused("surface " + P(name) + " --level 100 -o " + P("cut.vtp"), "data ends after 8384 of 16384 bytes");
    ExpectRefused("info " + P(name), "data ends after 8384 of 16384 bytes");
  }
  // Compressed: a .nii.gz stream and a compressed MetaImage, cut in half (ITK 5.2 read both
  // without an error).
  ASSERT_EQ(RunDciso("phantom sphere --size 32,32,32 -o " + P("gz.nii.gz")).exitCode, 0);
  ASSERT_EQ(RunDciso("phantom sphere --size 32,32,32 -o " + P("z.mha")).exitCode, 0);
  for (const std::string name : { "gz.nii.gz", "z.mha" })
  {
    fs::resize_file(P(name), fs::file_size(P(name)) / 2);
  }
  ExpectRefused("info " + P("gz.nii.gz"), "of 131072 bytes");
  ExpectRefused("surface " + P("z.mha") + " --level 100 -o " + P("cut.vtp"), "its compressed data end after");
  // A MetaImage header with its data in a separate file, cut short too.
  WriteRaw(ball.GetPointer(), P("cut.mhd"));
  fs::resize_file(P("cut.raw"), 100);
  ExpectRefused("info " + P("cut.mhd"), "data ends after 100 of 16384 bytes");
}

TEST(BadInput, AVeryLongNrrdHeaderLineIsRefusedBeforeItkReadsIt)
{
  // ITK 5.2 aborts ("buffer overflow detected") on a long field line it cannot parse.
  auto nrrd = [](const std::string & line)
  {
    std::ofstream(P("long.nrrd")) << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n"
                                  << line << "\n\n"
                                  << std::string(8, '\1');
  };
  nrrd("frob: " + std::string(3000, 'x'));
  ExpectRefused("info " + P("long.nrrd"), "header line 6 has 3006 characters");
  ExpectRefused("surface " + P("long.nrrd") + " --level 1 -o " + P("long.vtp"), "header line 6", P("long.vtp"));
  nrrd("space directions: " + std::string(2500, '('));
  ExpectRefused("info " + P("long.nrrd"), "header line 6 has 2518 characters");
  // A long key/value pair or comment is data that NrrdIO keeps as it is: read.
  nrrd("note:=" + std::string(3000, 'x'));
  EXPECT_EQ(RunDciso("info " + P("long.nrrd")).exitCode, 0);
  nrrd("# " + std::string(3000, 'x'));
  EXPECT_EQ(RunDciso("info " + P("long.nrrd")).exitCode, 0);
}

TEST(BadInput, ANiftiWithANonFiniteTransformOrAZeroSpacingIsRefused)
{
  const auto ball = Ball();
  const float nan = std::numeric_limits<float>::quiet_NaN(), zero = 0.0f;
  const std::int16_t code = 1;
  WriteRaw(ball.GetPointer(), P("sform.nii"));
  Patch(P("sform.nii"), 254, &code, 2); // sform_code
  Patch(P("sform.nii"), 284, &nan, 4);  // srow_x[1]
  ExpectRefused("info " + P("sform.nii"), "its sform (srow_x, srow_y, srow_z) holds a non-finite value");
  ExpectRefused("surface " + P("sform.nii") + " --level 100 -o " + P("n.vtp"), "sform", P("n.vtp"));
  WriteRaw(ball.GetPointer(), P("qform.nii"));
  Patch(P("qform.nii"), 252, &code, 2); // qform_code
  Patch(P("qform.nii"), 260, &nan, 4);  // quatern_c
  ExpectRefused("info " + P("qform.nii"), "its qform");
  WriteRaw(ball.GetPointer(), P("pixdim.nii"));
  Patch(P("pixdim.nii"), 84, &zero, 4); // pixdim[2]
  ExpectRefused("info " + P("pixdim.nii"), "its pixdim[2] (the spacing of axis 1) is 0");
}

TEST(BadInput, ANanSpacingInANrrdIsRefusedNamingTheAxis)
{
  std::ofstream(P("nan.nrrd")) << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nspacings: 1 nan 1\n"
                                  "encoding: raw\n\n"
                               << std::string(8, '\1');
  ExpectRefused("info " + P("nan.nrrd"), "its spacing on axis 1 is 'nan'");
  std::ofstream(P("dir.nrrd")) << "NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nspace: left-posterior-superior\n"
                                  "space directions: (1,0,0) (0,nan,0) (0,0,1)\nencoding: raw\n\n"
                               << std::string(8, '\1');
  ExpectRefused("info " + P("dir.nrrd"), "its space direction of axis 1 holds 'nan'");
}

TEST(BadInput, AReadErrorSaysWhy)
{
  std::ofstream(P("type.nrrd")) << "NRRD0004\ntype: frobnicate\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n"
                                << std::string(8, '\1');
  const Result r = RunDciso("info " + P("type.nrrd"));
  EXPECT_EQ(r.exitCode, 1);
  // ITK's first line is "Error reading FILE:"; the reason follows it.
  const auto at = r.err.find("type.nrrd':");
  ASSERT_NE(at, std::string::npos) << r.err;
  EXPECT_GT(r.err.size() - at, 60u) << "no reason given: " << r.err;
  EXPECT_NE(r.err.find("frobnicate"), std::string::npos) << r.err;
}

TEST(BadInput, ValuesNearTheEndsOfTheDoubleRangeGiveTheSameSurface)
{
  // The same binary ball at +-3.4e38 and at +-1.7e308: the interpolation must not overflow.
  const auto ball = Ball();
  using DoubleImage = itk::Image<double, 3>;
  double area[2];
  const double magnitude[2] = { 3.4e38, 1.7e308 };
  for (int k = 0; k < 2; ++k)
  {
    auto image = DoubleImage::New();
    image->SetRegions(ball->GetLargestPossibleRegion());
    image->Allocate();
    for (std::size_t i = 0; i < ball->GetLargestPossibleRegion().GetNumberOfPixels(); ++i)
    {
      image->GetBufferPointer()[i] = (ball->GetBufferPointer()[i] >= 100 ? 1 : -1) * magnitude[k];
    }
    const std::string name = "huge" + std::to_string(k);
    WriteRaw(image.GetPointer(), P(name + ".nrrd"));
    const Result r = RunDciso("surface " + P(name + ".nrrd") + " --level 0 --quiet -o " + P(name + ".vtp") +
                              " --report " + P(name + ".json"));
    ASSERT_EQ(r.exitCode, 0) << r.err;
    area[k] = nlohmann::json::parse(Slurp(P(name + ".json")))["area_mm2"].get<double>();
  }
  EXPECT_NEAR(area[1], area[0], 1e-9 * area[0]);
}
