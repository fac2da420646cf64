#include "dcisoMedialBalls.h"

#include "dcisoUnpaintedVoxels.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <iterator>
#include <limits>
#include <memory>
#include <stdexcept>
#include <thread>

namespace dciso
{
namespace
{
/** Balls of at least this radius (in voxels of the smallest spacing) are painted largest first,
 * skipping the voxels a larger ball has settled; smaller ones simply take the maximum. A small
 * ball's volume (268 voxels at 4) costs little in the skeleton's order, where its neighbours sit
 * in the cache; sorted by radius among all the balls, each of its rows is a cache miss (bone 256^3,
 * balls of 1 to 3 voxels: 3.2 s in the skeleton's order, 16.4 s all sorted). Large balls overlap by
 * most of their volume, and skipping wins there (ellipsoid 64^3: 0.40 s filled, 0.12 s skipping). */
constexpr double SkippingBallRadiusInVoxels = 4.0;

std::size_t Offset(const VoxelGrid & grid, std::size_t x, std::size_t y, std::size_t z)
{
  return x + grid.size[0] * (y + grid.size[1] * z);
}

/** Ball v in index space: its centre, and the box of voxels its extent reaches. */
struct BallBox
{
  std::array<double, 3> c;
  std::array<std::size_t, 3> low, high;
};

BallBox BoxOfBall(const VoronoiSkeleton & skeleton, const VoxelGrid & grid, std::uint32_t v)
{
  const auto & spacing = grid.geometry.Spacing();
  const double r = skeleton.radii[v];
  BallBox box;
  // The direction is a rotation: distances in index space times the spacing are physical.
  box.c = grid.geometry.Inverse({ skeleton.points[3 * v], skeleton.points[3 * v + 1], skeleton.points[3 * v + 2] });
  for (int a = 0; a < 3; ++a)
  {
    const double extent = r / spacing[a];
    box.low[a] = static_cast<std::size_t>(std::max(0.0, std::ceil(box.c[a] - extent)));
    box.high[a] =
      static_cast<std::size_t>(std::max(0.0, std::min(double(grid.size[a] - 1), std::floor(box.c[a] + extent))));
  }
  return box;
}

/** The block of `count` rows or slices, aligned on multiples of count, that holds `first`, cut at
 * `last`; and the one nearest to the ball's centre coordinate c in it. */
struct Stretch
{
  std::size_t first, last, nearest;
};
Stretch StretchFrom(std::size_t first, std::size_t last, std::size_t count, double c)
{
  Stretch s;
  s.first = first;
  s.last = std::min(last, first - first % count + count - 1);
  s.nearest = static_cast<std::size_t>(std::min(double(s.last), std::max(double(first), std::round(c))));
  return s;
}

/** Calls f(y, z, x0, x1) for each row y of voxels, in slices zFirst to zLast, whose centres from x0
 * to x1 lie in ball v, unless `painted` (may be null) knows them all painted already. It asks per
 * tile of rows and slices, then per block of rows of a slice, then per row. A tile or a block is
 * asked with the ball's span in its row nearest the centre, which holds the span of every other
 * row there (rounding is monotone, so this holds in floating point too). The tests compare squared
 * half-widths, without the square root. The order of the rows does not matter: one ball paints one
 * value. */
template<typename F>
void ForEachBallRow(const VoronoiSkeleton & skeleton,
                    const VoxelGrid & grid,
                    std::uint32_t v,
                    std::size_t zFirst,
                    std::size_t zLast,
                    const UnpaintedVoxels * painted,
                    F && f)
{
  using U = UnpaintedVoxels;
  const auto & spacing = grid.geometry.Spacing();
  const double r = skeleton.radii[v], r2 = r * r, xScale = 1 / (spacing[0] * spacing[0]);
  const BallBox box = BoxOfBall(skeleton, grid, v);
  const auto & c = box.c;
  // The squared half-width in x (in voxels after xScale) of the ball's disc in row y of slice z:
  // negative outside the ball.
  auto halfSquared = [&](std::size_t y, std::size_t z)
  {
    const double dy = (double(y) - c[1]) * spacing[1], dz = (double(z) - c[2]) * spacing[2];
    return r2 - dz * dz - dy * dy;
  };
  auto known = [&](double rest, auto && test) { return rest < 0 || (painted && test(rest * xScale)); };
  auto paintRows = [&](const Stretch & rows, std::size_t z)
  {
    for (std::size_t y = rows.first; y <= rows.last; ++y)
    {
      const double rest = halfSquared(y, z);
      if (known(rest, [&](double h2) { return painted->KnownPainted(y, z, c[0], h2); }))
        continue;
      // The row's voxels inside the ball, from the half-width in x.
      const double half = std::sqrt(rest) / spacing[0];
      const double x0 = std::max(double(box.low[0]), std::ceil(c[0] - half));
      const double x1 = std::min(double(box.high[0]), std::floor(c[0] + half));
      if (x0 <= x1)
        f(y, z, static_cast<std::uint32_t>(x0), static_cast<std::uint32_t>(x1));
    }
  };
  const std::size_t zEnd = std::min(box.high[2], zLast);
  for (std::size_t z0 = std::max(box.low[2], zFirst); z0 <= zEnd;)
  {
    const Stretch slices = StretchFrom(z0, zEnd, U::SlicesPerTile, c[2]);
    for (std::size_t y0 = box.low[1]; y0 <= box.high[1];)
    {
      const Stretch rows = StretchFrom(y0, box.high[1], U::RowsPerBlock, c[1]);
      y0 = rows.last + 1;
      if (known(halfSquared(rows.nearest, slices.nearest),
                [&](double h2) { return painted->KnownPaintedTile(rows.first, slices.first, c[0], h2); }))
        continue;
      for (std::size_t z = slices.first; z <= slices.last; ++z)
      {
        if (!known(halfSquared(rows.nearest, z),
                   [&](double h2) { return painted->KnownPaintedBlock(rows.first, z, c[0], h2); }))
          paintRows(rows, z);
      }
    }
    z0 = slices.last + 1;
  }
}

/** Slices per unit of work when the raster runs on several threads: each unit visits every ball
 * that reaches it (its box computed again), so the units should be few, but enough for the threads
 * to share them out (16 units on a 256^3 grid). */
constexpr std::size_t SlicesPerWorkUnit = 16;
static_assert(SlicesPerWorkUnit % UnpaintedVoxels::SlicesPerTile == 0, "a tile of slices is painted by one thread");

void CheckGrid(const VoxelGrid & grid, const std::vector<std::uint8_t> & inner)
{
  if (inner.size() != grid.NumberOfVoxels())
  {
    throw std::invalid_argument("the inner flags do not match the voxel grid");
  }
  if (grid.size[0] >= std::numeric_limits<std::uint32_t>::max())
  {
    throw std::length_error("the image rows are too long to rasterise the medial balls");
  }
}

/** A ball to paint: its skeleton vertex, and the first and last slice its box reaches. */
struct BallSlices
{
  std::uint32_t v, zLow, zHigh;
};

/** The balls whose centre is an inner voxel (the voxel nearest it), in the skeleton's order, if
 * keep(box) accepts their box. */
template<typename Keep>
std::vector<BallSlices> BallsCentredInside(const VoronoiSkeleton & skeleton,
                                           const VoxelGrid & grid,
                                           const std::vector<std::uint8_t> & inner,
                                           Keep && keep)
{
  std::vector<BallSlices> balls;
  for (std::uint32_t v = 0; v < skeleton.NumberOfVertices(); ++v)
  {
    const BallBox box = BoxOfBall(skeleton, grid, v);
    std::array<std::size_t, 3> home;
    bool inside = true;
    for (int a = 0; a < 3; ++a)
    {
      const double r = std::round(box.c[a]);
      inside = inside && r >= 0 && r < double(grid.size[a]);
      home[a] = inside ? static_cast<std::size_t>(r) : 0;
    }
    if (inside && inner[Offset(grid, home[0], home[1], home[2])] && keep(box))
    {
      balls.push_back({ v, static_cast<std::uint32_t>(box.low[2]), static_cast<std::uint32_t>(box.high[2]) });
    }
  }
  return balls;
}

/** Calls paint(zFirst, zLast) for units of SlicesPerWorkUnit slices that cover the grid, on
 * `threads` threads. Rows of different slices are disjoint, so units may run at once, each with
 * every ball that reaches it, in the same order. */
template<typename F>
void ForEachSliceUnit(const VoxelGrid & grid, unsigned threads, F && paint)
{
  if (threads <= 1)
  {
    paint(std::size_t(0), grid.size[2] - 1);
    return;
  }
  std::atomic<std::size_t> nextUnit{ 0 };
  const std::size_t units = (grid.size[2] + SlicesPerWorkUnit - 1) / SlicesPerWorkUnit;
  std::vector<std::thread> workers;
  for (unsigned t = 0; t < std::min<std::size_t>(threads, units); ++t)
  {
    workers.emplace_back(
      [&]
      {
        for (std::size_t u = nextUnit++; u < units; u = nextUnit++)
        {
          paint(u * SlicesPerWorkUnit, std::min(grid.size[2], (u + 1) * SlicesPerWorkUnit) - 1);
        }
      });
  }
  for (auto & w : workers)
  {
    w.join();
  }
}

/** Calls paintRow(v, y, z, row, x0, x1) for the rows of each ball v of `balls`, in order, in slices
 * zFirst to zLast, but not for rows that `unpainted` (may be null) knows painted already. */
template<typename F>
void ForEachRowOfBalls(const VoronoiSkeleton & skeleton,
                       const VoxelGrid & grid,
                       const std::vector<BallSlices> & balls,
                       const UnpaintedVoxels * unpainted,
                       std::size_t zFirst,
                       std::size_t zLast,
                       F && paintRow)
{
  for (const BallSlices & ball : balls)
  {
    if (ball.zHigh < zFirst || ball.zLow > zLast)
      continue;
    ForEachBallRow(skeleton,
                   grid,
                   ball.v,
                   zFirst,
                   zLast,
                   unpainted,
                   [&](std::size_t y, std::size_t z, std::uint32_t x0, std::uint32_t x1)
                   { paintRow(ball.v, y, z, Offset(grid, 0, y, z), x0, x1); });
  }
}
/** The grid cut in bricks of VoxelsPerBrickSide^3 voxels, to find the balls that reach a voxel of
 * a sparse set (the voxels whose largest ball a pruning took: 7,050 of 16.8 M on bone 256^3) from
 * their boxes, without their rows. */
class LostBricks
{
public:
  /** Small enough that a brick holding one voxel of the set holds few balls that miss it. */
  static constexpr std::size_t VoxelsPerBrickSide = 8;

  explicit LostBricks(const VoxelGrid & grid)
    : m_Grid(grid)
  {
    for (int a = 0; a < 3; ++a)
      m_Size[a] = (grid.size[a] + VoxelsPerBrickSide - 1) / VoxelsPerBrickSide;
  }
  std::size_t Count() const { return m_Size[0] * m_Size[1] * m_Size[2]; }
  /** The brick of voxel o. */
  std::size_t Of(std::size_t o) const
  {
    const std::size_t x = o % m_Grid.size[0], y = o / m_Grid.size[0] % m_Grid.size[1];
    const std::size_t z = o / m_Grid.size[0] / m_Grid.size[1];
    return Brick(x, y, z);
  }
  /** Calls f(brick) for each brick that a ball's box reaches. */
  template<typename F>
  void ForEachIn(const BallBox & box, F && f) const
  {
    const std::size_t n = VoxelsPerBrickSide;
    for (std::size_t z = box.low[2] / n; z <= box.high[2] / n; ++z)
      for (std::size_t y = box.low[1] / n; y <= box.high[1] / n; ++y)
        for (std::size_t x = box.low[0] / n; x <= box.high[0] / n; ++x)
          f(x + m_Size[0] * (y + m_Size[1] * z));
  }

private:
  std::size_t Brick(std::size_t x, std::size_t y, std::size_t z) const
  {
    const std::size_t n = VoxelsPerBrickSide;
    return x / n + m_Size[0] * (y / n + m_Size[1] * (z / n));
  }
  const VoxelGrid & m_Grid;
  std::array<std::size_t, 3> m_Size{};
};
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
  std::vector<BallSlices> small = BallsCentredInside(skeleton, grid, inner, [](const BallBox &) { return true; });
  raster.ballsUsed = small.size();
  const auto isLarge = [&](const BallSlices & b)
  { return skeleton.radii[b.v] >= SkippingBallRadiusInVoxels * smallestSpacing; };
  std::vector<BallSlices> large;
  std::copy_if(small.begin(), small.end(), std::back_inserter(large), isLarge);
  small.erase(std::remove_if(small.begin(), small.end(), isLarge), small.end());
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
            if (d > thickness[o])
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

LargeArray<std::uint8_t> CoveredByKeptBalls(const MedialBallRaster & whole,
                                            const std::vector<std::uint8_t> & kept,
                                            const VoronoiSkeleton & pruned,
                                            const VoxelGrid & grid,
                                            const std::vector<std::uint8_t> & inner,
                                            unsigned threads)
{
  CheckGrid(grid, inner);
  if (whole.covered.size() != grid.NumberOfVoxels() || whole.largestBall.size() != grid.NumberOfVoxels())
  {
    throw std::invalid_argument("the raster does not match the voxel grid");
  }
  if (std::size_t(std::count(kept.begin(), kept.end(), 1)) != pruned.NumberOfVertices())
  {
    throw std::invalid_argument("the kept flags do not match the pruned skeleton");
  }
  // A voxel keeps its cover if its largest ball stayed; the others are to look at again, with the
  // kept balls whose box reaches a brick that holds one of them.
  LargeArray<std::uint8_t> covered(grid.NumberOfVoxels());
  std::vector<std::uint8_t> lost(grid.NumberOfVoxels());
  const LostBricks bricks(grid);
  std::vector<std::uint8_t> lostInBrick(bricks.Count(), 0);
  std::size_t lostVoxels = 0;
  for (std::size_t o = 0; o < covered.size(); ++o)
  {
    const std::uint32_t v = whole.largestBall[o];
    if (v != MedialBallRaster::NoBall && v >= kept.size())
    {
      throw std::invalid_argument("the kept flags do not match the raster's skeleton");
    }
    lost[o] = whole.covered[o] && !kept[v];
    covered[o] = whole.covered[o] && !lost[o];
    if (lost[o])
    {
      ++lostVoxels;
      lostInBrick[bricks.Of(o)] = 1;
    }
  }
  if (lostVoxels == 0)
  {
    return covered;
  }
  UnpaintedVoxels unpainted(grid.size[0], grid.size[1], grid.size[2], lost, true);
  FreeStorage(lost);
  const auto balls =
    BallsCentredInside(pruned,
                       grid,
                       inner,
                       [&](const BallBox & box)
                       {
                         bool reaches = false;
                         bricks.ForEachIn(box, [&](std::size_t b) { reaches = reaches || lostInBrick[b]; });
                         return reaches;
                       });
  ForEachSliceUnit(grid,
                   threads,
                   [&](std::size_t zFirst, std::size_t zLast)
                   {
                     ForEachRowOfBalls(
                       pruned,
                       grid,
                       balls,
                       &unpainted,
                       zFirst,
                       zLast,
                       [&](std::uint32_t, std::size_t y, std::size_t z, std::size_t, std::uint32_t x0, std::uint32_t x1)
                       { unpainted.PaintSpan(y, z, x0, x1, [&](std::size_t o) { covered[o] = 1; }); });
                   });
  return covered;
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
