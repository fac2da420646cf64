#ifndef dcisoUnpaintedVoxels_h
#define dcisoUnpaintedVoxels_h

#include "dcisoLargeArrayAllocator.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

/** The tests of many rows or tiles at once (RowsThatMayNeedPainting, TilesThatMayNeedRows) are
 * built twice on x86-64 with glibc, for AVX2 (eight floats to an instruction) and for the baseline
 * (four, SSE2), and the loader picks one for the processor it runs on (an ifunc). Elsewhere (ARM's
 * NEON has four lanes as its baseline) they are built once. */
#if defined(__x86_64__) && defined(__GLIBC__) && (defined(__GNUC__) || defined(__clang__))
#define DCISO_WIDEST_VECTORS __attribute__((target_clones("avx2", "default")))
#else
#define DCISO_WIDEST_VECTORS
#endif

namespace dciso
{
/** \brief The voxels of a grid that no ball has painted yet, row by row (x fastest).
 *
 * Three levels:
 * - one bit per voxel, 64 to a word: painting a span costs the words it covers (rows of 256 voxels
 *   are 32 bytes, and all the bits of a 256^3 grid 2 MiB: a disjoint-set forest of one uint32 per
 *   voxel, used before, was 64 MiB, and a cache miss on every span painted);
 * - per row, one run of voxels known to be painted. A span inside its row's run is painted already;
 * - per tile of RowsPerBlock rows by SlicesPerTile slices, the run common to all its rows (through
 *   the blocks of RowsPerBlock rows of one slice), and each row's run again, in single precision,
 *   for RowsThatMayNeedPainting. A ball's rows of one tile are skipped together when its widest
 *   span there lies inside the tile's common run, or else when the test of each of them at once
 *   finds them all inside their runs.
 *
 * The skeleton's balls overlap: on a smooth object by most of their volume. A plain fill costs the
 * sum of their volumes (67 s for a 256^3 ellipsoid whose triangulation takes 1.5 s); a lookup per
 * row they span costs 0.7 x 10^9 rows on that ellipsoid, 99.8 % of them painted already, and the
 * tiles' common runs alone leave 0.69 x 10^9 of them (the common run is the tile's narrowest
 * row, the ball's span its widest: both narrow towards the object's border). Tested all at once,
 * they leave 1.7 x 10^6 rows. (A pyramid of unpainted counts, tried too, was slower: every ball
 * touches the surface, and the voxels just outside it, never painted, sit next to its sphere
 * around each contact point. The runs do not mind them: they only say what is painted.) */
class UnpaintedVoxels
{
public:
  /** Rows in a block: a ball's span in one row of the block is at most its span in the block's
   * row nearest its centre, so one test stands for all of them. Eight rows of a ball of radius 25
   * voxels are within 2 % of its widest row; more rows per block make the blocks' runs narrower
   * near the object's border. Eight blocks make a tile, and a tile's 64 rows one word of bits. */
  static constexpr std::size_t RowsPerBlock = 8;
  /** Slices in a tile: a tile's run is the run common to the blocks of RowsPerBlock rows in these
   * slices, and stands for them as a block stands for its rows. */
  static constexpr std::size_t SlicesPerTile = 8;
  /** Rows in a tile: one bit each in the mask of RowsThatMayNeedPainting. */
  static constexpr std::size_t RowsPerTile = RowsPerBlock * SlicesPerTile;
  static_assert(RowsPerTile == 64, "a tile's rows are the bits of one 64-bit word");

  /** A ball, for the tests of RowsThatMayNeedPainting, in voxels of x (physical squared lengths
   * times xScale = 1 / spacing_x^2): its centre's x, its squared radius, and the largest squared
   * distance from its centre to a row or slice it is tested on (the sum of the two). */
  struct TileBall
  {
    double centre, radiusSquared, largestDistance, xScale;
  };

  UnpaintedVoxels(std::size_t width, std::size_t height, std::size_t depth)
    : m_Width(static_cast<std::uint32_t>(width))
    , m_Height(height)
    , m_BlocksPerSlice((height + RowsPerBlock - 1) / RowsPerBlock)
    , m_WordsPerRow((width + 63) / 64)
    , m_Painted(m_WordsPerRow * height * depth, 0)
    , m_RowRun(height * depth, None)
    , m_BlockRun(m_BlocksPerSlice * depth, None)
    , m_TileRun(m_BlocksPerSlice * ((depth + SlicesPerTile - 1) / SlicesPerTile), None)
    , m_TileEnds(m_TileRun.size() * 2 * RowsPerTile, 0.0f)
    , m_TileCommonFirst(m_TileRun.size(), NoRowEnd)
    , m_TileCommonLast(m_TileRun.size(), -NoRowEnd)
    , m_Depth(depth)
  {
    // Rows past the grid's last row or slice count as painted: no ball reaches them.
    for (std::size_t tile = 0; tile < m_TileRun.size(); ++tile)
    {
      for (std::size_t k = 0; k < RowsPerTile; ++k)
      {
        m_TileEnds[2 * RowsPerTile * tile + k] = -NoRowEnd;
        m_TileEnds[2 * RowsPerTile * tile + RowsPerTile + k] = NoRowEnd;
      }
    }
    for (std::size_t z = 0; z < depth; ++z)
    {
      for (std::size_t y = 0; y < height; ++y)
      {
        UpdateTileEnds(y, z);
      }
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
      UpdateTileEnds(r % height, r / height);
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
    std::uint64_t * words = m_Painted.data() + m_WordsPerRow * (y + m_Height * z);
    for (std::size_t w = x0 / 64; w <= x1 / 64; ++w)
    {
      std::uint64_t span = ~std::uint64_t(0);
      if (w == x0 / 64)
        span &= span << (x0 % 64);
      if (w == x1 / 64)
        span &= ~std::uint64_t(0) >> (63 - x1 % 64);
      for (std::uint64_t fresh = span & ~words[w]; fresh != 0; fresh &= fresh - 1)
      {
        paint(row + 64 * w + static_cast<std::size_t>(__builtin_ctzll(fresh)));
      }
      words[w] |= span;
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
    UpdateTileEnds(y, z);
  }

  /** True if every voxel of row y of slice z whose centre lies within a half-width h of x = centre
   * (given as h^2, in voxels) is known to be painted; false: they may still be. */
  bool KnownPainted(std::size_t y, std::size_t z, double centre, double halfSquared) const
  {
    return Holds(m_RowRun[y + m_Height * z], centre, halfSquared);
  }

  /** The same for every row of the tile that holds row y of slice z. */
  bool KnownPaintedTile(std::size_t y, std::size_t z, double centre, double halfSquared) const
  {
    return Holds(m_TileRun[y / RowsPerBlock + m_BlocksPerSlice * (z / SlicesPerTile)], centre, halfSquared);
  }

  /** The tiles of `count` (at most 64) consecutive blocks of rows, from the block that holds row y,
   * in the tiles of slice z (bit j for the j-th), that a ball may still have voxels to paint in:
   * those where its widest span is not known to lie in the tile's common run. nearest[j] is the
   * ball's squared distance (in voxels of x) to the j-th tile's row nearest its centre, plus that to
   * the tiles' slice nearest its centre. This is KnownPaintedTile for a row of tiles at once, in
   * single precision with the margins of RowsThatMayNeedPainting (see there): a tile whose bit is
   * clear would pass KnownPaintedTile in double precision too. */
  DCISO_WIDEST_VECTORS std::uint64_t TilesThatMayNeedRows(std::size_t y,
                                                          std::size_t z,
                                                          std::size_t count,
                                                          const TileBall & ball,
                                                          const double * nearest) const
  {
    const std::size_t firstTile = y / RowsPerBlock + m_BlocksPerSlice * (z / SlicesPerTile);
    const Screen screen(ball, m_Width);
    constexpr std::size_t group = 8;
    std::uint64_t mask = 0;
    for (std::size_t g = 0; g < count; g += group)
    {
      // A group of 8 tiles; past `count`, tiles with no room and a ball that misses them.
      std::array<float, group> first, last, half;
      for (std::size_t i = 0; i < group; ++i)
      {
        const bool in = g + i < count;
        first[i] = in ? m_TileCommonFirst[firstTile + g + i] : 0.0f;
        last[i] = in ? m_TileCommonLast[firstTile + g + i] : 0.0f;
        half[i] = in ? screen.radiusSquared - static_cast<float>(nearest[g + i]) : -1.0f;
      }
      std::array<std::int32_t, group> needs;
      for (std::size_t i = 0; i < group; ++i)
      {
        needs[i] = screen.MayReachOut(half[i], first[i], last[i]);
      }
      for (std::size_t i = 0; i < group; ++i)
      {
        mask |= std::uint64_t(needs[i] != 0) << (g + i);
      }
    }
    return mask;
  }

  /** The rows of the tile that holds row y of slice z (bit RowsPerBlock (z' - z0) + (y' - y0)
   * for row y' of slice z', from the tile's first row y0 and slice z0) that the ball may still
   * have voxels to paint in: those whose span in the ball is not known to lie in the row's run.
   * dy2[i] and dz2[j] are the ball's squared distances to row y0 + i and slice z0 + j, in voxels
   * of x like the ball's.
   *
   * This is the row test of KnownPainted for all 64 rows at once, in single precision so that the
   * compiler runs it four rows to an instruction (eight with AVX2, see DCISO_WIDEST_VECTORS), made
   * safe by margins: a row whose bit is clear would pass KnownPainted (or lies outside the ball) in
   * double precision too. Each single-precision operation rounds by at most 2^-24 of its result,
   * and the test takes a few of them, each bounded by the sum of the magnitudes it starts from (the
   * squared radius and distances; the centre and the row's length), so a margin of ScreenMargin
   * (2^-18, 64 times that) of those sums covers them all. A row whose span reaches within the
   * margins of its run's ends keeps its bit, and the caller tests it in double precision. */
  DCISO_WIDEST_VECTORS std::uint64_t RowsThatMayNeedPainting(std::size_t y,
                                                             std::size_t z,
                                                             const TileBall & ball,
                                                             const double * dy2,
                                                             const double * dz2) const
  {
    const std::size_t tile = y / RowsPerBlock + m_BlocksPerSlice * (z / SlicesPerTile);
    const float * first = m_TileEnds.data() + 2 * RowsPerTile * tile;
    const float * last = first + RowsPerTile;
    const Screen screen(ball, m_Width);
    std::array<float, RowsPerTile> half;
    for (std::size_t j = 0; j < SlicesPerTile; ++j)
    {
      const float inSlice = screen.radiusSquared - static_cast<float>(dz2[j]);
      for (std::size_t i = 0; i < RowsPerBlock; ++i)
      {
        half[RowsPerBlock * j + i] = inSlice - static_cast<float>(dy2[i]);
      }
    }
    std::array<std::int32_t, RowsPerTile> needs;
    std::int32_t any = 0;
    for (std::size_t k = 0; k < RowsPerTile; ++k)
    {
      needs[k] = screen.MayReachOut(half[k], first[k], last[k]);
      any |= needs[k];
    }
    if (any == 0)
    {
      return 0;
    }
    std::uint64_t mask = 0;
    for (std::size_t k = 0; k < RowsPerTile; ++k)
    {
      mask |= std::uint64_t(needs[k] != 0) << k;
    }
    return mask;
  }

private:
  using Run = std::array<std::uint32_t, 2>;
  /** Single-precision rounding is at most 2^-24 per operation: RowsThatMayNeedPainting's margins. */
  static constexpr double ScreenMargin = 1.0 / (1 << 18);
  /** A row end no x reaches: a row without a run has first = NoRowEnd and last = -NoRowEnd, so no
   * ball's span fits; a row past the grid has the reverse, so every span fits. Its square is still
   * a finite float. */
  static constexpr float NoRowEnd = 1e18f;

  /** A ball in single precision, for the tests of many rows or tiles at once: its centre's x, its
   * squared radius raised by the margin for the squared half-widths taken from it, and one minus
   * the margin for the run's ends. */
  struct Screen
  {
    float centre, beyondEnd, radiusSquared;

    Screen(const TileBall & ball, std::uint32_t width)
      : centre(static_cast<float>(ball.centre))
      , beyondEnd(1.0f - static_cast<float>(1e-9 + (std::fabs(ball.centre) + double(width)) * ScreenMargin))
      , radiusSquared(static_cast<float>(ball.radiusSquared) +
                      static_cast<float>((ball.radiusSquared + ball.largestDistance) * ScreenMargin))
    {
    }

    /** 1 if a span of squared half-width `half` (rounded up) around the centre may reach beyond
     * the run from `first` to `last`, or if there is no such run and the span is not empty; else
     * 0 (an int, for the vectorised loops). */
    std::int32_t MayReachOut(float half, float first, float last) const
    {
      constexpr float shrink = 1.0f - float(ScreenMargin);
      const float a = centre - first, b = last - centre;
      const float room = (a < b ? a : b) + beyondEnd; // from the centre to the nearer end, plus one
      return (half >= 0) & ((room <= 0) | (half >= room * room * shrink));
    }
  };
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
    const std::size_t tile = block + m_BlocksPerSlice * (z / SlicesPerTile);
    m_TileRun[tile] = Common(m_BlockRun,
                             block + m_BlocksPerSlice * firstSlice,
                             std::min(SlicesPerTile, m_Depth - firstSlice),
                             m_BlocksPerSlice);
    const Run & common = m_TileRun[tile];
    m_TileCommonFirst[tile] = common[0] <= common[1] ? float(common[0]) : NoRowEnd;
    m_TileCommonLast[tile] = common[0] <= common[1] ? float(common[1]) : -NoRowEnd;
  }

  /** Row y of slice z's run, in single precision, in its tile's ends (exact up to 2^24 voxels, and
   * within RowsThatMayNeedPainting's margin beyond). */
  void UpdateTileEnds(std::size_t y, std::size_t z)
  {
    const std::size_t tile = y / RowsPerBlock + m_BlocksPerSlice * (z / SlicesPerTile);
    const std::size_t k = RowsPerBlock * (z % SlicesPerTile) + y % RowsPerBlock;
    const Run & run = m_RowRun[y + m_Height * z];
    float * ends = m_TileEnds.data() + 2 * RowsPerTile * tile;
    ends[k] = run[0] <= run[1] ? float(run[0]) : NoRowEnd;
    ends[RowsPerTile + k] = run[0] <= run[1] ? float(run[1]) : -NoRowEnd;
  }

  /** Row r's bits (set for each voxel not to paint) and, as its run, the longest stretch of voxels
   * not to paint. */
  void InitializeRow(std::size_t r, const std::uint8_t * flags, bool tracked)
  {
    std::uint64_t * words = m_Painted.data() + m_WordsPerRow * r;
    std::uint32_t next = m_Width;
    Run & run = m_RowRun[r];
    for (std::uint32_t x = m_Width; x-- > 0;)
    {
      if ((flags[x] != 0) == tracked)
      {
        next = x;
        continue;
      }
      words[x / 64] |= std::uint64_t(1) << (x % 64);
      if (next - x > (run[0] <= run[1] ? run[1] - run[0] + 1 : 0))
      {
        run = { x, next - 1 };
      }
    }
  }

  std::uint32_t m_Width;
  std::size_t m_Height, m_BlocksPerSlice, m_WordsPerRow;
  /** Bit x % 64 of word x / 64 of each row: voxel x is painted (or not to paint). */
  LargeArray<std::uint64_t> m_Painted;
  /** Per row (y + height z) and per block of rows: the first and last x of a painted run (first >
   * last: none). */
  std::vector<Run> m_RowRun, m_BlockRun, m_TileRun;
  /** Per tile, the first x of each of its rows' runs, then the last x, as floats (NoRowEnd: none). */
  std::vector<float> m_TileEnds;
  /** Per tile, its common run's first and last x, as floats (NoRowEnd and -NoRowEnd: none). */
  std::vector<float> m_TileCommonFirst, m_TileCommonLast;
  std::size_t m_Depth;
};
} // namespace dciso

#endif
