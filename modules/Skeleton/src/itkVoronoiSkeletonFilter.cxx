// Compiled once for the toolkit's mesh type.
#include "itkVoronoiSkeletonFilter.h"

namespace itk
{
template class VoronoiSkeletonFilter<dciso::SurfaceMesh>;
template class SkeletonPruningFilter<dciso::SurfaceMesh>;
} // namespace itk
