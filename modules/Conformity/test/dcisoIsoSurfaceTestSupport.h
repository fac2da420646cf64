#ifndef dcisoIsoSurfaceTestSupport_h
#define dcisoIsoSurfaceTestSupport_h

#include "dcisoConnectednessPair.h"
#include "dcisoMeshTypes.h"
#include "dcisoSurfaceMeshAnalysis.h"

#include <itkImage.h>
#include <itkMesh.h>

#include <array>
#include <cstdint>
#include <vector>

namespace dciso::test
{
using SurfaceMesh = dciso::SurfaceMesh;

// The flat arrays of dciso::ToArrays (dcisoMeshTypes.h), as the tests call them.
using dciso::MeshArrays;
using dciso::ToArrays;

SurfaceMeshReport Analyze(const SurfaceMesh * mesh);

/** Inner flags (value >= level) of an image, x fastest. */
template<typename TImage>
std::vector<std::uint8_t> InnerFlags(const TImage * image, double level)
{
  const std::size_t n = image->GetBufferedRegion().GetNumberOfPixels();
  std::vector<std::uint8_t> flags(n);
  for (std::size_t i = 0; i < n; ++i)
  {
    flags[i] = image->GetBufferPointer()[i] >= level;
  }
  return flags;
}

template<typename TImage>
std::array<std::size_t, 3> SizeOf(const TImage * image)
{
  const auto s = image->GetLargestPossibleRegion().GetSize();
  return { s[0], s[1], s[2] };
}

/** A new image of the given size with unit spacing, filled with `values` (x fastest). */
template<typename TPixel>
typename itk::Image<TPixel, 3>::Pointer MakeImage(std::array<unsigned, 3> size, const std::vector<TPixel> & values)
{
  using ImageType = itk::Image<TPixel, 3>;
  auto image = ImageType::New();
  typename ImageType::SizeType s;
  for (int i = 0; i < 3; ++i)
  {
    s[i] = size[i];
  }
  image->SetRegions(s);
  image->Allocate();
  std::copy(values.begin(), values.end(), image->GetBufferPointer());
  return image;
}

} // namespace dciso::test

#endif
