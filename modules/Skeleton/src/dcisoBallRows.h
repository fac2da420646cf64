#ifndef dcisoBallRows_h
#define dcisoBallRows_h

#include "dcisoMedialBalls.h"
#include "dcisoUnpaintedVoxels.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <thread>
#include <vector>

/** \file The rows of voxels that the skeleton's balls cover, ball by ball and slice by slice: what
 * the thickness raster (dcisoMedialBalls.cxx) and the reconstruction after a pruning
 * (dcisoKeptBalls.cxx) both paint with. */
namespace dciso::ballrows
{
inline std::size_t Offset(const VoxelGrid & grid, std::size_t x, std::size_t y, std::size_t z)
{
  return x + grid.size[0] * (y + grid.size[1] * z);
}

/** Ball v in index space: its centre, and the box of voxels its extent reaches. */
struct BallBox
{
  std::array<double, 3> c;
  std::array<std::size_t, 3> low, high;
};

inline BallBox BoxOfBall(const VoronoiSkeleton & skeleton, const VoxelGrid & grid, std::uint32_t v)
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

/** The first and last of the rows (or slices) first to last that lie in the aligned group of
 * `count` holding `first`; and the one nearest to the ball's centre among them, from the centre
 * rounded (`rounded`, clamped: the nearest of any range of whole numbers). */
struct Stretch
{
  std::size_t first, last, nearest;
};
inline Stretch StretchFrom(std::size_t first, std::size_t last, std::size_t count, long rounded)
{
  Stretch s;
  s.first = first;
  s.last = std::min(last, first - first % count + count - 1);
  s.nearest = static_cast<std::size_t>(std::clamp(rounded, long(s.first), long(s.last)));
  return s;
}

/** A ball's rows in one tile are tested all at once (UnpaintedVoxels::RowsThatMayNeedPainting)
 * when they are at least this many, else one by one: the test of 64 rows costs about as much as 8
 * tests of one row (28 ns against 4 ns each, ellipsoid 256^3). */
constexpr std::size_t ScreenedRowsAtLeast = 16;

/** A ball's tiles of one slice of tiles are tested all at once against their common runs
 * (UnpaintedVoxels::TilesThatMayNeedRows) when they are at least this many, else one by one. */
constexpr std::size_t TilesAtOnceAtLeast = 4;

/** The squared distances from a ball's centre to the rows (dy2) and slices (dz2) of the tiles its
 * box reaches, in voxels of x (see UnpaintedVoxels::TileBall). Kept from ball to ball, so that
 * their storage is reused. */
struct BallDistances
{
  std::vector<double> dy2, dz2;
  /** Per block of rows: the distance to its row nearest the centre; and that plus the distance to
   * the slice nearest the centre in the tiles of one slice of tiles. */
  std::vector<double> nearestRow, nearest;
};

/** Calls f(y, z, x0, x1) for each row y of voxels, in slices zFirst to zLast, whose centres from x0
 * to x1 lie in ball v, unless `painted` (may be null) knows them all painted already. It asks per
 * tile of rows and slices: first with the ball's span in the tile's row nearest the centre, which
 * holds the span of every other row there (rounding is monotone, so this holds in floating point
 * too), against the run common to the tile's rows; then, if that does not settle the tile, with
 * all its rows at once (UnpaintedVoxels::RowsThatMayNeedPainting); then row by row, for the rows
 * that leaves. The tests compare squared half-widths, without the square root. The order of the
 * rows does not matter: one ball paints one value. */
template<typename F>
void ForEachBallRow(const VoronoiSkeleton & skeleton,
                    const VoxelGrid & grid,
                    std::uint32_t v,
                    std::size_t zFirst,
                    std::size_t zLast,
                    const UnpaintedVoxels * painted,
                    BallDistances & d,
                    F && f)
{
  using U = UnpaintedVoxels;
  const auto & spacing = grid.geometry.Spacing();
  const double r = skeleton.radii[v], r2 = r * r, xScale = 1 / (spacing[0] * spacing[0]);
  const BallBox box = BoxOfBall(skeleton, grid, v);
  const auto & c = box.c;
  const std::size_t zLow = std::max(box.low[2], zFirst), zHigh = std::min(box.high[2], zLast);
  if (zLow > zHigh || box.low[1] > box.high[1])
    return; // no row of the ball's reaches a voxel centre here
  // The squared physical distances from the centre to row y and slice z, and the squared
  // half-width in x of the ball's disc in row y of slice z (physical; negative outside the ball).
  auto dy2 = [&](std::size_t y) { return (double(y) - c[1]) * spacing[1] * ((double(y) - c[1]) * spacing[1]); };
  auto dz2 = [&](std::size_t z) { return (double(z) - c[2]) * spacing[2] * ((double(z) - c[2]) * spacing[2]); };
  auto halfSquared = [&](std::size_t y, std::size_t z) { return r2 - dz2(z) - dy2(y); };
  auto paintRow = [&](std::size_t y, std::size_t z)
  {
    const double rest = halfSquared(y, z);
    if (rest < 0 || (painted && painted->KnownPainted(y, z, c[0], rest * xScale)))
      return;
    // The row's voxels inside the ball, from the half-width in x.
    const double half = std::sqrt(rest) / spacing[0];
    const double x0 = std::max(double(box.low[0]), std::ceil(c[0] - half));
    const double x1 = std::min(double(box.high[0]), std::floor(c[0] + half));
    if (x0 <= x1)
      f(y, z, static_cast<std::uint32_t>(x0), static_cast<std::uint32_t>(x1));
  };
  // The distances to the rows and slices of every tile the box reaches, from its first tile's
  // first row and slice, in voxels of x, for the tests of many rows or tiles at once: counted at
  // the first such test (a small ball never needs one).
  const std::size_t yTile = box.low[1] - box.low[1] % U::RowsPerBlock, zTile = zLow - zLow % U::SlicesPerTile;
  U::TileBall ball{ c[0], r2 * xScale, -1, xScale };
  auto countDistances = [&]
  {
    if (ball.largestDistance >= 0)
      return;
    d.dy2.resize(box.high[1] - yTile + U::RowsPerBlock);
    d.dz2.resize(zHigh - zTile + U::SlicesPerTile);
    for (std::size_t i = 0; i < d.dy2.size(); ++i)
      d.dy2[i] = dy2(yTile + i) * xScale;
    for (std::size_t j = 0; j < d.dz2.size(); ++j)
      d.dz2[j] = dz2(zTile + j) * xScale;
    ball.largestDistance =
      *std::max_element(d.dy2.begin(), d.dy2.end()) + *std::max_element(d.dz2.begin(), d.dz2.end());
  };
  // A tile whose common run did not settle it: its rows all at once, then the rows that leaves,
  // each on its own; or, if the ball has few rows there, each on its own at once.
  auto settleTile = [&](const Stretch & rows, const Stretch & slices)
  {
    if (!painted || (rows.last - rows.first + 1) * (slices.last - slices.first + 1) < ScreenedRowsAtLeast)
    {
      for (std::size_t z = slices.first; z <= slices.last; ++z)
        for (std::size_t y = rows.first; y <= rows.last; ++y)
          paintRow(y, z);
      return;
    }
    countDistances();
    const std::size_t yt = rows.first - rows.first % U::RowsPerBlock,
                      zt = slices.first - slices.first % U::SlicesPerTile;
    const std::uint64_t unsettled =
      painted->RowsThatMayNeedPainting(yt, zt, ball, d.dy2.data() + (yt - yTile), d.dz2.data() + (zt - zTile));
    for (std::uint64_t left = unsettled; left != 0; left &= left - 1)
    {
      const auto k = static_cast<std::size_t>(__builtin_ctzll(left));
      const std::size_t y = yt + k % U::RowsPerBlock, z = zt + k / U::RowsPerBlock;
      if (y >= rows.first && y <= rows.last && z >= slices.first && z <= slices.last)
        paintRow(y, z);
    }
  };
  const long yRounded = std::lround(c[1]), zRounded = std::lround(c[2]);
  const std::size_t blocks = (box.high[1] - yTile) / U::RowsPerBlock + 1;
  const bool manyTiles = painted && blocks >= TilesAtOnceAtLeast;
  if (manyTiles)
  {
    // The distance to each block's row nearest the centre, for the tests of a row of tiles.
    countDistances();
    d.nearestRow.resize(blocks);
    for (std::size_t j = 0; j < blocks; ++j)
    {
      const Stretch rows =
        StretchFrom(std::max(box.low[1], yTile + j * U::RowsPerBlock), box.high[1], U::RowsPerBlock, yRounded);
      d.nearestRow[j] = d.dy2[rows.nearest - yTile];
    }
    d.nearest.resize(blocks);
  }
  for (std::size_t z0 = zLow; z0 <= zHigh;)
  {
    const Stretch slices = StretchFrom(z0, zHigh, U::SlicesPerTile, zRounded);
    z0 = slices.last + 1;
    if (manyTiles)
    {
      // The tiles of this row of tiles that their common runs leave, tested all at once.
      const double toSlice = d.dz2[slices.nearest - zTile];
      for (std::size_t j = 0; j < blocks; ++j)
        d.nearest[j] = d.nearestRow[j] + toSlice;
      for (std::size_t j0 = 0; j0 < blocks; j0 += 64)
      {
        const std::size_t count = std::min<std::size_t>(64, blocks - j0);
        const std::uint64_t unsettled =
          painted->TilesThatMayNeedRows(yTile + j0 * U::RowsPerBlock, slices.first, count, ball, d.nearest.data() + j0);
        for (std::uint64_t left = unsettled; left != 0; left &= left - 1)
        {
          const auto j = j0 + static_cast<std::size_t>(__builtin_ctzll(left));
          settleTile(
            StretchFrom(std::max(box.low[1], yTile + j * U::RowsPerBlock), box.high[1], U::RowsPerBlock, yRounded),
            slices);
        }
      }
      continue;
    }
    for (std::size_t y0 = box.low[1]; y0 <= box.high[1];)
    {
      const Stretch rows = StretchFrom(y0, box.high[1], U::RowsPerBlock, yRounded);
      y0 = rows.last + 1;
      const double rest = halfSquared(rows.nearest, slices.nearest);
      if (rest < 0 || (painted && painted->KnownPaintedTile(rows.first, slices.first, c[0], rest * xScale)))
        continue;
      settleTile(rows, slices);
    }
  }
}

/** Slices per unit of work when the raster runs on several threads: each unit visits every ball
 * that reaches it (its box computed again), so the units should be few, but enough for the threads
 * to share them out (16 units on a 256^3 grid). */
constexpr std::size_t SlicesPerWorkUnit = 16;
static_assert(SlicesPerWorkUnit % UnpaintedVoxels::SlicesPerTile == 0, "a tile of slices is painted by one thread");

inline void CheckGrid(const VoxelGrid & grid, const std::vector<std::uint8_t> & inner)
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
  BallDistances distances;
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
                   distances,
                   [&](std::size_t y, std::size_t z, std::uint32_t x0, std::uint32_t x1)
                   { paintRow(ball.v, y, z, Offset(grid, 0, y, z), x0, x1); });
  }
}
} // namespace dciso::ballrows

#endif
