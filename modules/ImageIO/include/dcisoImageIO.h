#ifndef dcisoImageIO_h
#define dcisoImageIO_h

#include <itkImage.h>

#include <array>
#include <cstdint>
#include <string>

namespace dciso
{
/** The pixel types the filters are instantiated for; other component types are read as the
 * nearest one that holds every value (8-bit signed -> short, 32/64-bit integers -> double). */
enum class ScalarPixelType
{
  UInt8,
  Int16,
  UInt16,
  Float32,
  Float64
};

std::string ToString(ScalarPixelType type);
/** "uchar", "short", "ushort", "float" or "double"; throws std::invalid_argument otherwise. */
ScalarPixelType ParseScalarPixelType(const std::string & text);

/** What an image file (or DICOM folder) holds, read from its header without the voxels. */
struct ImageInformation
{
  std::string path;
  std::string format; // e.g. "NrrdImageIO", "GDCM series (120 files)"
  unsigned dimension{ 0 };
  unsigned components{ 0 };
  std::string componentType; // ITK's name: "unsigned_char", "float", ...
  ScalarPixelType pixelType{ ScalarPixelType::Float32 };
  std::array<std::uint64_t, 3> size{ 0, 0, 0 };
  std::array<double, 3> spacing{ 1, 1, 1 };
  std::array<double, 3> origin{ 0, 0, 0 };
  std::array<std::array<double, 3>, 3> direction{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
};

/** Reads the header of `path` (a file ITK reads, or a folder holding a DICOM series) and checks that
 * it is one 3D scalar image that fits in memory. Throws std::runtime_error naming the problem:
 * missing or unreadable file, unknown format, 2D, 4D, vector/RGB, too large. */
ImageInformation ReadImageInformation(const std::string & path);

/** Reads a 3D scalar image as pixel type TPixel (ITK converts the component type). */
template<typename TPixel>
typename itk::Image<TPixel, 3>::Pointer ReadScalarImage(const std::string & path);

/** Writes an image atomically, the format chosen by the extension. */
template<typename TPixel>
void WriteScalarImage(const itk::Image<TPixel, 3> * image, const std::string & path);

/** Range and non-finite voxels of an image. */
struct ValueStatistics
{
  double minimum{ 0 };
  double maximum{ 0 };
  std::uint64_t nanVoxels{ 0 };
  std::uint64_t infiniteVoxels{ 0 };
  std::uint64_t voxels{ 0 };
};

template<typename TPixel>
ValueStatistics ComputeValueStatistics(const itk::Image<TPixel, 3> * image);

/** Calls f.template operator()<TPixel>() with the pixel type of `type`. */
template<typename F>
decltype(auto) DispatchScalarPixelType(ScalarPixelType type, F && f)
{
  switch (type)
  {
    case ScalarPixelType::UInt8:
      return f.template operator()<unsigned char>();
    case ScalarPixelType::Int16:
      return f.template operator()<short>();
    case ScalarPixelType::UInt16:
      return f.template operator()<unsigned short>();
    case ScalarPixelType::Float32:
      return f.template operator()<float>();
    case ScalarPixelType::Float64:
      break;
  }
  return f.template operator()<double>();
}

} // namespace dciso

#endif
