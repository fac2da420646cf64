#ifndef dcisoMedialBalls_h
#define dcisoMedialBalls_h

#include "dcisoIndexToPhysical.h"
#include "dcisoVoronoiSkeleton.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dciso
{
/** A voxel grid: its size and its index-to-physical map. */
struct VoxelGrid
{
  std::array<std::size_t, 3> size{ 0, 0, 0 };
  IndexToPhysical geometry;
  std::size_t NumberOfVoxels() const { return size[0] * size[1] * size[2]; }
};

/** \brief The skeleton's balls on the image grid: the medial-axis transform, read back.
 *
 * Only the balls whose centre lies in an inner voxel count: the largest balls inside the object.
 * - thickness: for each inner voxel, the diameter of the largest such ball that holds the voxel's
 *   centre (Hildebrand and Rüegsegger's local thickness), 0 where none does;
 * - covered: is the voxel's centre in the union of the balls (the reconstruction of the object
 *   from its skeleton)?
 * - largestBall: for each covered voxel, inner or not, the skeleton vertex of that largest ball
 *   (of balls of one diameter, the first to reach it: the largest radius first, then the
 *   skeleton's order); NoBall where none holds the voxel.
 * All are dciso::LargeArray, one element per voxel, x fastest. */
struct MedialBallRaster
{
  static constexpr std::uint32_t NoBall = 0xffffffffu;
  LargeArray<float> thickness;
  LargeArray<std::uint8_t> covered;
  LargeArray<std::uint32_t> largestBall;
  std::size_t ballsUsed{ 0 };
};

/** `inner` holds one flag per voxel, x fastest. With `threads` > 1, slabs of slices are painted on
 * that many threads at once; the raster is the same. */
MedialBallRaster RasterizeMedialBalls(const VoronoiSkeleton & skeleton,
                                      const VoxelGrid & grid,
                                      const std::vector<std::uint8_t> & inner,
                                      unsigned threads = 1);

/** How the union of the balls agrees with the object, voxel by voxel. */
struct ReconstructionAgreement
{
  std::size_t objectVoxels{ 0 }, coveredVoxels{ 0 }, both{ 0 };
  /** 1 - (voxels in one but not the other) / (object voxels). */
  double Share() const
  {
    return objectVoxels ? 1.0 - double(objectVoxels + coveredVoxels - 2 * both) / double(objectVoxels) : 1.0;
  }
};
ReconstructionAgreement CompareReconstruction(const MedialBallRaster & raster, const std::vector<std::uint8_t> & inner);
ReconstructionAgreement CompareReconstruction(const LargeArray<std::uint8_t> & covered,
                                              const std::vector<std::uint8_t> & inner);

/** The union of the balls that a pruning kept, from the raster `whole` of the skeleton it pruned:
 * `kept` holds PruneSkeleton's flag for each vertex of that skeleton, and `pruned` is its result.
 * A voxel whose largest ball was kept is covered still; only the others are painted again, with
 * the kept balls, and everything else counts as painted. The same flags as
 * RasterizeMedialBalls(pruned, grid, inner).covered, at a fraction of the cost: a smooth object's
 * balls overlap by most of their volume, so a raster of them all costs far more than its voxels. */
LargeArray<std::uint8_t> CoveredByKeptBalls(const MedialBallRaster & whole,
                                            const std::vector<std::uint8_t> & kept,
                                            const VoronoiSkeleton & pruned,
                                            const VoxelGrid & grid,
                                            const std::vector<std::uint8_t> & inner,
                                            unsigned threads = 1);

/** Mean, standard deviation and a histogram of the thickness of the inner voxels that have one. */
struct ThicknessStatistics
{
  std::size_t voxels{ 0 }, voxelsWithoutBall{ 0 };
  double mean{ 0 }, standardDeviation{ 0 }, minimum{ 0 }, maximum{ 0 };
  double binWidth{ 0 };
  std::vector<std::size_t> histogram;
};
ThicknessStatistics SummarizeThickness(const MedialBallRaster & raster,
                                       const std::vector<std::uint8_t> & inner,
                                       std::size_t bins = 32);

/** The local thickness at each surface point (x, y, z per point, physical): the largest value
 * among the inner voxels around its nearest voxel (the surface lies between voxel centres). */
std::vector<double> ThicknessAtPoints(const MedialBallRaster & raster,
                                      const VoxelGrid & grid,
                                      const std::vector<std::uint8_t> & inner,
                                      const std::vector<double> & points);
} // namespace dciso

#endif
