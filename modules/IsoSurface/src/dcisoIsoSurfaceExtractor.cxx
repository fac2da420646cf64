#include "dcisoIsoSurfaceExtractor.h"

#include "dcisoCubeConfigurationTable.h"
#include "dcisoExtractorProgress.h"
#include "dcisoHullCube.h"
#include "dcisoImagePlanes.h"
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
#include <limits>
#include <numeric>
#include <sstream>
#include <stdexcept>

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
    : m_Planes(buffer, size, p.selectLabel, p.level, p.label)
    , m_Parameters(p)
    , m_Table(CubeConfigurationTable::Get(p.pair))
    , m_Conforming(conforming)
  {
  }

  IsoSurfaceMesh Run(itk::MultiThreaderBase * threader, itk::ProcessObject * progress)
  {
    if (m_Planes.Empty())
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
  std::size_t Slabs() const { return static_cast<std::size_t>(m_Planes.Depth() + 1); }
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
                                   counts[s].inPlane = m_Planes.CountInPlaneVertices(a);
                                   counts[s].zEdges = m_Planes.CountZVertices(a, b);
                                   m_Planes.ForEachSurfaceCube(a,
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
            ids.resize(extractor.m_Planes.PlaneCells());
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
    m_Planes.ClassifyPlane(static_cast<Index>(first) - 1, a, first == 0 ? nans : ignored);
    for (std::size_t s = first; s < last; ++s)
    {
      m_Planes.ClassifyPlane(static_cast<Index>(s), b, nans);
      f(s, a, b);
      std::swap(a, b);
    }
  }

  void FillInPlaneIds(Index p, const PlaneFlags & a, std::uint64_t base, PlaneVertexIds & plane, bool writePoints) const
  {
    std::uint64_t id = base;
    m_Planes.ForEachInPlaneVertex(a,
                                  [&](Index x, Index y, int axis)
                                  {
                                    plane.ids[axis][m_Planes.PlaneOffset(x, y)] = static_cast<std::uint32_t>(id);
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
    m_Planes.ForEachZVertex(a,
                            b,
                            [&](Index x, Index y)
                            {
                              plane.ids[2][m_Planes.PlaneOffset(x, y)] = static_cast<std::uint32_t>(id);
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
    point[axis] += m_Planes.EdgeParameter(x, y, z, axis);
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
    m_Planes.ForEachSurfaceCube(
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
            ids[e] = (cz ? next : current).ids[edge.axis][m_Planes.PlaneOffset(vx, vy)];
            local[e] = { double(cx), double(cy), double(cz) };
            local[e][edge.axis] = m_Planes.EdgeParameter(vx, vy, p + cz, edge.axis);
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

  const ImagePlanes<TPixel> m_Planes;
  const IsoSurfaceParameters m_Parameters;
  const CubeConfigurationTable & m_Table;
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
