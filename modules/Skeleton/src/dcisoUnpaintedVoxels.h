#ifndef dcisoUnpaintedVoxels_h
#define dcisoUnpaintedVoxels_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dciso
{
/** \brief The voxels of a grid that no ball has painted yet, row by row: a disjoint-set forest
 * over each row of voxels (x fastest).
 *
 * next[o] for the voxel o at x in its row: x while o is unpainted, else a later x of the row whose
 * voxels in between are painted (the row's length: none left). Painting a span then costs the
 * unpainted voxels in it and one lookup, not its length. The skeleton's balls overlap: on a smooth
 * object by most of their volume, so that a plain fill costs the sum of their volumes (67 s for a
 * 256^3 ellipsoid whose triangulation takes 1.5 s), where this costs the number of rows they span.
 * (A pyramid of unpainted counts, tried too, was slower: every ball touches the surface, and the
 * voxels just outside it, never painted, sit next to its sphere around each contact point.) */
class UnpaintedVoxels
{
public:
  /** Rows of `width` voxels, `voxels` in all. */
  UnpaintedVoxels(std::size_t width, std::size_t voxels)
    : m_Width(static_cast<std::uint32_t>(width))
    , m_Next(voxels)
  {
    for (std::size_t o = 0; o < voxels; ++o)
    {
      m_Next[o] = static_cast<std::uint32_t>(o % width);
    }
  }

  /** Calls paint(offset) once for each unpainted voxel from x0 to x1 of the row that starts at
   * offset `row`, and marks them painted. */
  template<typename F>
  void PaintSpan(std::size_t row, std::uint32_t x0, std::uint32_t x1, F && paint)
  {
    for (std::uint32_t x = Find(row, x0); x <= x1 && x < m_Width; x = Find(row, x + 1))
    {
      paint(row + x);
      m_Next[row + x] = x + 1;
    }
  }

private:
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
  std::vector<std::uint32_t> m_Next;
};
} // namespace dciso

#endif
