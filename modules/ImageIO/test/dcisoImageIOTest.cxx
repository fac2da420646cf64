#include "dcisoImageIO.h"
#include "dcisoResourceChecks.h"

#include <itkGDCMImageIO.h>
#include <itkImageFileWriter.h>
#include <itkImageSeriesWriter.h>
#include <itkMetaDataObject.h>
#include <itkVectorImage.h>

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace fs = std::filesystem;

namespace
{
struct SizeOfPixel
{
  template<typename T>
  int operator()() const
  {
    return static_cast<int>(sizeof(T));
  }
};

fs::path Scratch(const std::string & name)
{
  const fs::path dir = fs::temp_directory_path() / "dciso-imageio-test" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

itk::Image<short, 3>::Pointer Ramp(unsigned nx, unsigned ny, unsigned nz)
{
  auto image = itk::Image<short, 3>::New();
  itk::Image<short, 3>::SizeType s{ { nx, ny, nz } };
  image->SetRegions(s);
  image->Allocate();
  for (std::size_t i = 0; i < image->GetBufferedRegion().GetNumberOfPixels(); ++i)
  {
    image->GetBufferPointer()[i] = static_cast<short>(i % 1000) - 100;
  }
  itk::Image<short, 3>::SpacingType spacing;
  spacing[0] = 0.5;
  spacing[1] = 0.7;
  spacing[2] = 2.0;
  image->SetSpacing(spacing);
  itk::Image<short, 3>::PointType origin;
  origin[0] = -10;
  origin[1] = 3;
  origin[2] = 7;
  image->SetOrigin(origin);
  return image;
}

template<typename TImage>
void WriteWithItk(const TImage * image, const fs::path & path)
{
  auto writer = itk::ImageFileWriter<TImage>::New();
  writer->SetInput(image);
  writer->SetFileName(path.string());
  writer->Update();
}

void ExpectReadError(const fs::path & path, const std::string & fragment)
{
  try
  {
    dciso::ReadImageInformation(path.string());
    FAIL() << "expected an error for " << path;
  }
  catch (const std::runtime_error & e)
  {
    EXPECT_NE(std::string(e.what()).find(fragment), std::string::npos) << e.what();
  }
}
} // namespace

TEST(ImageIO, RoundTripsEveryFormatWithItsGeometry)
{
  const fs::path dir = Scratch("formats");
  auto image = Ramp(9, 8, 7);
  for (const char * name : { "a.nrrd", "a.nii.gz", "a.nii", "a.mha", "a.mhd" })
  {
    const fs::path path = dir / name;
    dciso::WriteScalarImage<short>(image, path.string());
    const auto info = dciso::ReadImageInformation(path.string());
    EXPECT_EQ(info.dimension, 3u);
    EXPECT_EQ(info.pixelType, dciso::ScalarPixelType::Int16) << name;
    EXPECT_EQ(info.size, (std::array<std::uint64_t, 3>{ 9, 8, 7 }));
    EXPECT_NEAR(info.spacing[2], 2.0, 1e-6) << name;
    EXPECT_NEAR(info.origin[0], -10.0, 1e-5) << name;
    const auto back = dciso::ReadScalarImage<float>(path.string());
    EXPECT_EQ(back->GetBufferPointer()[123], static_cast<float>(image->GetBufferPointer()[123])) << name;
    const auto stats = dciso::ComputeValueStatistics<float>(back);
    EXPECT_EQ(stats.minimum, -100.0);
    EXPECT_EQ(stats.maximum, 403.0); // 504 voxels: i % 1000 - 100 peaks at i = 503
  }
  EXPECT_TRUE(fs::exists(dir / "a.raw") || fs::exists(dir / "a.zraw")) << "the .mhd data file is moved too";
  for (const auto & entry : fs::directory_iterator(dir))
  {
    EXPECT_EQ(entry.path().filename().string().find(".dciso-partial"), std::string::npos);
  }
}

TEST(ImageIO, ReadsADicomSeriesFromAFolder)
{
  const fs::path dir = Scratch("dicom");
  auto image = Ramp(16, 12, 5);
  using Writer = itk::ImageSeriesWriter<itk::Image<short, 3>, itk::Image<short, 2>>;
  auto writer = Writer::New();
  auto io = itk::GDCMImageIO::New();
  Writer::DictionaryArrayType dictionaries;
  std::vector<itk::MetaDataDictionary> storage(5);
  std::vector<std::string> names;
  for (unsigned z = 0; z < 5; ++z)
  {
    std::ostringstream position;
    position << -10 << "\\" << 3 << "\\" << 7 + 2.0 * z;
    itk::EncapsulateMetaData<std::string>(storage[z], "0020|0032", position.str());
    itk::EncapsulateMetaData<std::string>(storage[z], "0020|0013", std::to_string(z + 1));
    itk::EncapsulateMetaData<std::string>(storage[z], "0028|0030", "0.7\\0.5");
    itk::EncapsulateMetaData<std::string>(storage[z], "0018|0050", "2.0");
    itk::EncapsulateMetaData<std::string>(storage[z], "0020|0037", "1\\0\\0\\0\\1\\0");
    itk::EncapsulateMetaData<std::string>(storage[z], "0020|000e", "1.2.826.0.1.3680043.2.1125.1");
    itk::EncapsulateMetaData<std::string>(storage[z], "0008|0060", "CT");
    dictionaries.push_back(&storage[z]);
    names.push_back((dir / ("slice" + std::to_string(z) + ".dcm")).string());
  }
  writer->SetInput(image);
  writer->SetImageIO(io);
  writer->SetFileNames(names);
  writer->SetMetaDataDictionaryArray(&dictionaries);
  io->KeepOriginalUIDOn();
  writer->Update();

  const auto info = dciso::ReadImageInformation(dir.string());
  EXPECT_EQ(info.size, (std::array<std::uint64_t, 3>{ 16, 12, 5 }));
  EXPECT_NE(info.format.find("DICOM"), std::string::npos);
  EXPECT_NEAR(info.spacing[2], 2.0, 1e-3);
  const auto back = dciso::ReadScalarImage<short>(dir.string());
  EXPECT_EQ(back->GetBufferPointer()[16 * 12 * 3 + 20], image->GetBufferPointer()[16 * 12 * 3 + 20]);
}

TEST(ImageIO, RejectsWhatIsNotOne3DScalarImage)
{
  const fs::path dir = Scratch("bad");
  ExpectReadError(dir / "missing.nrrd", "no such file");
  std::ofstream(dir / "garbage.nrrd") << "this is not an image";
  ExpectReadError(dir / "garbage.nrrd", "cannot read image");
  std::ofstream(dir / "notes.txt") << "text";
  ExpectReadError(dir / "notes.txt", "not an image format");
  fs::create_directories(dir / "empty-folder");
  ExpectReadError(dir / "empty-folder", "no DICOM series");

  auto flat = itk::Image<float, 2>::New();
  itk::Image<float, 2>::SizeType s2{ { 4, 4 } };
  flat->SetRegions(s2);
  flat->Allocate(true);
  WriteWithItk(flat.GetPointer(), dir / "flat.nrrd");
  ExpectReadError(dir / "flat.nrrd", "2D image");

  auto movie = itk::Image<float, 4>::New();
  itk::Image<float, 4>::SizeType s4{ { 3, 3, 3, 2 } };
  movie->SetRegions(s4);
  movie->Allocate(true);
  WriteWithItk(movie.GetPointer(), dir / "movie.nii.gz");
  ExpectReadError(dir / "movie.nii.gz", "4D image");

  auto vectors = itk::VectorImage<float, 3>::New();
  itk::VectorImage<float, 3>::SizeType s3{ { 3, 3, 3 } };
  vectors->SetRegions(s3);
  vectors->SetNumberOfComponentsPerPixel(3);
  vectors->Allocate(true);
  WriteWithItk(vectors.GetPointer(), dir / "vectors.nrrd");
  ExpectReadError(dir / "vectors.nrrd", "3 components per voxel");

  // A header that promises more voxels than memory holds.
  std::ofstream(dir / "huge.mha") << "ObjectType = Image\nNDims = 3\nDimSize = 100000 100000 100000\n"
                                     "ElementType = MET_FLOAT\nElementDataFile = huge.raw\n";
  ExpectReadError(dir / "huge.mha", "GiB of memory are available");

  // A sheared direction is read, and refused by the orthogonality check the filters run.
  std::ofstream(dir / "sheared.mha")
    << "ObjectType = Image\nNDims = 3\nDimSize = 2 2 2\nTransformMatrix = 1 0 0 0.5 1 0 "
       "0 0 1\nElementType = MET_UCHAR\nElementDataFile = LOCAL\n"
    << std::string(8, '\1');
  const auto sheared = dciso::ReadImageInformation((dir / "sheared.mha").string());
  EXPECT_THROW(dciso::CheckDirectionIsOrthogonal(sheared.direction), std::invalid_argument);
}

TEST(ImageIO, PixelTypeNames)
{
  EXPECT_EQ(dciso::ParseScalarPixelType("ushort"), dciso::ScalarPixelType::UInt16);
  EXPECT_THROW(dciso::ParseScalarPixelType("int"), std::invalid_argument);
  EXPECT_EQ(dciso::DispatchScalarPixelType(dciso::ScalarPixelType::Float64, SizeOfPixel{}), 8);
  EXPECT_EQ(dciso::DispatchScalarPixelType(dciso::ScalarPixelType::UInt16, SizeOfPixel{}), 2);
}
