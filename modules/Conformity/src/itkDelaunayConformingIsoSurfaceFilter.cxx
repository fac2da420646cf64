// Explicit instantiations for the supported pixel types, and the small non-template helpers.
#include "itkDelaunayConformingIsoSurfaceFilter.h"

#include <itkImage.h>

namespace dciso
{
std::ostream & operator<<(std::ostream & os, ConnectednessPair pair)
{
  return os << "(" << ToString(pair) << ")";
}

std::ostream & operator<<(std::ostream & os, TriangulationMode mode)
{
  return os << (mode == TriangulationMode::Hull ? "hull" : "conforming");
}

TriangulationMode ParseTriangulationMode(const std::string & text)
{
  if (text == "hull")
  {
    return TriangulationMode::Hull;
  }
  if (text == "conforming")
  {
    return TriangulationMode::Conforming;
  }
  throw std::invalid_argument("invalid triangulation mode '" + text + "': expected hull or conforming");
}
} // namespace dciso

namespace itk
{
template class DelaunayConformingIsoSurfaceFilter<Image<unsigned char, 3>>;
template class DelaunayConformingIsoSurfaceFilter<Image<short, 3>>;
template class DelaunayConformingIsoSurfaceFilter<Image<unsigned short, 3>>;
template class DelaunayConformingIsoSurfaceFilter<Image<float, 3>>;
template class DelaunayConformingIsoSurfaceFilter<Image<double, 3>>;
} // namespace itk
