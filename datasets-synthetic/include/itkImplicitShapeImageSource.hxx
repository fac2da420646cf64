#ifndef itkImplicitShapeImageSource_hxx
#define itkImplicitShapeImageSource_hxx

#include "itkImplicitShapeImageSource.h"

#include "dcisoResourceChecks.h"

#include <itkProgressReporter.h>

#include <cmath>
#include <limits>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace itk
{
namespace detail
{
template<typename T>
std::string PixelTypeName()
{
  if constexpr (std::is_same_v<T, unsigned char>)
    return "uchar";
  else if constexpr (std::is_same_v<T, short>)
    return "short";
  else if constexpr (std::is_same_v<T, unsigned short>)
    return "ushort";
  else if constexpr (std::is_same_v<T, float>)
    return "float";
  else if constexpr (std::is_same_v<T, double>)
    return "double";
  else
    return "other";
}
} // namespace detail

template<typename TOutputImage>
dciso::RenderingParameters ImplicitShapeImageSource<TOutputImage>::GetRenderingParameters() const
{
  dciso::RenderingParameters p = m_Rendering;
  p.partialVolumeScale = m_PartialVolumeScale;
  if (!(p.partialVolumeScale > 0))
  {
    p.partialVolumeScale = std::is_floating_point_v<PixelType> ? 1.0 : sizeof(PixelType) == 1 ? 255.0 : 1000.0;
  }
  return p;
}

template<typename TOutputImage>
dciso::PhantomGeometry ImplicitShapeImageSource<TOutputImage>::GetGeometry() const
{
  dciso::PhantomGeometry g;
  for (unsigned i = 0; i < 3; ++i)
  {
    g.size[i] = this->GetSize()[i];
    g.spacing[i] = this->GetSpacing()[i];
    g.origin[i] = this->GetOrigin()[i];
    for (unsigned j = 0; j < 3; ++j)
    {
      g.direction[i][j] = this->GetDirection()[i][j];
    }
  }
  return g;
}

template<typename TOutputImage>
std::string ImplicitShapeImageSource<TOutputImage>::PhantomName() const
{
  const auto shape = MakeShape();
  return shape ? shape->Name() : "none";
}

template<typename TOutputImage>
std::string ImplicitShapeImageSource<TOutputImage>::GetSidecarJSON() const
{
  const auto shape = this->PhantomName() == "noise" ? nullptr : MakeShape();
  return dciso::PhantomSidecarJSON(
    this->PhantomName(), shape.get(), GetGeometry(), GetRenderingParameters(), detail::PixelTypeName<PixelType>());
}

template<typename TOutputImage>
void ImplicitShapeImageSource<TOutputImage>::Render(const dciso::PhantomGeometry & geometry,
                                                    const dciso::RenderingParameters & p,
                                                    double * values)
{
  const auto shape = MakeShape();
  if (!shape)
  {
    itkExceptionMacro(<< "no shape to render");
  }
  dciso::RenderShape(*shape, geometry, p, values, this->GetMultiThreader());
}

template<typename TOutputImage>
void ImplicitShapeImageSource<TOutputImage>::EnlargeOutputRequestedRegion(DataObject * output)
{
  Superclass::EnlargeOutputRequestedRegion(output);
  output->SetRequestedRegionToLargestPossibleRegion();
}

template<typename TOutputImage>
void ImplicitShapeImageSource<TOutputImage>::GenerateData()
{
  const dciso::PhantomGeometry geometry = GetGeometry();
  try
  {
    dciso::CheckDirectionIsOrthogonal(geometry.direction);
    const std::array<std::uint64_t, 3> size{ geometry.size[0], geometry.size[1], geometry.size[2] };
    const std::uint64_t bytes = dciso::CheckedByteCount(size, sizeof(PixelType) + sizeof(double), "the phantom");
    dciso::CheckAllocationFits(bytes,
                               "a phantom of " + std::to_string(size[0]) + "x" + std::to_string(size[1]) + "x" +
                                 std::to_string(size[2]) + " voxels");
  }
  catch (const std::exception & e)
  {
    itkExceptionMacro(<< e.what());
  }
  TOutputImage * output = this->GetOutput();
  output->SetBufferedRegion(output->GetLargestPossibleRegion());
  output->Allocate();
  // Two steps: the rendering (most of the time) and the conversion to the pixel type.
  ProgressReporter progress(this, 0, 2, 2);

  const std::size_t total = geometry.size[0] * geometry.size[1] * geometry.size[2];
  std::vector<double> values(total);
  try
  {
    Render(geometry, GetRenderingParameters(), values.data());
  }
  catch (const std::exception & e)
  {
    itkExceptionMacro(<< e.what());
  }
  progress.CompletedPixel();
  PixelType * buffer = output->GetBufferPointer();
  for (std::size_t i = 0; i < total; ++i)
  {
    if constexpr (std::is_integral_v<PixelType>)
    {
      const double lo = static_cast<double>(std::numeric_limits<PixelType>::lowest());
      const double hi = static_cast<double>(std::numeric_limits<PixelType>::max());
      buffer[i] = static_cast<PixelType>(std::clamp(std::round(values[i]), lo, hi));
    }
    else
    {
      buffer[i] = static_cast<PixelType>(values[i]);
    }
  }
  progress.CompletedPixel();
}

template<typename TOutputImage>
void ImplicitShapeImageSource<TOutputImage>::PrintSelf(std::ostream & os, Indent indent) const
{
  Superclass::PrintSelf(os, indent);
  const auto p = GetRenderingParameters();
  os << indent << "Phantom: " << PhantomName() << std::endl;
  os << indent << "Rendering: " << dciso::ToString(p.rendering) << std::endl;
  os << indent << "GreyLevel: " << p.greyLevel << std::endl;
  os << indent << "GreyScale: " << p.greyScale << std::endl;
  os << indent << "Supersampling: " << p.supersampling << std::endl;
  os << indent << "PartialVolumeScale: " << p.partialVolumeScale << std::endl;
  os << indent << "BlurSigma: " << p.blurSigma << std::endl;
  os << indent << "NoiseSigma: " << p.noiseSigma << std::endl;
  os << indent << "Seed: " << p.seed << std::endl;
  os << indent << "UseImageCenter: " << m_UseImageCenter << std::endl;
  os << indent << "Center: " << m_Center[0] << " " << m_Center[1] << " " << m_Center[2] << std::endl;
  os << indent << "RotationAngles: " << m_RotationAngles[0] << " " << m_RotationAngles[1] << " " << m_RotationAngles[2]
     << std::endl;
}
} // namespace itk

#endif
