#ifndef dcisoImagePlanes_h
#define dcisoImagePlanes_h

// The image as the extractor reads it, one padded plane of voxels at a time: the voxels' inner
// flags, the C-vertices on the edges of a plane and between two planes, the surface cubes between
// two planes, and where an edge's C-vertex lies. Internal to the extractor (src/).
#include "dcisoHullCube.h"
#include "dcisoPlaneFlags.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <type_traits>

namespace dciso
{
/** \brief A grey-level or label image, seen through its padded planes.
 *
 * Plane z holds the inner flags of the voxels of slice z with a border of outer voxels all round
 * (x = -1 and nx, rows y = -1 and ny), and the planes z = -1 and nz are all outer: the surface is
 * closed at the image's faces. A voxel is inner when its value is >= the level, or == the label.
 * Cubes and C-vertices are found by comparing flags, eight at a time where rows are uniform. */
template<typename TPixel>
class ImagePlanes
{
public:
  using Index = std::ptrdiff_t;

  /** Inner voxels: value == label if selectLabel, else value >= level. */
  ImagePlanes(const TPixel * buffer,
              const std::array<std::size_t, 3> & size,
              bool selectLabel,
              double level,
              double label)
    : m_Buffer(buffer)
    , m_NX(static_cast<Index>(size[0]))
    , m_NY(static_cast<Index>(size[1]))
    , m_NZ(static_cast<Index>(size[2]))
    , m_PX(m_NX + 2)
    , m_PY(m_NY + 2)
    , m_SelectLabel(selectLabel)
    , m_Level(level)
    , m_Threshold(selectLabel ? LabelInPixelType(label) : LevelInPixelType(level))
  {
  }

  bool Empty() const { return m_NX <= 0 || m_NY <= 0 || m_NZ <= 0; }
  Index Depth() const { return m_NZ; }
  /** Cells of a padded plane. */
  std::size_t PlaneCells() const { return static_cast<std::size_t>(m_PX * m_PY); }

  Index PlaneOffset(Index x, Index y) const { return (x + 1) + m_PX * (y + 1); }

  /** Classifies padded plane z (z in [-1, nz]); counts its non-finite (NaN or infinite) voxels. */
  void ClassifyPlane(Index z, PlaneFlags & plane, std::uint64_t & nans) const
  {
    // The padding (x = -1, x = nx, rows y = -1 and y = ny) is written once, when the plane is
    // sized, and never changes: only the image voxels are classified each time.
    if (plane.flags.size() != PlaneCells())
    {
      plane.flags.assign(PlaneCells(), 0);
      plane.rowState.assign(static_cast<std::size_t>(m_PY), AllOuter);
    }
    if (z < 0 || z >= m_NZ)
    {
      std::fill(plane.flags.begin(), plane.flags.end(), std::uint8_t{ 0 });
      std::fill(plane.rowState.begin(), plane.rowState.end(), std::uint8_t{ AllOuter });
      return;
    }
    // Branch-free loops (one per mode) comparing in the pixel type, so that they vectorise.
    for (Index y = 0; y < m_NY; ++y)
    {
      const TPixel * row = m_Buffer + m_NX * (y + m_NY * z);
      std::uint8_t * flags = &plane.flags[PlaneOffset(0, y)];
      unsigned inner = 0;
      if (m_SelectLabel)
      {
        const TPixel label = m_Threshold.value;
        const bool possible = m_Threshold.representable;
        for (Index x = 0; x < m_NX; ++x)
        {
          const std::uint8_t f = possible && row[x] == label;
          flags[x] = f;
          inner += f;
        }
      }
      else
      {
        const TPixel threshold = m_Threshold.value;
        const bool none = !m_Threshold.representable; // the level is above every value of the type
        for (Index x = 0; x < m_NX; ++x)
        {
          const std::uint8_t f = !none && row[x] >= threshold;
          flags[x] = f;
          inner += f;
        }
      }
      if constexpr (std::is_floating_point_v<TPixel>)
      {
        // NaN and +-infinity: no C-vertex can be placed on an edge to such a voxel.
        unsigned rowNonFinite = 0;
        for (Index x = 0; x < m_NX; ++x)
        {
          rowNonFinite += !(std::abs(row[x]) <= std::numeric_limits<TPixel>::max());
        }
        nans += rowNonFinite;
      }
      plane.rowState[y + 1] = inner == 0 ? AllOuter : inner == unsigned(m_NX) ? AllInner : Mixed;
    }
  }
  /** Calls f(x, y, axis) for each C-vertex on an x- or y-edge of the plane, in id order. */
  template<typename F>
  void ForEachInPlaneVertex(const PlaneFlags & a, F && f) const
  {
    for (Index y = -1; y <= m_NY; ++y)
    {
      const std::uint8_t * here = &a.flags[PlaneOffset(-1, y)];
      const std::uint8_t * front = y < m_NY ? here + m_PX : nullptr;
      bool allOuter = false;
      const bool uniform = front ? UniformRows({ a.rowState[y + 1], a.rowState[y + 2] }, allOuter)
                                 : UniformRows({ a.rowState[y + 1] }, allOuter);
      if (uniform && allOuter)
      {
        continue;
      }
      auto visit = [&](Index i)
      {
        const std::uint8_t f0 = here[i];
        if (i + 1 < m_PX && here[i + 1] != f0)
        {
          f(i - 1, y, 0);
        }
        if (front && front[i] != f0)
        {
          f(i - 1, y, 1);
        }
      };
      if (uniform)
      {
        visit(0);
        visit(m_PX - 2);
        continue;
      }
      for (Index i = 0; i < m_PX;)
      {
        // Skip 8 voxels at once where the row and the next row are equal and uniform.
        if (front && i + 9 <= m_PX)
        {
          const std::uint64_t w = Word(here + i);
          if (UniformWord(w) && here[i + 8] == (w & 1u) && Word(front + i) == w)
          {
            i += 8;
            continue;
          }
        }
        visit(i++);
      }
    }
  }

  /** Calls f(x, y) for each C-vertex on a z-edge from plane a to plane b, in id order. */
  template<typename F>
  void ForEachZVertex(const PlaneFlags & a, const PlaneFlags & b, F && f) const
  {
    for (Index y = -1; y <= m_NY; ++y)
    {
      bool allOuter = false;
      if (UniformRows({ a.rowState[y + 1], b.rowState[y + 1] }, allOuter))
      {
        continue; // equal uniform rows: no z-edge crosses (the padded ends are outer on both)
      }
      const std::uint8_t * here = &a.flags[PlaneOffset(-1, y)];
      const std::uint8_t * above = &b.flags[PlaneOffset(-1, y)];
      for (Index i = 0; i < m_PX;)
      {
        if (i + 8 <= m_PX && Word(here + i) == Word(above + i))
        {
          i += 8;
          continue;
        }
        if (here[i] != above[i])
        {
          f(i - 1, y);
        }
        ++i;
      }
    }
  }

  std::uint64_t CountInPlaneVertices(const PlaneFlags & a) const
  {
    std::uint64_t n = 0;
    ForEachInPlaneVertex(a, [&n](Index, Index, int) { ++n; });
    return n;
  }

  std::uint64_t CountZVertices(const PlaneFlags & a, const PlaneFlags & b) const
  {
    std::uint64_t n = 0;
    ForEachZVertex(a, b, [&n](Index, Index) { ++n; });
    return n;
  }

  /** Calls f(x, y, configuration) for every surface cube between planes a and b. */
  template<typename F>
  void ForEachSurfaceCube(const PlaneFlags & a, const PlaneFlags & b, F && f) const
  {
    const Index dy = m_PX;
    for (Index y = -1; y < m_NY; ++y)
    {
      bool allOuter = false;
      const bool uniform =
        UniformRows({ a.rowState[y + 1], a.rowState[y + 2], b.rowState[y + 1], b.rowState[y + 2] }, allOuter);
      if (uniform && allOuter)
      {
        continue;
      }
      const std::uint8_t * ra = &a.flags[PlaneOffset(-1, y)];
      const std::uint8_t * rb = &b.flags[PlaneOffset(-1, y)];
      auto visit = [&](Index i)
      {
        const unsigned c = unsigned(ra[i]) | unsigned(ra[i + 1]) << 1 | unsigned(ra[i + dy]) << 2 |
                           unsigned(ra[i + dy + 1]) << 3 | unsigned(rb[i]) << 4 | unsigned(rb[i + 1]) << 5 |
                           unsigned(rb[i + dy]) << 6 | unsigned(rb[i + dy + 1]) << 7;
        if (c != 0 && c != 255)
        {
          f(i - 1, y, c);
        }
      };
      if (uniform)
      {
        visit(0);
        visit(m_PX - 2);
        continue;
      }
      for (Index i = 0; i + 1 < m_PX;)
      {
        // Skip 8 cubes at once where the four rows are equal and uniform over 9 voxels.
        if (i + 9 <= m_PX)
        {
          const std::uint64_t w = Word(ra + i);
          const std::uint8_t f = static_cast<std::uint8_t>(w & 1u);
          if (UniformWord(w) && Word(ra + i + dy) == w && Word(rb + i) == w && Word(rb + i + dy) == w &&
              ra[i + 8] == f && ra[i + dy + 8] == f && rb[i + 8] == f && rb[i + dy + 8] == f)
          {
            i += 8;
            continue;
          }
        }
        visit(i++);
      }
    }
  }

  double EdgeParameter(Index x, Index y, Index z, int axis) const
  {
    const Index xb = x + (axis == 0), yb = y + (axis == 1), zb = z + (axis == 2);
    if (m_SelectLabel || !InImage(x, y, z) || !InImage(xb, yb, zb))
    {
      return 0.5;
    }
    return EdgeCrossing(Value(x, y, z), Value(xb, yb, zb), m_Level);
  }

private:
  /** Row ranges that matter: when all the rows involved are uniform and equal, only the two
   * padded ends of the row can hold C-vertices or surface cubes. */
  static bool UniformRows(std::initializer_list<std::uint8_t> states, bool & allOuter)
  {
    const std::uint8_t s0 = *states.begin();
    for (const std::uint8_t s : states)
    {
      if (s != s0 || s == Mixed)
      {
        return false;
      }
    }
    allOuter = s0 == AllOuter;
    return true;
  }

  bool InImage(Index x, Index y, Index z) const
  {
    return x >= 0 && y >= 0 && z >= 0 && x < m_NX && y < m_NY && z < m_NZ;
  }

  double Value(Index x, Index y, Index z) const { return static_cast<double>(m_Buffer[x + m_NX * (y + m_NY * z)]); }

  /** The level (or label) in the pixel type: v >= value exactly when double(v) >= level. */
  struct PixelThreshold
  {
    TPixel value{};
    bool representable{ true };
  };

  static PixelThreshold LevelInPixelType(double level)
  {
    using Limits = std::numeric_limits<TPixel>;
    if (std::isnan(level))
    {
      return { TPixel{}, false };
    }
    if constexpr (std::is_integral_v<TPixel>)
    {
      const double c = std::ceil(level);
      if (c <= double(Limits::lowest()))
        return { Limits::lowest(), true };
      if (c > double(Limits::max()))
        return { TPixel{}, false };
      return { static_cast<TPixel>(c), true };
    }
    else
    {
      if (level > double(Limits::max()))
        return { TPixel{}, false };
      if (level < double(Limits::lowest()))
        return { -Limits::infinity(), true };
      TPixel t = static_cast<TPixel>(level);
      if (static_cast<double>(t) < level)
      {
        t = std::nextafter(t, Limits::infinity());
      }
      return { t, true };
    }
  }

  static PixelThreshold LabelInPixelType(double label)
  {
    using Limits = std::numeric_limits<TPixel>;
    if (!(label >= double(Limits::lowest()) && label <= double(Limits::max())))
    {
      return { TPixel{}, false };
    }
    const TPixel t = static_cast<TPixel>(label);
    return { t, static_cast<double>(t) == label };
  }

  const TPixel * m_Buffer;
  const Index m_NX, m_NY, m_NZ, m_PX, m_PY;
  const bool m_SelectLabel;
  const double m_Level;
  const PixelThreshold m_Threshold;
};
} // namespace dciso

#endif
