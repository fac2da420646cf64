#include "dcisoThicknessImage.h"

#include <algorithm>
#include <stdexcept>

namespace dciso
{
itk::Image<float, 3>::Pointer MakeThicknessImage(const MedialBallRaster & raster, const VoxelGrid & grid)
{
  if (raster.thickness.size() != grid.NumberOfVoxels())
  {
    throw std::invalid_argument("the thickness raster does not match the voxel grid");
  }
  using ImageType = itk::Image<float, 3>;
  auto image = ImageType::New();
  ImageType::SizeType size;
  ImageType::SpacingType spacing;
  ImageType::PointType origin;
  ImageType::DirectionType direction;
  for (unsigned i = 0; i < 3; ++i)
  {
    size[i] = grid.size[i];
    spacing[i] = grid.geometry.Spacing()[i];
    origin[i] = grid.geometry.Origin()[i];
    for (unsigned j = 0; j < 3; ++j)
    {
      direction[i][j] = grid.geometry.Direction()[i][j];
    }
  }
  image->SetRegions(size);
  image->SetSpacing(spacing);
  image->SetOrigin(origin);
  image->SetDirection(direction);
  image->Allocate();
  std::copy(raster.thickness.begin(), raster.thickness.end(), image->GetBufferPointer());
  return image;
}
} // namespace dciso
