#include "dcisoIsoSurfaceExtractor.h"

#include "dcisoCubeConfigurationTable.h"
#include "dcisoLoopTriangulation.h"
#include "dcisoResourceChecks.h"

#include <itkMultiThreaderBase.h>
#include <itkProcessObject.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <type_traits>

namespace dciso
{
namespace
{
using Index = std::ptrdiff_t;

/** Runs f(i) for i in [0, n), on the threader when there is one. */
template <typename F>
void
ForEach(itk::MultiThreaderBase * threader, std::size_t n, F && f, itk::ProcessObject * progress = nullptr)
{
  if (n == 0)
  {
    return;
  }
  if (threader == nullptr)
  {
    for (std::size_t i = 0; i < n; ++i)
    {
      f(i);
    }
    return;
  }
  threader->ParallelizeArray(
    0, n, [&f](itk::SizeValueType i) { f(static_cast<std::size_t>(i)); }, progress);
}

/** The C-vertex ids of one padded plane z = p: one per x-, y- and z-edge starting in the plane. */
struct PlaneVertexIds
{
  std::array<std::vector<std::uint32_t>, 3> ids;
};

template <typename TPixel>
class IsoSurfaceExtractor
{
public:
  IsoSurfaceExtractor(const TPixel * buffer, const std::array<std::size_t, 3> & size, const IsoSurfaceParameters & p)
    : m_Buffer(buffer)
    , m_NX(static_cast<Index>(size[0]))
    , m_NY(static_cast<Index>(size[1]))
    , m_NZ(static_cast<Index>(size[2]))
    , m_PX(m_NX + 2)
    , m_PY(m_NY + 2)
    , m_Parameters(p)
    , m_Table(CubeConfigurationTable::Get(p.pair))
  {}

  IsoSurfaceMesh
  Run(itk::MultiThreaderBase * threader, itk::ProcessObject * progress)
  {
    if (m_NX <= 0 || m_NY <= 0 || m_NZ <= 0)
    {
      throw std::invalid_argument("the image is empty");
    }
    if (m_Parameters.mode != TriangulationMode::Hull)
    {
      throw std::invalid_argument("the conforming triangulation mode is not available yet; use the hull mode");
    }
    const std::uint64_t flagBytes = CheckedByteCount(
      { std::uint64_t(m_PX), std::uint64_t(m_PY), std::uint64_t(m_NZ + 2) }, 1, "the inner/outer classification");
    CheckAllocationFits(flagBytes, "the inner/outer classification of the image");
    m_Flags.assign(flagBytes, 0);
    Classify(threader);

    // Slab s holds the cubes between planes z = s - 1 and z = s, and owns the C-vertices of the
    // edges that start in plane z = s - 1.
    const std::size_t          slabs = static_cast<std::size_t>(m_NZ + 1);
    std::vector<std::uint64_t> vertexCount(slabs + 1, 0), triangleCount(slabs + 1, 0);
    ForEach(threader, slabs, [&](std::size_t s) {
      const Index p = static_cast<Index>(s) - 1;
      vertexCount[s + 1] = CountPlaneVertices(p);
      triangleCount[s + 1] = CountSlabTriangles(p);
    });
    std::partial_sum(vertexCount.begin(), vertexCount.end(), vertexCount.begin());
    std::partial_sum(triangleCount.begin(), triangleCount.end(), triangleCount.begin());
    const std::uint64_t totalVertices = vertexCount.back();
    const std::uint64_t totalTriangles = triangleCount.back();
    if (totalVertices >= std::numeric_limits<std::uint32_t>::max())
    {
      throw std::length_error("the iso-surface would have more than 4 billion vertices");
    }
    CheckAllocationFits(totalVertices * 3 * sizeof(double) + totalTriangles * 3 * sizeof(std::uint32_t),
                        "the iso-surface mesh");

    IsoSurfaceMesh mesh;
    mesh.points.resize(totalVertices * 3);
    mesh.triangles.resize(totalTriangles * 3);
    m_Points = mesh.points.data();
    m_Triangles = mesh.triangles.data();

    // Chunks of consecutive slabs, so that each plane's vertex ids are computed once per chunk.
    constexpr std::size_t           slabsPerChunk = 4;
    const std::size_t               chunks = (slabs + slabsPerChunk - 1) / slabsPerChunk;
    std::vector<SlabStatistics>     statistics(chunks);
    ForEach(
      threader,
      chunks,
      [&](std::size_t chunk) {
        const std::size_t first = chunk * slabsPerChunk;
        const std::size_t last = std::min(slabs, first + slabsPerChunk);
        PlaneVertexIds    current, next;
        FillPlaneIds(static_cast<Index>(first) - 1, vertexCount[first], true, current);
        for (std::size_t s = first; s < last; ++s)
        {
          const Index p = static_cast<Index>(s) - 1;
          // Plane p + 1 belongs to slab s + 1: its points are written here only if that slab is ours.
          FillPlaneIds(p + 1, vertexCount[s + 1], s + 1 < last, next);
          EmitSlab(p, current, next, triangleCount[s], triangleCount[s + 1], statistics[chunk]);
          std::swap(current, next);
        }
      },
      progress);

    for (const SlabStatistics & st : statistics)
    {
      mesh.surfaceCubes += st.surfaceCubes;
      mesh.loopsOfFourOrMore += st.loopsOfFourOrMore;
      mesh.tubes += st.tubes;
      mesh.tieTriangles += st.tieTriangles;
      mesh.triangulationFailures += st.failures;
    }
    return mesh;
  }

private:
  struct SlabStatistics
  {
    std::uint64_t surfaceCubes{ 0 }, loopsOfFourOrMore{ 0 }, tubes{ 0 }, tieTriangles{ 0 }, failures{ 0 };
  };

  Index
  FlagOffset(Index x, Index y, Index z) const
  {
    return (x + 1) + m_PX * ((y + 1) + m_PY * (z + 1));
  }

  std::uint8_t
  Flag(Index x, Index y, Index z) const
  {
    return m_Flags[FlagOffset(x, y, z)];
  }

  bool
  InImage(Index x, Index y, Index z) const
  {
    return x >= 0 && y >= 0 && z >= 0 && x < m_NX && y < m_NY && z < m_NZ;
  }

  double
  Value(Index x, Index y, Index z) const
  {
    return static_cast<double>(m_Buffer[x + m_NX * (y + m_NY * z)]);
  }

  void
  Classify(itk::MultiThreaderBase * threader)
  {
    std::atomic<std::uint64_t> nanVoxels{ 0 };
    ForEach(threader, static_cast<std::size_t>(m_NZ), [&](std::size_t zs) {
      const Index   z = static_cast<Index>(zs);
      std::uint64_t nans = 0;
      for (Index y = 0; y < m_NY; ++y)
      {
        const TPixel * row = m_Buffer + m_NX * (y + m_NY * z);
        std::uint8_t * flags = &m_Flags[FlagOffset(0, y, z)];
        for (Index x = 0; x < m_NX; ++x)
        {
          const double v = static_cast<double>(row[x]);
          if constexpr (std::is_floating_point_v<TPixel>)
          {
            nans += std::isnan(v) ? 1 : 0;
          }
          flags[x] = m_Parameters.selectLabel ? (v == m_Parameters.label) : (v >= m_Parameters.level);
        }
      }
      nanVoxels += nans;
    });
    if (nanVoxels > 0)
    {
      std::ostringstream message;
      message << "the image has " << nanVoxels.load() << " NaN voxels; replace them before extracting a surface";
      throw std::invalid_argument(message.str());
    }
  }

  /** Calls f(x, y, axis) for every C-vertex of the edges starting in plane z = p, in id order. */
  template <typename F>
  void
  ForEachPlaneVertex(Index p, F && f) const
  {
    for (Index y = -1; y <= m_NY; ++y)
    {
      const std::uint8_t * here = &m_Flags[FlagOffset(-1, y, p)];
      const std::uint8_t * above = here + m_PX * m_PY;
      const std::uint8_t * front = y < m_NY ? here + m_PX : nullptr;
      for (Index i = 0; i < m_PX; ++i)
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
        if (above[i] != f0)
        {
          f(i - 1, y, 2);
        }
      }
    }
  }

  std::uint64_t
  CountPlaneVertices(Index p) const
  {
    std::uint64_t n = 0;
    ForEachPlaneVertex(p, [&n](Index, Index, int) { ++n; });
    return n;
  }

  unsigned
  Configuration(const std::uint8_t * f) const
  {
    const Index dy = m_PX, dz = m_PX * m_PY;
    return unsigned(f[0]) | unsigned(f[1]) << 1 | unsigned(f[dy]) << 2 | unsigned(f[dy + 1]) << 3 |
           unsigned(f[dz]) << 4 | unsigned(f[dz + 1]) << 5 | unsigned(f[dz + dy]) << 6 | unsigned(f[dz + dy + 1]) << 7;
  }

  template <typename F>
  void
  ForEachSurfaceCube(Index p, F && f) const
  {
    for (Index y = -1; y < m_NY; ++y)
    {
      const std::uint8_t * row = &m_Flags[FlagOffset(-1, y, p)];
      for (Index i = 0; i + 1 < m_PX; ++i)
      {
        const unsigned c = Configuration(row + i);
        if (c != 0 && c != 255)
        {
          f(i - 1, y, c);
        }
      }
    }
  }

  std::uint64_t
  CountSlabTriangles(Index p) const
  {
    std::uint64_t n = 0;
    ForEachSurfaceCube(p, [&](Index, Index, unsigned c) { n += m_Table[c].numberOfTriangles; });
    return n;
  }

  double
  EdgeParameter(Index x, Index y, Index z, int axis) const
  {
    const Index xb = x + (axis == 0), yb = y + (axis == 1), zb = z + (axis == 2);
    if (m_Parameters.selectLabel || !InImage(x, y, z) || !InImage(xb, yb, zb))
    {
      return 0.5;
    }
    const double ha = Value(x, y, z), hb = Value(xb, yb, zb);
    const double t = (m_Parameters.level - ha) / (hb - ha);
    return std::clamp(t, EdgeParameterEpsilon, 1.0 - EdgeParameterEpsilon);
  }

  void
  FillPlaneIds(Index p, std::uint64_t base, bool writePoints, PlaneVertexIds & plane) const
  {
    for (auto & ids : plane.ids)
    {
      ids.resize(static_cast<std::size_t>(m_PX * m_PY));
    }
    if (p > m_NZ - 1)
    {
      return; // the top padding plane starts no edge
    }
    std::uint64_t id = base;
    ForEachPlaneVertex(p, [&](Index x, Index y, int axis) {
      plane.ids[axis][(x + 1) + m_PX * (y + 1)] = static_cast<std::uint32_t>(id);
      if (writePoints)
      {
        WritePoint(id, x, y, p, axis);
      }
      ++id;
    });
  }

  void
  WritePoint(std::uint64_t id, Index x, Index y, Index z, int axis) const
  {
    double * point = m_Points + 3 * id;
    point[0] = static_cast<double>(x);
    point[1] = static_cast<double>(y);
    point[2] = static_cast<double>(z);
    point[axis] += EdgeParameter(x, y, z, axis);
  }

  void
  EmitSlab(Index                  p,
           const PlaneVertexIds & current,
           const PlaneVertexIds & next,
           std::uint64_t          firstTriangle,
           std::uint64_t          endTriangle,
           SlabStatistics &       statistics) const
  {
    const auto &    edges = CubeEdges();
    std::uint32_t * out = m_Triangles + 3 * firstTriangle;
    ForEachSurfaceCube(p, [&](Index x, Index y, unsigned c) {
      const CubeConfiguration &                conf = m_Table[c];
      std::array<LocalPoint, 12>               local;
      std::array<std::uint32_t, 12>            ids;
      for (int l = 0; l < conf.numberOfLoops; ++l)
      {
        for (int i = 0; i < conf.loops[l].size; ++i)
        {
          const int        e = conf.loops[l].edges[i];
          const CubeEdge & edge = edges[e];
          const int        cx = edge.corner0 & 1, cy = (edge.corner0 >> 1) & 1, cz = (edge.corner0 >> 2) & 1;
          const Index      vx = x + cx, vy = y + cy;
          ids[e] = (cz ? next : current).ids[edge.axis][(vx + 1) + m_PX * (vy + 1)];
          local[e] = { double(cx), double(cy), double(cz) };
          local[e][edge.axis] = EdgeParameter(vx, vy, p + cz, edge.axis);
        }
      }
      std::array<LoopTriangle, 12>   triangles;
      const CubeTriangulationOutcome o = TriangulateCube(c, m_Table, local.data(), triangles.data());
      for (int t = 0; t < o.numberOfTriangles; ++t)
      {
        for (int k = 0; k < 3; ++k)
        {
          *out++ = ids[triangles[t][k]];
        }
      }
      ++statistics.surfaceCubes;
      statistics.tubes += conf.tube;
      statistics.loopsOfFourOrMore += o.loopsOfFourOrMore;
      statistics.tieTriangles += o.ties;
      statistics.failures += o.failures;
    });
    if (out != m_Triangles + 3 * endTriangle)
    {
      throw std::logic_error("triangle count of a slab differs from the configuration table");
    }
  }

  const TPixel *                 m_Buffer;
  const Index                    m_NX, m_NY, m_NZ, m_PX, m_PY;
  const IsoSurfaceParameters     m_Parameters;
  const CubeConfigurationTable & m_Table;
  std::vector<std::uint8_t>      m_Flags;
  double *                       m_Points{ nullptr };
  std::uint32_t *                m_Triangles{ nullptr };
};
} // namespace

template <typename TPixel>
IsoSurfaceMesh
ExtractIsoSurface(const TPixel *                      buffer,
                  const std::array<std::size_t, 3> & size,
                  const IsoSurfaceParameters &        parameters,
                  itk::MultiThreaderBase *            threader,
                  itk::ProcessObject *                progress)
{
  IsoSurfaceExtractor<TPixel> extractor(buffer, size, parameters);
  return extractor.Run(threader, progress);
}

#define DCISO_INSTANTIATE_EXTRACTOR(T)                                                                                 \
  template IsoSurfaceMesh ExtractIsoSurface<T>(                                                                        \
    const T *, const std::array<std::size_t, 3> &, const IsoSurfaceParameters &, itk::MultiThreaderBase *,             \
    itk::ProcessObject *);
DCISO_INSTANTIATE_EXTRACTOR(unsigned char)
DCISO_INSTANTIATE_EXTRACTOR(short)
DCISO_INSTANTIATE_EXTRACTOR(unsigned short)
DCISO_INSTANTIATE_EXTRACTOR(float)
DCISO_INSTANTIATE_EXTRACTOR(double)
#undef DCISO_INSTANTIATE_EXTRACTOR

} // namespace dciso
