#include "dcisoImageIO.h"

#include "dcisoAtomicOutput.h"
#include "dcisoHeaderChecks.h"
#include "dcisoResourceChecks.h"

#include <itkGDCMImageIO.h>
#include <itkGDCMSeriesFileNames.h>
#include <itkImageFileReader.h>
#include <itkImageFileWriter.h>
#include <itkImageIOFactory.h>
#include <itkImageSeriesReader.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace fs = std::filesystem;

namespace dciso
{
namespace
{
std::string FirstLine(const std::string & text)
{
  const auto end = text.find('\n');
  return end == std::string::npos ? text : text.substr(0, end);
}

/** ITK's reason, on one line. Its NRRD reader puts the reason after an "Error reading FILE:" line,
 * so a first line alone said nothing; the lines are joined, up to MaximumReasonLength characters. */
std::string Reason(const itk::ExceptionObject & e)
{
  constexpr std::size_t MaximumReasonLength = 400; // a screen's worth of a terminal line or two
  std::string joined;
  std::istringstream lines(e.GetDescription());
  for (std::string line; std::getline(lines, line);)
  {
    const auto first = line.find_first_not_of(" \t[]");
    if (first != std::string::npos)
    {
      joined += (joined.empty() ? "" : " ") + line.substr(first);
    }
  }
  return joined.size() > MaximumReasonLength ? joined.substr(0, MaximumReasonLength) + "..." : joined;
}

std::runtime_error ReadError(const std::string & path, const std::string & why)
{
  return std::runtime_error("cannot read image '" + path + "': " + why);
}

std::vector<std::string> DicomSeriesFiles(const std::string & folder, std::size_t & numberOfSeries)
{
  auto names = itk::GDCMSeriesFileNames::New();
  names->SetUseSeriesDetails(true);
  names->SetDirectory(folder);
  const auto & uids = names->GetSeriesUIDs();
  numberOfSeries = uids.size();
  if (uids.empty())
  {
    throw ReadError(folder, "the folder holds no DICOM series");
  }
  // The series with the most slices.
  std::vector<std::string> best;
  for (const auto & uid : uids)
  {
    auto files = names->GetFileNames(uid);
    if (files.size() > best.size())
    {
      best = files;
    }
  }
  return best;
}

ScalarPixelType ReadAs(itk::IOComponentEnum component)
{
  using C = itk::IOComponentEnum;
  switch (component)
  {
    case C::UCHAR:
      return ScalarPixelType::UInt8;
    case C::CHAR:
    case C::SHORT:
      return ScalarPixelType::Int16;
    case C::USHORT:
      return ScalarPixelType::UInt16;
    case C::FLOAT:
      return ScalarPixelType::Float32;
    default:
      return ScalarPixelType::Float64;
  }
}

void CheckUsable(const ImageInformation & info, const std::string & path)
{
  if (info.components != 1)
  {
    std::ostringstream why;
    why << "it has " << info.components
        << " components per voxel (a vector or colour image); dciso needs one scalar value per voxel";
    throw ReadError(path, why.str());
  }
  if (info.dimension != 3)
  {
    std::ostringstream why;
    why << "it is a " << info.dimension << "D image; dciso needs a 3D image";
    throw ReadError(path, why.str());
  }
  for (int i = 0; i < 3; ++i)
  {
    if (info.size[i] == 0)
    {
      throw ReadError(path, "it has no voxels");
    }
    if (!(info.spacing[i] > 0) || !std::isfinite(info.spacing[i]))
    {
      throw ReadError(path, "its spacing must be positive");
    }
  }
  const std::size_t bytes = info.pixelType == ScalarPixelType::UInt8     ? 1
                            : info.pixelType == ScalarPixelType::Float64 ? 8
                            : info.pixelType == ScalarPixelType::Float32 ? 4
                                                                         : 2;
  std::ostringstream what;
  what << "the image " << info.size[0] << "x" << info.size[1] << "x" << info.size[2];
  try
  {
    CheckAllocationFits(CheckedByteCount(info.size, bytes, what.str()), what.str());
  }
  catch (const std::length_error & e)
  {
    throw ReadError(path, e.what());
  }
}

template<typename TImage>
void CopyGeometry(const TImage * image, ImageInformation & info)
{
  for (unsigned i = 0; i < 3; ++i)
  {
    info.size[i] = image->GetLargestPossibleRegion().GetSize()[i];
    info.spacing[i] = image->GetSpacing()[i];
    info.origin[i] = image->GetOrigin()[i];
    for (unsigned j = 0; j < 3; ++j)
    {
      info.direction[i][j] = image->GetDirection()[i][j];
    }
  }
}
} // namespace

std::string ToString(ScalarPixelType type)
{
  switch (type)
  {
    case ScalarPixelType::UInt8:
      return "uchar";
    case ScalarPixelType::Int16:
      return "short";
    case ScalarPixelType::UInt16:
      return "ushort";
    case ScalarPixelType::Float32:
      return "float";
    case ScalarPixelType::Float64:
      return "double";
  }
  return "unknown";
}

ScalarPixelType ParseScalarPixelType(const std::string & text)
{
  for (const auto t : { ScalarPixelType::UInt8,
                        ScalarPixelType::Int16,
                        ScalarPixelType::UInt16,
                        ScalarPixelType::Float32,
                        ScalarPixelType::Float64 })
  {
    if (text == ToString(t))
    {
      return t;
    }
  }
  throw std::invalid_argument("invalid pixel type '" + text + "': expected uchar, short, ushort, float or double");
}

ImageInformation ReadImageInformation(const std::string & path)
{
  ImageInformation info;
  info.path = path;
  std::error_code ec;
  if (!fs::exists(path, ec))
  {
    throw ReadError(path, "no such file or folder");
  }
  if (access(path.c_str(), R_OK) != 0)
  {
    throw ReadError(path, "permission denied");
  }
  try
  {
    if (fs::is_directory(path, ec))
    {
      std::size_t series = 0;
      const auto files = DicomSeriesFiles(path, series);
      auto io = itk::GDCMImageIO::New();
      io->SetFileName(files.front());
      io->ReadImageInformation();
      info.components = io->GetNumberOfComponents();
      info.componentType = io->GetComponentTypeAsString(io->GetComponentType());
      info.pixelType = ReadAs(io->GetComponentType());
      // The series reader sorts the slices and computes the 3D geometry.
      using Reader = itk::ImageSeriesReader<itk::Image<float, 3>>;
      auto reader = Reader::New();
      reader->SetImageIO(io);
      reader->SetFileNames(files);
      reader->UpdateOutputInformation();
      info.dimension = 3;
      CopyGeometry(reader->GetOutput(), info);
      std::ostringstream format;
      format << "DICOM series (" << files.size() << " files" << (series > 1 ? ", the largest of several" : "") << ")";
      info.format = format.str();
    }
    else
    {
      try
      {
        CheckHeaderBeforeItkReadsIt(path);
      }
      catch (const std::runtime_error & e)
      {
        throw ReadError(path, e.what());
      }
      auto io = itk::ImageIOFactory::CreateImageIO(path.c_str(), itk::IOFileModeEnum::ReadMode);
      if (!io)
      {
        throw ReadError(path,
                        "not an image format ITK reads here (.nii, .nii.gz, .nrrd, .nhdr, .mha, .mhd, or a folder of "
                        "DICOM files)");
      }
      io->SetFileName(path);
      io->ReadImageInformation();
      info.format = io->GetNameOfClass();
      info.dimension = io->GetNumberOfDimensions();
      info.components = io->GetNumberOfComponents();
      info.componentType = io->GetComponentTypeAsString(io->GetComponentType());
      info.pixelType = ReadAs(io->GetComponentType());
      for (unsigned i = 0; i < std::min(3u, info.dimension); ++i)
      {
        info.size[i] = io->GetDimensions(i);
        info.spacing[i] = io->GetSpacing(i);
        info.origin[i] = io->GetOrigin(i);
        const auto axis = io->GetDirection(i);
        for (unsigned j = 0; j < std::min<std::size_t>(3, axis.size()); ++j)
        {
          info.direction[j][i] = axis[j];
        }
      }
    }
  }
  catch (const itk::ExceptionObject & e)
  {
    throw ReadError(path, Reason(e));
  }
  CheckUsable(info, path);
  return info;
}

template<typename TPixel>
typename itk::Image<TPixel, 3>::Pointer ReadScalarImage(const std::string & path)
{
  using ImageType = itk::Image<TPixel, 3>;
  const ImageInformation info = ReadImageInformation(path);
  try
  {
    typename ImageType::Pointer image;
    if (fs::is_directory(path))
    {
      std::size_t series = 0;
      auto reader = itk::ImageSeriesReader<ImageType>::New();
      reader->SetImageIO(itk::GDCMImageIO::New());
      reader->SetFileNames(DicomSeriesFiles(path, series));
      reader->Update();
      image = reader->GetOutput();
    }
    else
    {
      auto reader = itk::ImageFileReader<ImageType>::New();
      reader->SetFileName(path);
      reader->Update();
      image = reader->GetOutput();
    }
    image->DisconnectPipeline();
    return image;
  }
  catch (const itk::ExceptionObject & e)
  {
    throw ReadError(path, Reason(e));
  }
}

template<typename TPixel>
void WriteScalarImage(const itk::Image<TPixel, 3> * image, const std::string & path)
{
  AtomicOutput output(path);
  try
  {
    auto writer = itk::ImageFileWriter<itk::Image<TPixel, 3>>::New();
    writer->SetInput(image);
    writer->SetFileName(output.TemporaryPath());
    writer->SetUseCompression(true);
    writer->Update();
  }
  catch (const itk::ExceptionObject & e)
  {
    throw std::runtime_error("cannot write image '" + path + "': " + FirstLine(e.GetDescription()));
  }
  output.Commit();
}

template<typename TPixel>
ValueStatistics ComputeValueStatistics(const itk::Image<TPixel, 3> * image)
{
  ValueStatistics s;
  s.minimum = std::numeric_limits<double>::infinity();
  s.maximum = -std::numeric_limits<double>::infinity();
  const std::size_t n = image->GetBufferedRegion().GetNumberOfPixels();
  const TPixel * buffer = image->GetBufferPointer();
  s.voxels = n;
  for (std::size_t i = 0; i < n; ++i)
  {
    const double v = static_cast<double>(buffer[i]);
    if (std::isnan(v))
    {
      ++s.nanVoxels;
      continue;
    }
    if (std::isinf(v))
    {
      ++s.infiniteVoxels;
    }
    s.minimum = std::min(s.minimum, v);
    s.maximum = std::max(s.maximum, v);
  }
  return s;
}

#define DCISO_INSTANTIATE_IMAGE_IO(T)                                                                                  \
  template itk::Image<T, 3>::Pointer ReadScalarImage<T>(const std::string &);                                          \
  template void WriteScalarImage<T>(const itk::Image<T, 3> *, const std::string &);                                    \
  template ValueStatistics ComputeValueStatistics<T>(const itk::Image<T, 3> *);
DCISO_INSTANTIATE_IMAGE_IO(unsigned char)
DCISO_INSTANTIATE_IMAGE_IO(short)
DCISO_INSTANTIATE_IMAGE_IO(unsigned short)
DCISO_INSTANTIATE_IMAGE_IO(float)
DCISO_INSTANTIATE_IMAGE_IO(double)
#undef DCISO_INSTANTIATE_IMAGE_IO

} // namespace dciso
