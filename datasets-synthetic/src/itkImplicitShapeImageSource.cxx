// Explicit instantiations of the phantom sources for the supported pixel types.
#include "itkImplicitShapeImageSource.h"

#include <itkImage.h>

#define DCISO_INSTANTIATE_SOURCES(T) template class itk::ImplicitShapeImageSource<itk::Image<T, 3>>;
DCISO_INSTANTIATE_SOURCES(unsigned char)
DCISO_INSTANTIATE_SOURCES(short)
DCISO_INSTANTIATE_SOURCES(unsigned short)
DCISO_INSTANTIATE_SOURCES(float)
DCISO_INSTANTIATE_SOURCES(double)
#undef DCISO_INSTANTIATE_SOURCES
