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

/** One ball v's rows, tile by tile: Run() calls f(y, z, x0, x1) for each row y of voxels, in
 * slices zFirst to zLast, whose centres from x0 to x1 lie in ball v, unless `painted` (may be null)
 * knows them all painted already. It asks per tile of rows and slices: first with the ball's span
 * in the tile's row nearest the centre, which holds the span of every other row there (rounding is
 * monotone, so this holds in floating point too), against the run common to the tile's rows (for
 * a ball spanning TilesAtOnceAtLeast blocks, a row of tiles at once:
 * UnpaintedVoxels::TilesThatMayNeedRows); then, if that does not settle the tile, with all its
 * rows at once (UnpaintedVoxels::RowsThatMayNeedPainting); then row by row, for the rows that
 * leaves. The tests compare squared half-widths, without the square root. The order of the rows
 * does not matter: one ball paints one value. */
template<typename F>
class BallTiles
{
public:
  using U = UnpaintedVoxels;

  BallTiles(const VoronoiSkeleton & skeleton,
            const VoxelGrid & grid,
            std::uint32_t v,
            std::size_t zFirst,
            std::size_t zLast,
            const UnpaintedVoxels * painted,
            BallDistances & d,
            F & f)
    : m_Spacing(grid.geometry.Spacing())
    , m_R2(skeleton.radii[v] * skeleton.radii[v])
    , m_XScale(1 / (m_Spacing[0] * m_Spacing[0]))
    , m_Box(BoxOfBall(skeleton, grid, v))
    , m_ZLow(std::max(m_Box.low[2], zFirst))
    , m_ZHigh(std::min(m_Box.high[2], zLast))
    , m_YTile(m_Box.low[1] - m_Box.low[1] % U::RowsPerBlock)
    , m_ZTile(m_ZLow - m_ZLow % U::SlicesPerTile)
    , m_YRounded(std::lround(m_Box.c[1]))
    , m_ZRounded(std::lround(m_Box.c[2]))
    , m_Painted(painted)
    , m_D(d)
    , m_F(f)
    , m_Ball{ m_Box.c[0], m_R2 * m_XScale, -1, m_XScale }
  {
  }

  void Run()
  {
    if (m_ZLow > m_ZHigh || m_Box.low[1] > m_Box.high[1])
      return; // no row of the ball's reaches a voxel centre here
    const std::size_t blocks = (m_Box.high[1] - m_YTile) / U::RowsPerBlock + 1;
    const bool rowsOfTiles = m_Painted && blocks >= TilesAtOnceAtLeast;
    if (rowsOfTiles)
      CountNearestRows(blocks);
    for (std::size_t z0 = m_ZLow; z0 <= m_ZHigh;)
    {
      const Stretch slices = StretchFrom(z0, m_ZHigh, U::SlicesPerTile, m_ZRounded);
      z0 = slices.last + 1;
      if (rowsOfTiles)
        AskRowOfTiles(slices, blocks);
      else
        AskTilesOneByOne(slices);
    }
  }

private:
  /** The squared physical distances from the centre to row y and slice z, and the squared
   * half-width in x of the ball's disc in row y of slice z (physical; negative outside the ball). */
  double DistanceToRow(std::size_t y) const
  {
    return (double(y) - m_Box.c[1]) * m_Spacing[1] * ((double(y) - m_Box.c[1]) * m_Spacing[1]);
  }
  double DistanceToSlice(std::size_t z) const
  {
    return (double(z) - m_Box.c[2]) * m_Spacing[2] * ((double(z) - m_Box.c[2]) * m_Spacing[2]);
  }
  double HalfSquared(std::size_t y, std::size_t z) const { return m_R2 - DistanceToSlice(z) - DistanceToRow(y); }

  /** The rows of the tile's block j (from the first tile's), cut to the box. */
  Stretch Block(std::size_t j) const
  {
    return StretchFrom(
      std::max(m_Box.low[1], m_YTile + j * U::RowsPerBlock), m_Box.high[1], U::RowsPerBlock, m_YRounded);
  }

  void PaintRow(std::size_t y, std::size_t z)
  {
    const double rest = HalfSquared(y, z);
    const auto & c = m_Box.c;
    if (rest < 0 || (m_Painted && m_Painted->KnownPainted(y, z, c[0], rest * m_XScale)))
      return;
    // The row's voxels inside the ball, from the half-width in x.
    const double half = std::sqrt(rest) / m_Spacing[0];
    const double x0 = std::max(double(m_Box.low[0]), std::ceil(c[0] - half));
    const double x1 = std::min(double(m_Box.high[0]), std::floor(c[0] + half));
    if (x0 <= x1)
      m_F(y, z, static_cast<std::uint32_t>(x0), static_cast<std::uint32_t>(x1));
  }

  /** The distances to the rows and slices of every tile the box reaches, from its first tile's
   * first row and slice, in voxels of x, for the tests of many rows or tiles at once: counted at
   * the first such test (a small ball never needs one). */
  void CountDistances()
  {
    if (m_Ball.largestDistance >= 0)
      return;
    m_D.dy2.resize(m_Box.high[1] - m_YTile + U::RowsPerBlock);
    m_D.dz2.resize(m_ZHigh - m_ZTile + U::SlicesPerTile);
    for (std::size_t i = 0; i < m_D.dy2.size(); ++i)
      m_D.dy2[i] = DistanceToRow(m_YTile + i) * m_XScale;
    for (std::size_t j = 0; j < m_D.dz2.size(); ++j)
      m_D.dz2[j] = DistanceToSlice(m_ZTile + j) * m_XScale;
    m_Ball.largestDistance =
      *std::max_element(m_D.dy2.begin(), m_D.dy2.end()) + *std::max_element(m_D.dz2.begin(), m_D.dz2.end());
  }

  /** The distance to each block's row nearest the centre, for the tests of a row of tiles. */
  void CountNearestRows(std::size_t blocks)
  {
    CountDistances();
    m_D.nearestRow.resize(blocks);
    for (std::size_t j = 0; j < blocks; ++j)
      m_D.nearestRow[j] = m_D.dy2[Block(j).nearest - m_YTile];
    m_D.nearest.resize(blocks);
  }

  /** Question 1 for each tile of these slices: the widest span against the tile's common run. */
  void AskTilesOneByOne(const Stretch & slices)
  {
    for (std::size_t y0 = m_Box.low[1]; y0 <= m_Box.high[1];)
    {
      const Stretch rows = StretchFrom(y0, m_Box.high[1], U::RowsPerBlock, m_YRounded);
      y0 = rows.last + 1;
      const double rest = HalfSquared(rows.nearest, slices.nearest);
      if (rest < 0 || (m_Painted && m_Painted->KnownPaintedTile(rows.first, slices.first, m_Box.c[0], rest * m_XScale)))
        continue;
      SettleTile(rows, slices);
    }
  }

  /** Question 1 for the whole row of tiles of these slices at once. */
  void AskRowOfTiles(const Stretch & slices, std::size_t blocks)
  {
    const double toSlice = m_D.dz2[slices.nearest - m_ZTile];
    for (std::size_t j = 0; j < blocks; ++j)
      m_D.nearest[j] = m_D.nearestRow[j] + toSlice;
    for (std::size_t j0 = 0; j0 < blocks; j0 += 64)
    {
      const std::size_t count = std::min<std::size_t>(64, blocks - j0);
      const std::uint64_t unsettled = m_Painted->TilesThatMayNeedRows(
        m_YTile + j0 * U::RowsPerBlock, slices.first, count, m_Ball, m_D.nearest.data() + j0);
      for (std::uint64_t left = unsettled; left != 0; left &= left - 1)
        SettleTile(Block(j0 + static_cast<std::size_t>(__builtin_ctzll(left))), slices);
    }
  }

  /** A tile that question 1 did not settle: question 2 (its rows all at once), then the row test
   * for the rows that leaves; or, if the ball has few rows there, the row test for each at once. */
  void SettleTile(const Stretch & rows, const Stretch & slices)
  {
    if (!m_Painted || (rows.last - rows.first + 1) * (slices.last - slices.first + 1) < ScreenedRowsAtLeast)
    {
      for (std::size_t z = slices.first; z <= slices.last; ++z)
        for (std::size_t y = rows.first; y <= rows.last; ++y)
          PaintRow(y, z);
      return;
    }
    CountDistances();
    const std::size_t yt = rows.first - rows.first % U::RowsPerBlock,
                      zt = slices.first - slices.first % U::SlicesPerTile;
    const std::uint64_t unsettled = m_Painted->RowsThatMayNeedPainting(
      yt, zt, m_Ball, m_D.dy2.data() + (yt - m_YTile), m_D.dz2.data() + (zt - m_ZTile));
    for (std::uint64_t left = unsettled; left != 0; left &= left - 1)
    {
      const auto k = static_cast<std::size_t>(__builtin_ctzll(left));
      const std::size_t y = yt + k % U::RowsPerBlock, z = zt + k / U::RowsPerBlock;
      if (y >= rows.first && y <= rows.last && z >= slices.first && z <= slices.last)
        PaintRow(y, z);
    }
  }

  const std::array<double, 3> & m_Spacing;
  const double m_R2, m_XScale;
  const BallBox m_Box;
  const std::size_t m_ZLow, m_ZHigh, m_YTile, m_ZTile;
  const long m_YRounded, m_ZRounded;
  const UnpaintedVoxels * m_Painted;
  BallDistances & m_D;
  F & m_F;
  U::TileBall m_Ball;
};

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
    auto paint = [&](std::size_t y, std::size_t z, std::uint32_t x0, std::uint32_t x1)
    { paintRow(ball.v, y, z, Offset(grid, 0, y, z), x0, x1); };
    BallTiles<decltype(paint)>(skeleton, grid, ball.v, zFirst, zLast, unpainted, distances, paint).Run();
  }
}
} // namespace dciso::ballrows

#endif
