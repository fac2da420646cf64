#ifndef dcisoUnpaintedVoxels_h
#define dcisoUnpaintedVoxels_h

#include "dcisoLargeArrayAllocator.h"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace dciso
{
/** \brief The voxels of a grid that no ball has painted yet, row by row (x fastest).
 *
 * Two levels:
 * - next[o] for the voxel o at x in its row: x while o is unpainted, else a later x of the row
 *   whose voxels in between are painted (the row's length: none left), a disjoint-set forest per
 *   row. Painting a span then costs the unpainted voxels in it and one lookup, not its length.
 * - per row, one run of voxels known to be painted, and per block of RowsPerBlock rows of a
 *   slice, the run common to all of them. A span inside its row's run needs no lookup in next
 *   (whose rows are a cache miss each), and a ball's rows of one block are skipped together when
 *   its widest span there lies inside the block's run.
 *
 * The skeleton's balls overlap: on a smooth object by most of their volume. A plain fill costs the
 * sum of their volumes (67 s for a 256^3 ellipsoid whose triangulation takes 1.5 s); the forest
 * alone costs a lookup per row they span (10^9 rows on that ellipsoid, 99.9 % of them painted
 * already). (A pyramid of unpainted counts, tried too, was slower: every ball touches the surface,
 * and the voxels just outside it, never painted, sit next to its sphere around each contact point.
 * The runs do not mind them: they only say what is painted.) */
class UnpaintedVoxels
{
public:
  /** Rows in a block: a ball's span in one row of the block is at most its span in the block's
   * row nearest its centre, so one test stands for all of them. Eight rows of a ball of radius 25
   * voxels are within 2 % of its widest row; more rows per block make the blocks' runs narrower
   * near the object's border. */
  static constexpr std::size_t RowsPerBlock = 8;
  /** Slices in a tile: a tile's run is the run common to the blocks of RowsPerBlock rows in these
   * slices, and stands for them as a block stands for its rows. */
  static constexpr std::size_t SlicesPerTile = 8;

  UnpaintedVoxels(std::size_t width, std::size_t height, std::size_t depth)
    : m_Width(static_cast<std::uint32_t>(width))
    , m_Height(height)
    , m_BlocksPerSlice((height + RowsPerBlock - 1) / RowsPerBlock)
    , m_Next(width * height * depth)
    , m_RowRun(height * depth, None)
    , m_BlockRun(m_BlocksPerSlice * depth, None)
    , m_TileRun(m_BlocksPerSlice * ((depth + SlicesPerTile - 1) / SlicesPerTile), None)
    , m_Depth(depth)
  {
    for (std::size_t o = 0; o < m_Next.size(); ++o)
    {
      m_Next[o] = static_cast<std::uint32_t>(o % width);
    }
  }

  /** Only the voxels o whose flag (flags[o] != 0) equals `tracked` are to paint: the others count
   * as painted from the start. */
  UnpaintedVoxels(std::size_t width,
                  std::size_t height,
                  std::size_t depth,
                  const std::vector<std::uint8_t> & flags,
                  bool tracked)
    : UnpaintedVoxels(width, height, depth)
  {
    for (std::size_t r = 0; r < height * depth; ++r)
    {
      InitializeRow(r, flags.data() + r * width, tracked);
    }
    for (std::size_t z = 0; z < depth; ++z)
    {
      for (std::size_t y = 0; y < height; y += RowsPerBlock)
      {
        UpdateBlock(y, z);
      }
    }
  }

  /** Calls paint(offset) once for each unpainted voxel from x0 to x1 (x0 <= x1) of row y of slice
   * z, and marks them painted. */
  template<typename F>
  void PaintSpan(std::size_t y, std::size_t z, std::uint32_t x0, std::uint32_t x1, F && paint)
  {
    auto & run = m_RowRun[y + m_Height * z];
    if (Holds(run, x0, x1))
    {
      return;
    }
    const std::size_t row = std::size_t(m_Width) * (y + m_Height * z);
    for (std::uint32_t x = Find(row, x0); x <= x1 && x < m_Width; x = Find(row, x + 1))
    {
      paint(row + x);
      m_Next[row + x] = x + 1;
    }
    // x0 to x1 is painted now: it joins the run it touches, or replaces a shorter one.
    if (run[0] <= run[1] && x0 <= run[1] + 1 && run[0] <= x1 + 1)
    {
      run = { std::min(run[0], x0), std::max(run[1], x1) };
    }
    else if (run[0] > run[1] || x1 - x0 > run[1] - run[0])
    {
      run = { x0, x1 };
    }
    UpdateBlock(y, z);
  }

  /** True if every voxel of row y of slice z whose centre lies within a half-width h of x = centre
   * (given as h^2, in voxels) is known to be painted; false: they may still be. */
  bool KnownPainted(std::size_t y, std::size_t z, double centre, double halfSquared) const
  {
    return Holds(m_RowRun[y + m_Height * z], centre, halfSquared);
  }

  /** The same for every row of the block of rows that holds row y of slice z. */
  bool KnownPaintedBlock(std::size_t y, std::size_t z, double centre, double halfSquared) const
  {
    return Holds(m_BlockRun[y / RowsPerBlock + m_BlocksPerSlice * z], centre, halfSquared);
  }

  /** The same for every row of the tile that holds row y of slice z. */
  bool KnownPaintedTile(std::size_t y, std::size_t z, double centre, double halfSquared) const
  {
    return Holds(m_TileRun[y / RowsPerBlock + m_BlocksPerSlice * (z / SlicesPerTile)], centre, halfSquared);
  }

private:
  using Run = std::array<std::uint32_t, 2>;
  static constexpr Run None{ 1, 0 };

  static bool Holds(const Run & run, std::uint32_t x0, std::uint32_t x1) { return run[0] <= x0 && x1 <= run[1]; }

  /** The voxels whose centres lie within h of x = centre are x0 = ceil(centre - h) to x1 =
   * floor(centre + h); they lie in the run [a, b] when h < centre - a + 1 and h < b + 1 - centre.
   * Tested on the squares, with a margin far above the rounding of the square root, the division
   * and the ceil that the painting uses: a span tested in the run is in it there too. */
  static bool Holds(const Run & run, double centre, double halfSquared)
  {
    constexpr double margin = 1e-9;
    const double left = centre - double(run[0]) + 1 - margin, right = double(run[1]) + 1 - centre - margin;
    return run[0] <= run[1] && left > 0 && right > 0 && halfSquared < left * left && halfSquared < right * right;
  }

  /** The run common to runs[first], runs[first + stride], ... (count of them). */
  static Run Common(const std::vector<Run> & runs, std::size_t first, std::size_t count, std::size_t stride)
  {
    Run common{ 0, std::numeric_limits<std::uint32_t>::max() };
    for (std::size_t i = 0; i < count; ++i)
    {
      const Run & run = runs[first + i * stride];
      common = { std::max(common[0], run[0]), std::min(common[1], run[1]) };
    }
    return common[0] <= common[1] ? common : None;
  }

  /** The runs of the block and of the tile of row y of slice z, after its row's run changed. */
  void UpdateBlock(std::size_t y, std::size_t z)
  {
    const std::size_t firstRow = y - y % RowsPerBlock, block = y / RowsPerBlock;
    m_BlockRun[block + m_BlocksPerSlice * z] =
      Common(m_RowRun, firstRow + m_Height * z, std::min(RowsPerBlock, m_Height - firstRow), 1);
    const std::size_t firstSlice = z - z % SlicesPerTile;
    m_TileRun[block + m_BlocksPerSlice * (z / SlicesPerTile)] = Common(m_BlockRun,
                                                                       block + m_BlocksPerSlice * firstSlice,
                                                                       std::min(SlicesPerTile, m_Depth - firstSlice),
                                                                       m_BlocksPerSlice);
  }

  /** Row r's forest (each voxel not to paint points at the next one to paint) and, as its run, the
   * longest stretch of voxels not to paint. */
  void InitializeRow(std::size_t r, const std::uint8_t * flags, bool tracked)
  {
    const std::size_t row = r * m_Width;
    std::uint32_t next = m_Width;
    Run & run = m_RowRun[r];
    for (std::uint32_t x = m_Width; x-- > 0;)
    {
      if ((flags[x] != 0) == tracked)
      {
        next = x;
      }
      else if (next - x > (run[0] <= run[1] ? run[1] - run[0] + 1 : 0))
      {
        run = { x, next - 1 };
      }
      m_Next[row + x] = next;
    }
  }

  /** The first unpainted x at or after x in the row (m_Width: none), halving the paths on the way. */
  std::uint32_t Find(std::size_t row, std::uint32_t x)
  {
    std::uint32_t root = x;
    while (root < m_Width && m_Next[row + root] != root)
    {
      root = m_Next[row + root];
    }
    while (x < m_Width && m_Next[row + x] != x)
    {
      const std::uint32_t up = m_Next[row + x];
      m_Next[row + x] = root;
      x = up;
    }
    return root;
  }

  std::uint32_t m_Width;
  std::size_t m_Height, m_BlocksPerSlice;
  LargeArray<std::uint32_t> m_Next;
  /** Per row (y + height z) and per block of rows: the first and last x of a painted run (first >
   * last: none). */
  std::vector<Run> m_RowRun, m_BlockRun, m_TileRun;
  std::size_t m_Depth;
};
} // namespace dciso

#endif
