#ifndef dcisoValidationSkeletons_h
#define dcisoValidationSkeletons_h

// The two skeletons the validation compares, from one grey image:
// - the toolkit's: the conforming surface, its own Delaunay triangulation, the cells inside the
//   surface, their Voronoi dual;
// - the peer, built the way VMTK builds one: the Delaunay triangulation of the marching-cubes
//   vertices (vtkFlyingEdges3D), a cell inner when its circumcentre is inside (the image,
//   trilinearly interpolated, at or above the level), the same Voronoi dual.

#include "dcisoVoronoiSkeleton.h"

#include <itkImage.h>

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dciso::validation
{
struct SkeletonRun
{
  VoronoiSkeleton skeleton;
  std::size_t surfaceVertices{ 0 };
  /** The surface's Euler characteristic; the solid it bounds has half of it. */
  long long surfaceEuler{ 0 };
  /** The volume the surface encloses, and the sum of the inner cells' volumes (equal when the inner
   * cells are the solid the surface bounds). */
  double enclosedVolume{ 0 }, innerCellsVolume{ 0 };
  /** The surface itself (x, y, z per point; three point ids per triangle), for the renders. */
  std::vector<double> surfacePoints;
  std::vector<std::uint32_t> surfaceTriangles;
};

SkeletonRun ToolkitSkeleton(const itk::Image<float, 3> * image, double level);
SkeletonRun CircumcentreInsideSkeleton(const itk::Image<float, 3> * image, double level);

/** The voxel-thinning peer: the voxels at or above the level, thinned by scikit-image's
 * skeletonize_3d (Lee, Kashyap and Chu 1994; Debian's python3-skimage), run by
 * validation/thin_voxels.py. */
struct ThinningRun
{
  /** The skeleton voxels' centres (physical) and their balls (the distance to the nearest outer
   * voxel centre); no edges and no polygons. */
  VoronoiSkeleton balls;
  /** 26-connected Euler characteristics of the voxel object and of its skeleton. */
  long long objectEuler{ 0 }, skeletonEuler{ 0 };
};

/** Throws std::runtime_error naming what to install when python3-skimage is missing. The
 * interpreter is /usr/bin/python3 unless DCISO_PYTHON says otherwise. */
ThinningRun VoxelThinningSkeleton(const itk::Image<float, 3> * image, double level);
} // namespace dciso::validation

#endif
