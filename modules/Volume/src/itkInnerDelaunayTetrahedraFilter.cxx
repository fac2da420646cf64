// Compiled once for the toolkit's mesh type.
#include "itkInnerDelaunayTetrahedraFilter.h"

namespace itk
{
template class InnerDelaunayTetrahedraFilter<dciso::SurfaceMesh>;
}
