#ifndef dcisoThicknessImage_h
#define dcisoThicknessImage_h

#include "dcisoMedialBalls.h"

#include <itkImage.h>

namespace dciso
{
/** The local thickness of a MedialBallRaster as an ITK image on the grid it was computed on
 * (spacing, origin and direction of the input image): mm per inner voxel, 0 elsewhere. */
itk::Image<float, 3>::Pointer MakeThicknessImage(const MedialBallRaster & raster, const VoxelGrid & grid);
} // namespace dciso

#endif
