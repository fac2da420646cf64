#include "dcisoMedialBalls.h"

#include "dcisoBallRows.h"

#include <algorithm>
#include <cmath>
#include <memory>

namespace dciso
{
using namespace ballrows;

namespace
{
/** Balls of at least this radius (in voxels of the smallest spacing) are painted largest first,
 * skipping the voxels a larger ball has settled; smaller ones simply take the maximum. A small
 * ball's volume (268 voxels at 4) costs little in the skeleton's order, where its neighbours sit
 * in the cache; sorted by radius among all the balls, each of its rows is a cache miss (bone 256^3,
 * balls of 1 to 3 voxels: 3.2 s in the skeleton's order, 16.4 s all sorted). Large balls overlap by
 * most of their volume, and skipping wins there (ellipsoid 64^3: 0.40 s filled, 0.12 s skipping). */
constexpr double SkippingBallRadiusInVoxels = 4.0;
} // namespace

MedialBallRaster RasterizeMedialBalls(const VoronoiSkeleton & skeleton,
                                      const VoxelGrid & grid,
                                      const std::vector<std::uint8_t> & inner,
                                      unsigned threads)
{
  CheckGrid(grid, inner);
  MedialBallRaster raster;
  auto & largest = raster.largestBall;
  auto & thickness = raster.thickness;
  largest.assign(grid.NumberOfVoxels(), MedialBallRaster::NoBall);
  thickness.assign(grid.NumberOfVoxels(), 0.0f);
  // The large balls go largest first: the first to reach a voxel is the largest that holds it, and
  // later ones skip the voxel. The small ones then take the maximum, in the skeleton's order
  // (neighbours in memory are neighbours in space). Together: the largest ball of all at every
  // voxel. The diameter is kept at every voxel a ball holds, for the maximum, until the end.
  const double smallestSpacing = *std::min_element(grid.geometry.Spacing().begin(), grid.geometry.Spacing().end());
  std::vector<BallSlices> large, small;
  for (const BallSlices & b : BallsCentredInside(skeleton, grid, inner, [](const BallBox &) { return true; }))
  {
    (skeleton.radii[b.v] >= SkippingBallRadiusInVoxels * smallestSpacing ? large : small).push_back(b);
  }
  raster.ballsUsed = large.size() + small.size();
  std::stable_sort(large.begin(),
                   large.end(),
                   [&](const BallSlices & a, const BallSlices & b)
                   { return skeleton.radii[a.v] > skeleton.radii[b.v]; });
  auto diameter = [&](std::uint32_t v) { return static_cast<float>(2 * skeleton.radii[v]); };
  std::unique_ptr<UnpaintedVoxels> unpainted;
  if (!large.empty())
  {
    unpainted = std::make_unique<UnpaintedVoxels>(grid.size[0], grid.size[1], grid.size[2]);
  }
  ForEachSliceUnit(
    grid,
    threads,
    [&](std::size_t zFirst, std::size_t zLast)
    {
      ForEachRowOfBalls(
        skeleton,
        grid,
        large,
        unpainted.get(),
        zFirst,
        zLast,
        [&](std::uint32_t v, std::size_t y, std::size_t z, std::size_t, std::uint32_t x0, std::uint32_t x1)
        {
          unpainted->PaintSpan(y,
                               z,
                               x0,
                               x1,
                               [&](std::size_t o)
                               {
                                 largest[o] = v;
                                 thickness[o] = diameter(v);
                               });
        });
      // Rows that a large ball has painted are skipped: it settled them with a larger diameter.
      ForEachRowOfBalls(
        skeleton,
        grid,
        small,
        unpainted.get(),
        zFirst,
        zLast,
        [&](std::uint32_t v, std::size_t, std::size_t, std::size_t row, std::uint32_t x0, std::uint32_t x1)
        {
          const float d = diameter(v);
          for (std::size_t o = row + x0; o <= row + x1; ++o)
          {
            if (d > thickness[o] || largest[o] == MedialBallRaster::NoBall)
            {
              thickness[o] = d;
              largest[o] = v;
            }
          }
        });
    });
  unpainted.reset();
  raster.covered.resize(grid.NumberOfVoxels());
  for (std::size_t o = 0; o < inner.size(); ++o)
  {
    raster.covered[o] = largest[o] != MedialBallRaster::NoBall;
    thickness[o] = inner[o] ? thickness[o] : 0.0f;
  }
  return raster;
}

ReconstructionAgreement CompareReconstruction(const LargeArray<std::uint8_t> & covered,
                                              const std::vector<std::uint8_t> & inner)
{
  ReconstructionAgreement a;
  for (std::size_t i = 0; i < inner.size(); ++i)
  {
    a.objectVoxels += inner[i] != 0;
    a.coveredVoxels += covered[i] != 0;
    a.both += inner[i] && covered[i];
  }
  return a;
}

ReconstructionAgreement CompareReconstruction(const MedialBallRaster & raster, const std::vector<std::uint8_t> & inner)
{
  return CompareReconstruction(raster.covered, inner);
}

ThicknessStatistics SummarizeThickness(const MedialBallRaster & raster,
                                       const std::vector<std::uint8_t> & inner,
                                       std::size_t bins)
{
  ThicknessStatistics s;
  double sum = 0, sum2 = 0;
  s.minimum = HUGE_VAL;
  s.maximum = 0;
  for (std::size_t i = 0; i < inner.size(); ++i)
  {
    if (!inner[i])
    {
      continue;
    }
    const double t = raster.thickness[i];
    if (t <= 0)
    {
      ++s.voxelsWithoutBall;
      continue;
    }
    ++s.voxels;
    sum += t;
    sum2 += t * t;
    s.minimum = std::min(s.minimum, t);
    s.maximum = std::max(s.maximum, t);
  }
  if (s.voxels == 0)
  {
    s.minimum = 0;
    return s;
  }
  s.mean = sum / double(s.voxels);
  s.standardDeviation = std::sqrt(std::max(0.0, sum2 / double(s.voxels) - s.mean * s.mean));
  s.binWidth = s.maximum / double(bins);
  s.histogram.assign(bins, 0);
  for (std::size_t i = 0; i < inner.size(); ++i)
  {
    if (inner[i] && raster.thickness[i] > 0)
    {
      const auto bin = static_cast<std::size_t>(raster.thickness[i] / s.binWidth);
      ++s.histogram[std::min(bin, bins - 1)];
    }
  }
  return s;
}

std::vector<double> ThicknessAtPoints(const MedialBallRaster & raster,
                                      const VoxelGrid & grid,
                                      const std::vector<std::uint8_t> & inner,
                                      const std::vector<double> & points)
{
  std::vector<double> out(points.size() / 3, 0.0);
  for (std::size_t p = 0; p < out.size(); ++p)
  {
    const auto index = grid.geometry.Inverse({ points[3 * p], points[3 * p + 1], points[3 * p + 2] });
    double best = 0;
    // The voxels of the cube around the point: a surface point lies between voxel centres.
    for (int dz = 0; dz <= 1; ++dz)
    {
      for (int dy = 0; dy <= 1; ++dy)
      {
        for (int dx = 0; dx <= 1; ++dx)
        {
          const double x = std::floor(index[0]) + dx, y = std::floor(index[1]) + dy, z = std::floor(index[2]) + dz;
          if (x < 0 || y < 0 || z < 0 || x >= double(grid.size[0]) || y >= double(grid.size[1]) ||
              z >= double(grid.size[2]))
          {
            continue;
          }
          const std::size_t o = Offset(grid, std::size_t(x), std::size_t(y), std::size_t(z));
          if (inner[o])
          {
            best = std::max(best, double(raster.thickness[o]));
          }
        }
      }
    }
    out[p] = best;
  }
  return out;
}
} // namespace dciso
