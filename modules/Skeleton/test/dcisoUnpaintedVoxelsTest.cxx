// The screen of a tile's rows (UnpaintedVoxels::RowsThatMayNeedPainting), against the painting it
// stands for. A row whose bit is clear must be a row where the rasterisation would paint nothing:
// the ball's span there, [ceil(c - h), floor(c + h)] with h the half-width computed in double
// precision as the rasterisation computes it, lies in the row's painted run (or the ball misses
// the row). The balls are placed so that many spans end within 1e-7 to 1e-3 voxels of a run's end,
// on both sides, at x near 300 where a float resolves 3e-5: without its margins the screen, which
// works in single precision, clears rows that still have voxels to paint.
#include "dcisoUnpaintedVoxels.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

namespace
{
using dciso::UnpaintedVoxels;

constexpr std::size_t Width = 320, Height = 20, Depth = 19; // partial tiles in y and z
const std::array<double, 3> Spacing{ 0.7, 1.0, 1.6 };

struct Runs
{
  UnpaintedVoxels voxels{ Width, Height, Depth };
  std::vector<std::array<long, 2>> run = std::vector<std::array<long, 2>>(Height * Depth, { 1, 0 });

  explicit Runs(std::mt19937 & random)
  {
    std::uniform_int_distribution<long> x(0, Width - 1);
    for (std::size_t z = 0; z < Depth; ++z)
    {
      for (std::size_t y = 0; y < Height; ++y)
      {
        if ((y + 3 * z) % 7 == 0)
          continue; // a row without a run
        long a = x(random), b = x(random);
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
} // namespace

TEST(UnpaintedVoxels, ClearsOnlyRowsOfATileWhereTheBallHasNothingLeftToPaint)
{
  std::mt19937 random(5);
  const Runs runs(random);
  const double xScale = 1 / (Spacing[0] * Spacing[0]);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::array<double, 6> ends{ -1e-3, -1e-5, -1e-7, 1e-7, 1e-5, 1e-3 };
  std::size_t cleared = 0, kept = 0, keptButNothingToPaint = 0;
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
      const bool paints = PaintsInRow(runs.run[yk + Height * zk], c, r, yk, zk);
      if (((mask >> k) & 1) == 0)
      {
        ++cleared;
        ASSERT_FALSE(paints) << "ball " << b << " row " << yk << " slice " << zk << ": cleared, with voxels to paint";
      }
      else
      {
        ++kept;
        keptButNothingToPaint += !paints;
      }
    }
  }
  // It also clears most of the rows with nothing to paint: it keeps only those within its margins.
  EXPECT_GT(double(cleared), 0.9 * double(cleared + keptButNothingToPaint))
    << cleared << " cleared, " << keptButNothingToPaint << " kept with nothing to paint, " << kept << " kept";
}
