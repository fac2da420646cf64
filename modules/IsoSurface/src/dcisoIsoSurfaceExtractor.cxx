#include "dcisoIsoSurfaceExtractor.h"

#include "dcisoCubeConfigurationTable.h"
#include "dcisoExtractorProgress.h"
#include "dcisoHullCube.h"
#include "dcisoLoopTriangulation.h"
#include "dcisoPlaneFlags.h"
#include "dcisoResourceChecks.h"

#include <itkMultiThreaderBase.h>
#include <itkProcessObject.h>
#include <itkProgressTransformer.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <memory>
#include <mutex>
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

template<typename TPixel>
class IsoSurfaceExtractor
{
public:
  IsoSurfaceExtractor(const TPixel * buffer,
                      const std::array<std::size_t, 3> & size,
                      const IsoSurfaceParameters & p,
                      const ConformingStep * conforming)
    : m_Buffer(buffer)
    , m_NX(static_cast<Index>(size[0]))
    , m_NY(static_cast<Index>(size[1]))
    , m_NZ(static_cast<Index>(size[2]))
    , m_PX(m_NX + 2)
    , m_PY(m_NY + 2)
    , m_Parameters(p)
    , m_Table(CubeConfigurationTable::Get(p.pair))
    , m_Threshold(p.selectLabel ? LabelInPixelType(p.label) : LevelInPixelType(p.level))
    , m_Conforming(conforming)
  {
  }

  IsoSurfaceMesh Run(itk::MultiThreaderBase * threader, itk::ProcessObject * progress)
  {
    if (m_NX <= 0 || m_NY <= 0 || m_NZ <= 0)
    {
      throw std::invalid_argument("the image is empty");
    }
    const std::vector<SlabCounts> counts = CountSlabs(threader);
    const SlabBases bases(counts);
    const std::uint64_t totalVertices = bases.vertex.back();
    const std::uint64_t totalTriangles = bases.triangle.back();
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
    // Conforming mode: every surface cube's record, in output order, written in place by its slab.
    const bool conforming = m_Parameters.mode == TriangulationMode::Conforming;
    SurfaceCubeRecords cubes;
    if (conforming)
    {
      CheckAllocationFits(bases.cube.back() * sizeof(SurfaceCubeRecord), "the surface cube records");
      cubes.resize(bases.cube.back());
    }
    m_Cubes = cubes.data();

    std::vector<SlabStatistics> statistics(Chunks());
    {
      const ProgressPhase surfacePhase(0.0f, conforming ? ConformingProgress::SurfaceEnd : 1.0f, progress);
      EmitSlabs(counts, bases, statistics, threader, surfacePhase.Get());
    }
    if (conforming)
    {
      std::vector<std::uint64_t> chunkCubes(Chunks() + 1);
      for (std::size_t chunk = 0; chunk <= Chunks(); ++chunk)
      {
        chunkCubes[chunk] = bases.cube[std::min(Slabs(), chunk * SlabsPerChunk)];
      }
      m_Conforming->Run(mesh, cubes, chunkCubes, m_Table, m_Parameters, threader, progress);
    }
    // The points, index coordinates until now, become physical: the doubles the triangulation holds.
    ToPhysical(m_Parameters.geometry, mesh.points.data(), mesh.points.data(), mesh.NumberOfPoints(), threader);
    ReportProgress(progress, 1.0f);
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

  /** Slab s holds the cubes between planes p = s - 1 and p + 1, and owns the C-vertices of the
   * edges that start in plane p. Within a slab, ids go: in-plane edges of p by (y, x, axis), then
   * z-edges of p by (y, x). So a slab needs the flags of planes p and p + 1 only. */
  std::size_t Slabs() const { return static_cast<std::size_t>(m_NZ + 1); }
  /** Slabs go to the threads SlabsPerChunk at a time. */
  std::size_t Chunks() const { return (Slabs() + SlabsPerChunk - 1) / SlabsPerChunk; }

  /** The first pass: per slab, its vertices, triangles and surface cubes. Throws on non-finite
   * voxels (counted here, where every voxel is read). */
  std::vector<SlabCounts> CountSlabs(itk::MultiThreaderBase * threader) const
  {
    const std::size_t slabs = Slabs();
    std::vector<SlabCounts> counts(slabs);
    std::vector<std::uint64_t> nans(Chunks(), 0);
    ForEach(threader,
            Chunks(),
            [&](std::size_t chunk)
            {
              ForEachSlabOfChunk(chunk,
                                 slabs,
                                 nans[chunk],
                                 [&](std::size_t s, const PlaneFlags & a, const PlaneFlags & b)
                                 {
                                   counts[s].inPlane = CountInPlaneVertices(a);
                                   counts[s].zEdges = CountZVertices(a, b);
                                   ForEachSurfaceCube(a,
                                                      b,
                                                      [&](Index, Index, unsigned c)
                                                      {
                                                        counts[s].triangles += m_Table[c].numberOfTriangles;
                                                        ++counts[s].cubes;
                                                      });
                                 });
            });
    const std::uint64_t nonFinite = std::accumulate(nans.begin(), nans.end(), std::uint64_t{ 0 });
    if (nonFinite > 0)
    {
      std::ostringstream message;
      message << "the image has " << nonFinite
              << " non-finite voxels (NaN or infinite); replace them before extracting a surface";
      throw std::invalid_argument(message.str());
    }
    return counts;
  }

  /** Where each slab's vertices, triangles and cube records start in the output (the last entry:
   * the totals). */
  struct SlabBases
  {
    explicit SlabBases(const std::vector<SlabCounts> & counts)
      : vertex(counts.size() + 1, 0)
      , triangle(counts.size() + 1, 0)
      , cube(counts.size() + 1, 0)
    {
      for (std::size_t s = 0; s < counts.size(); ++s)
      {
        vertex[s + 1] = vertex[s] + counts[s].inPlane + counts[s].zEdges;
        triangle[s + 1] = triangle[s] + counts[s].triangles;
        cube[s + 1] = cube[s] + counts[s].cubes;
      }
    }
    std::vector<std::uint64_t> vertex, triangle, cube;
  };

  /** The second pass: each chunk of slabs writes its points, triangles and cube records in place. */
  void EmitSlabs(const std::vector<SlabCounts> & counts,
                 const SlabBases & bases,
                 std::vector<SlabStatistics> & statistics,
                 itk::MultiThreaderBase * threader,
                 itk::ProcessObject * progress) const
  {
    const std::size_t slabs = Slabs();
    ForEach(
      threader,
      Chunks(),
      [&](std::size_t chunk)
      {
        WorkSpaceLease lease(*this);
        PlaneVertexIds & current = lease.space->current;
        PlaneVertexIds & next = lease.space->next;
        std::uint64_t unused = 0;
        bool first = true;
        ForEachSlabOfChunk(
          chunk,
          slabs,
          unused,
          [&](std::size_t s, const PlaneFlags & a, const PlaneFlags & b)
          {
            const Index p = static_cast<Index>(s) - 1;
            if (first)
            {
              FillInPlaneIds(p, a, bases.vertex[s], current, true);
              first = false;
            }
            else
            {
              std::swap(current.ids[0], next.ids[0]);
              std::swap(current.ids[1], next.ids[1]);
            }
            FillZIds(p, a, b, bases.vertex[s] + counts[s].inPlane, current);
            // Plane p + 1's in-plane ids; its points are written here if its slab s + 1 is in this
            // chunk.
            const bool ownsNext = s + 1 < slabs && (s + 1) / SlabsPerChunk == chunk;
            FillInPlaneIds(p + 1, b, bases.vertex[s + 1], next, ownsNext);
            EmitSlab(
              p, a, b, current, next, bases.triangle[s], bases.triangle[s + 1], bases.cube[s], statistics[chunk]);
          });
      },
      progress);
  }

  static constexpr std::size_t SlabsPerChunk = 8;

  /** Per-chunk work space, reused across the chunks a run processes (fresh pages cost more than the scan). */
  struct WorkSpace
  {
    PlaneVertexIds current, next;
    PlaneFlags a, b;
  };
  struct WorkSpaceLease
  {
    explicit WorkSpaceLease(const IsoSurfaceExtractor & e)
      : extractor(e)
    {
      std::lock_guard<std::mutex> lock(extractor.m_PoolMutex);
      if (extractor.m_Pool.empty())
      {
        space = std::make_unique<WorkSpace>();
        for (auto * plane : { &space->current, &space->next })
        {
          for (auto & ids : plane->ids)
          {
            ids.resize(static_cast<std::size_t>(extractor.m_PX * extractor.m_PY));
          }
        }
      }
      else
      {
        space = std::move(extractor.m_Pool.back());
        extractor.m_Pool.pop_back();
      }
    }
    ~WorkSpaceLease()
    {
      std::lock_guard<std::mutex> lock(extractor.m_PoolMutex);
      extractor.m_Pool.push_back(std::move(space));
    }
    const IsoSurfaceExtractor & extractor;
    std::unique_ptr<WorkSpace> space;
  };

  Index PlaneOffset(Index x, Index y) const { return (x + 1) + m_PX * (y + 1); }

  bool InImage(Index x, Index y, Index z) const
  {
    return x >= 0 && y >= 0 && z >= 0 && x < m_NX && y < m_NY && z < m_NZ;
  }

  double Value(Index x, Index y, Index z) const { return static_cast<double>(m_Buffer[x + m_NX * (y + m_NY * z)]); }

  /** Classifies padded plane z (z in [-1, nz]); counts its non-finite (NaN or infinite) voxels. */
  void ClassifyPlane(Index z, PlaneFlags & plane, std::uint64_t & nans) const
  {
    // The padding (x = -1, x = nx, rows y = -1 and y = ny) is written once, when the plane is
    // sized, and never changes: only the image voxels are classified each time.
    const std::size_t cells = static_cast<std::size_t>(m_PX * m_PY);
    if (plane.flags.size() != cells)
    {
      plane.flags.assign(cells, 0);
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
      if (m_Parameters.selectLabel)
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

  /** Runs f(s, planeFlags(s - 1), planeFlags(s)) for the slabs of one chunk, classifying each plane once. */
  template<typename F>
  void ForEachSlabOfChunk(std::size_t chunk, std::size_t slabs, std::uint64_t & nans, F && f) const
  {
    const std::size_t first = chunk * SlabsPerChunk;
    const std::size_t last = std::min(slabs, first + SlabsPerChunk);
    WorkSpaceLease lease(*this);
    PlaneFlags & a = lease.space->a;
    PlaneFlags & b = lease.space->b;
    std::uint64_t ignored = 0;
    // Each plane's NaNs are counted by the chunk whose slabs start with it.
    ClassifyPlane(static_cast<Index>(first) - 1, a, first == 0 ? nans : ignored);
    for (std::size_t s = first; s < last; ++s)
    {
      ClassifyPlane(static_cast<Index>(s), b, nans);
      f(s, a, b);
      std::swap(a, b);
    }
  }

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
    if (m_Parameters.selectLabel || !InImage(x, y, z) || !InImage(xb, yb, zb))
    {
      return 0.5;
    }
    return EdgeCrossing(Value(x, y, z), Value(xb, yb, zb), m_Parameters.level);
  }

  void FillInPlaneIds(Index p, const PlaneFlags & a, std::uint64_t base, PlaneVertexIds & plane, bool writePoints) const
  {
    std::uint64_t id = base;
    ForEachInPlaneVertex(a,
                         [&](Index x, Index y, int axis)
                         {
                           plane.ids[axis][PlaneOffset(x, y)] = static_cast<std::uint32_t>(id);
                           if (writePoints)
                           {
                             WritePoint(id, x, y, p, axis);
                           }
                           ++id;
                         });
  }

  void FillZIds(Index p, const PlaneFlags & a, const PlaneFlags & b, std::uint64_t base, PlaneVertexIds & plane) const
  {
    std::uint64_t id = base;
    ForEachZVertex(a,
                   b,
                   [&](Index x, Index y)
                   {
                     plane.ids[2][PlaneOffset(x, y)] = static_cast<std::uint32_t>(id);
                     WritePoint(id, x, y, p, 2);
                     ++id;
                   });
  }

  void WritePoint(std::uint64_t id, Index x, Index y, Index z, int axis) const
  {
    double * point = m_Points + 3 * id;
    point[0] = static_cast<double>(x);
    point[1] = static_cast<double>(y);
    point[2] = static_cast<double>(z);
    point[axis] += EdgeParameter(x, y, z, axis);
  }

  void EmitSlab(Index p,
                const PlaneFlags & a,
                const PlaneFlags & b,
                const PlaneVertexIds & current,
                const PlaneVertexIds & next,
                std::uint64_t firstTriangle,
                std::uint64_t endTriangle,
                std::uint64_t firstCube,
                SlabStatistics & statistics) const
  {
    const auto & edges = CubeEdges();
    std::uint32_t * out = m_Triangles + 3 * firstTriangle;
    SurfaceCubeRecord * record = m_Cubes ? m_Cubes + firstCube : nullptr;
    ForEachSurfaceCube(
      a,
      b,
      [&](Index x, Index y, unsigned c)
      {
        const CubeConfiguration & conf = m_Table[c];
        std::array<LocalPoint, 12> local;
        std::array<std::uint32_t, 12> ids;
        for (int l = 0; l < conf.numberOfLoops; ++l)
        {
          for (int i = 0; i < conf.loops[l].size; ++i)
          {
            const int e = conf.loops[l].edges[i];
            const CubeEdge & edge = edges[e];
            const int cx = edge.corner0 & 1, cy = (edge.corner0 >> 1) & 1, cz = (edge.corner0 >> 2) & 1;
            const Index vx = x + cx, vy = y + cy;
            ids[e] = (cz ? next : current).ids[edge.axis][PlaneOffset(vx, vy)];
            local[e] = { double(cx), double(cy), double(cz) };
            local[e][edge.axis] = EdgeParameter(vx, vy, p + cz, edge.axis);
          }
        }
        if (m_Parameters.mode == TriangulationMode::Conforming)
        {
          *record++ = { static_cast<std::uint64_t>(out - m_Triangles) / 3, ids, std::uint8_t(c), false };
        }
        std::array<LoopTriangle, 12> triangles;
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

  const TPixel * m_Buffer;
  const Index m_NX, m_NY, m_NZ, m_PX, m_PY;
  const IsoSurfaceParameters m_Parameters;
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

  const CubeConfigurationTable & m_Table;
  const PixelThreshold m_Threshold;
  double * m_Points{ nullptr };
  std::uint32_t * m_Triangles{ nullptr };
  SurfaceCubeRecord * m_Cubes{ nullptr };
  const ConformingStep * m_Conforming;
  mutable std::mutex m_PoolMutex;
  mutable std::vector<std::unique_ptr<WorkSpace>> m_Pool;
};
} // namespace

template<typename TPixel>
IsoSurfaceMesh ExtractIsoSurface(const TPixel * buffer,
                                 const std::array<std::size_t, 3> & size,
                                 const IsoSurfaceParameters & parameters,
                                 itk::MultiThreaderBase * threader,
                                 itk::ProcessObject * progress,
                                 const ConformingStep * conforming)
{
  if (parameters.mode == TriangulationMode::Conforming && conforming == nullptr)
  {
    throw std::invalid_argument("the conforming mode needs the Conformity module: call ExtractConformingIsoSurface");
  }
  IsoSurfaceExtractor<TPixel> extractor(buffer, size, parameters, conforming);
  return extractor.Run(threader, progress);
}

#define DCISO_INSTANTIATE_EXTRACTOR(T)                                                                                 \
  template IsoSurfaceMesh ExtractIsoSurface<T>(const T *,                                                              \
                                               const std::array<std::size_t, 3> &,                                     \
                                               const IsoSurfaceParameters &,                                           \
                                               itk::MultiThreaderBase *,                                               \
                                               itk::ProcessObject *,                                                   \
                                               const ConformingStep *);
DCISO_INSTANTIATE_EXTRACTOR(unsigned char)
DCISO_INSTANTIATE_EXTRACTOR(short)
DCISO_INSTANTIATE_EXTRACTOR(unsigned short)
DCISO_INSTANTIATE_EXTRACTOR(float)
DCISO_INSTANTIATE_EXTRACTOR(double)
#undef DCISO_INSTANTIATE_EXTRACTOR

} // namespace dciso
