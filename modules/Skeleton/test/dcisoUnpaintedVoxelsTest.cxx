// The screen of a tile's rows (UnpaintedVoxels::RowsThatMayNeedPainting), against the painting it
// stands for. A row whose bit is clear must be a row where the rasterisation would paint nothing:
// the ball's span there, [ceil(c - h), floor(c + h)] with h the half-width computed in double
// precision as the rasterisation computes it, lies in the row's painted run (or the ball misses
// the row). The balls are placed so that many spans end within 1e-7 to 1e-2 voxels of a run's end,
// on both sides, at x near 300 where a float resolves 3e-5: without its margins the screen, which
// works in single precision, clears rows that still have voxels to paint.
#include "dcisoUnpaintedVoxels.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <ostream>
#include <random>
#include <vector>

namespace
{
using dciso::UnpaintedVoxels;

constexpr std::size_t Width = 320, Height = 20, Depth = 19; // partial tiles in y and z
const std::array<double, 3> Spacing{ 0.7, 1.0, 1.6 };
const double xScale = 1 / (Spacing[0] * Spacing[0]);
/** How far beyond (or, negative, inside) a run's end + 1 the balls' spans end, in voxels. */
const std::array<double, 8> ends{ -1e-2, -1e-3, -1e-5, -1e-7, 1e-7, 1e-5, 1e-3, 1e-2 };

struct Runs
{
  UnpaintedVoxels voxels{ Width, Height, Depth };
  std::vector<std::array<long, 2>> run = std::vector<std::array<long, 2>>(Height * Depth, { 1, 0 });

  /** A random run in each row but some; or, `perTile`, one random run shared by a tile's rows. */
  Runs(std::mt19937 & random, bool perTile)
  {
    std::uniform_int_distribution<long> x(0, Width - 1);
    std::vector<std::array<long, 2>> tileRun(Height * Depth);
    for (auto & t : tileRun)
    {
      t = { x(random), x(random) };
      if (t[0] > t[1])
        std::swap(t[0], t[1]);
    }
    for (std::size_t z = 0; z < Depth; ++z)
    {
      for (std::size_t y = 0; y < Height; ++y)
      {
        if (!perTile && (y + 3 * z) % 7 == 0)
          continue; // a row without a run
        long a = x(random), b = x(random);
        if (perTile)
        {
          const std::size_t tile = y / UnpaintedVoxels::RowsPerBlock + Height * (z / UnpaintedVoxels::SlicesPerTile);
          a = tileRun[tile][0];
          b = tileRun[tile][1];
        }
        if (a > b)
          std::swap(a, b);
        voxels.PaintSpan(y, z, std::uint32_t(a), std::uint32_t(b), [](std::size_t) {});
        run[y + Height * z] = { a, b };
      }
    }
  }
};

/** Would the rasterisation paint a voxel of row (y, z) for the ball (c, r)? */
bool PaintsInRow(const std::array<long, 2> & run,
                 const std::array<double, 3> & c,
                 double r,
                 std::size_t y,
                 std::size_t z)
{
  const double dy = (double(y) - c[1]) * Spacing[1], dz = (double(z) - c[2]) * Spacing[2];
  const double rest = r * r - dz * dz - dy * dy;
  if (rest < 0)
    return false;
  const double half = std::sqrt(rest) / Spacing[0];
  const double x0 = std::max(0.0, std::ceil(c[0] - half)), x1 = std::min(double(Width - 1), std::floor(c[0] + half));
  return x0 <= x1 && (run[0] > run[1] || x0 < double(run[0]) || x1 > double(run[1]));
}
/** What a test cleared and kept, and how much of what it kept had nothing to paint. */
struct Tally
{
  std::size_t cleared = 0, kept = 0, keptButNothingToPaint = 0;

  /** Counts one row or tile; false if it was cleared with voxels to paint. */
  bool Count(bool clear, bool paints)
  {
    cleared += clear;
    kept += !clear;
    keptButNothingToPaint += !clear && !paints;
    return !(clear && paints);
  }

  /** The share of what had nothing to paint that was cleared. */
  double ClearedShare() const { return double(cleared) / double(cleared + keptButNothingToPaint); }
};

std::ostream & operator<<(std::ostream & out, const Tally & t)
{
  return out << t.cleared << " cleared, " << t.keptButNothingToPaint << " kept with nothing to paint, " << t.kept
             << " kept";
}
} // namespace

TEST(UnpaintedVoxels, ClearsOnlyRowsOfATileWhereTheBallHasNothingLeftToPaint)
{
  std::mt19937 random(5);
  const Runs runs(random, false);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Tally tally;
  for (int b = 0; b < 20000; ++b)
  {
    // A row with a run, and a ball whose span in it ends just inside or outside the run's end + 1.
    const std::size_t y = std::size_t(unit(random) * Height), z = std::size_t(unit(random) * Depth);
    const auto & run = runs.run[y + Height * z];
    std::array<double, 3> c{ 0, double(y) + unit(random) * 6 - 3, double(z) + unit(random) * 4 - 2 };
    double half = 1 + 40 * unit(random);
    if (run[0] <= run[1])
    {
      const bool right = b % 2 == 0;
      const double end = right ? double(run[1]) + 1 : double(run[0]) - 1;
      const double over = ends[std::size_t(b / 2) % ends.size()];
      c[0] = right ? end + over - half : end - over + half;
    }
    else
    {
      c[0] = unit(random) * Width;
    }
    const double dy = (double(y) - c[1]) * Spacing[1], dz = (double(z) - c[2]) * Spacing[2];
    const double r = std::sqrt(half * half * Spacing[0] * Spacing[0] + dy * dy + dz * dz);

    const std::size_t yt = y - y % UnpaintedVoxels::RowsPerBlock, zt = z - z % UnpaintedVoxels::SlicesPerTile;
    std::array<double, UnpaintedVoxels::RowsPerBlock> dy2;
    std::array<double, UnpaintedVoxels::SlicesPerTile> dz2;
    for (std::size_t i = 0; i < dy2.size(); ++i)
      dy2[i] = std::pow((double(yt + i) - c[1]) * Spacing[1], 2) * xScale;
    for (std::size_t j = 0; j < dz2.size(); ++j)
      dz2[j] = std::pow((double(zt + j) - c[2]) * Spacing[2], 2) * xScale;
    const UnpaintedVoxels::TileBall ball{ c[0],
                                          r * r * xScale,
                                          *std::max_element(dy2.begin(), dy2.end()) +
                                            *std::max_element(dz2.begin(), dz2.end()),
                                          xScale };
    const std::uint64_t mask = runs.voxels.RowsThatMayNeedPainting(yt, zt, ball, dy2.data(), dz2.data());
    for (std::size_t k = 0; k < UnpaintedVoxels::RowsPerTile; ++k)
    {
      const std::size_t yk = yt + k % UnpaintedVoxels::RowsPerBlock, zk = zt + k / UnpaintedVoxels::RowsPerBlock;
      if (yk >= Height || zk >= Depth)
      {
        continue;
      }
      ASSERT_TRUE(tally.Count(((mask >> k) & 1) == 0, PaintsInRow(runs.run[yk + Height * zk], c, r, yk, zk)))
        << "ball " << b << " row " << yk << " slice " << zk << ": cleared, with voxels to paint";
    }
  }
  // It also clears most of the rows with nothing to paint: it keeps only those within its margins.
  EXPECT_GT(tally.ClearedShare(), 0.9) << tally;
}

// The test of a row of tiles at once against their common runs (TilesThatMayNeedRows): a tile whose
// bit is clear must hold no row where the ball has voxels to paint. The rows of a tile share one
// run, so that its common run is each row's, and the balls' spans in their nearest row to the
// centre end just inside or outside it, as above. Without its margins the test clears tiles that
// still have voxels to paint.
TEST(UnpaintedVoxels, ClearsOnlyTilesWhereTheBallHasNothingLeftToPaint)
{
  std::mt19937 random(6);
  const Runs runs(random, true);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  constexpr std::size_t B = UnpaintedVoxels::RowsPerBlock, S = UnpaintedVoxels::SlicesPerTile;
  const std::size_t blocks = (Height + B - 1) / B;
  Tally tally;
  std::size_t wellInside = 0, wellInsideCleared = 0;
  for (int b = 0; b < 20000; ++b)
  {
    // The tiles of one slice of tiles; the common run of one of them, and a ball whose span in its
    // row nearest the ball ends near that run's end.
    const std::size_t zt = std::size_t(unit(random) * Depth) / S * S, yt = std::size_t(unit(random) * blocks) * B;
    std::array<long, 2> common{ 0, long(Width) };
    for (std::size_t z = zt; z < std::min(Depth, zt + S); ++z)
      for (std::size_t y = yt; y < std::min(Height, yt + B); ++y)
        common = { std::max(common[0], runs.run[y + Height * z][0]), std::min(common[1], runs.run[y + Height * z][1]) };
    std::array<double, 3> c{ 0, double(yt) + unit(random) * 12 - 2, double(zt) + unit(random) * 10 - 1 };
    const double half = 1 + 40 * unit(random);
    if (common[0] <= common[1])
    {
      const bool right = b % 2 == 0;
      const double over = ends[std::size_t(b / 2) % ends.size()];
      c[0] = right ? double(common[1]) + 1 + over - half : double(common[0]) - 1 - over + half;
    }
    else
    {
      c[0] = unit(random) * Width;
    }
    // The radius, from the half-width in the tile's row and slice nearest the centre.
    auto nearestOf = [](double centre, std::size_t first, std::size_t last)
    { return std::clamp(std::lround(centre), long(first), long(last)); };
    const std::size_t lastSlice = std::min(Depth, zt + S) - 1;
    const long zn = nearestOf(c[2], zt, lastSlice), yn = nearestOf(c[1], yt, std::min(Height, yt + B) - 1);
    const double dyn = (double(yn) - c[1]) * Spacing[1], dzn = (double(zn) - c[2]) * Spacing[2];
    const double r = std::sqrt(half * half * Spacing[0] * Spacing[0] + dyn * dyn + dzn * dzn);

    std::vector<double> nearest(blocks);
    double largest = 0;
    for (std::size_t j = 0; j < blocks; ++j)
    {
      const long y = nearestOf(c[1], j * B, std::min(Height, j * B + B) - 1);
      nearest[j] = (std::pow((double(y) - c[1]) * Spacing[1], 2) + std::pow(dzn, 2)) * xScale;
      largest = std::max(largest, nearest[j]);
    }
    const UnpaintedVoxels::TileBall ball{ c[0], r * r * xScale, largest, xScale };
    const std::uint64_t mask = runs.voxels.TilesThatMayNeedRows(0, zt, blocks, ball, nearest.data());
    // A span 1e-2 inside the common run is 6 times the margins here (2^-18 of the centre's x plus
    // the width, 1.6e-3 voxels at x = 100): its tile is cleared, unless it sticks out on the other
    // side.
    const double shorter = common[1] - common[0] + 2 - 2 * half;
    if (common[0] <= common[1] && ends[std::size_t(b / 2) % ends.size()] == -1e-2 && shorter > 0.1)
    {
      ++wellInside;
      wellInsideCleared += ((mask >> (yt / B)) & 1) == 0;
    }
    for (std::size_t j = 0; j < blocks; ++j)
    {
      bool paints = false;
      for (std::size_t z = zt; z <= lastSlice; ++z)
        for (std::size_t y = j * B; y < std::min(Height, j * B + B); ++y)
          paints = paints || PaintsInRow(runs.run[y + Height * z], c, r, y, z);
      ASSERT_TRUE(tally.Count(((mask >> j) & 1) == 0, paints))
        << "ball " << b << " tile " << j << " of slice " << zt << ": cleared, with rows to paint";
    }
  }
  // It clears each tile where the ball's span is well inside, and most of those with nothing to
  // paint (not those within its margins, nor where the span in the row nearest the centre ends
  // beyond the common run and the others' do not).
  EXPECT_GT(wellInside, std::size_t(1000));
  EXPECT_EQ(wellInsideCleared, wellInside);
  EXPECT_GT(tally.ClearedShare(), 0.6) << tally;
}
