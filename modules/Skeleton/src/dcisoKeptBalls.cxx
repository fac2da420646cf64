#include "dcisoBallRows.h"

#include <algorithm>
#include <stdexcept>

namespace dciso
{
using namespace ballrows;

namespace
{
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
    if ((whole.covered[o] != 0) != (v != MedialBallRaster::NoBall))
    {
      throw std::invalid_argument("the raster's cover and its largest balls disagree");
    }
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

} // namespace dciso
