#include "dcisoConformingIsoSurface.h"

#include "dcisoConformingTriangulation.h"
#include "dcisoCubeConfigurationTable.h"
#include "dcisoDelaunayTriangulation.h"
#include "dcisoExtractorProgress.h"

#include <algorithm>
#include <chrono>

namespace dciso
{
namespace
{
/** The conforming mode: the Delaunay triangulation of every C-vertex, then each recorded cube's
 * loops re-triangulated with its facets (read-only queries, in parallel), then the Steiner
 * refinement if some triangle is still no facet. */
class DelaunayConformingStep : public ConformingStep
{
public:
  void Run(IsoSurfaceMesh & mesh,
           SurfaceCubeRecords & cubes,
           const std::vector<std::uint64_t> & chunkCubes,
           const CubeConfigurationTable & table,
           const IsoSurfaceParameters & parameters,
           itk::MultiThreaderBase * threader,
           itk::ProcessObject * progress) const override
  {
    const auto start = std::chrono::steady_clock::now();
    Triangulate(mesh, parameters, threader);
    ReportProgress(progress, ConformingProgress::TriangulationEnd);
    {
      const ProgressPhase cubesPhase(ConformingProgress::TriangulationEnd, ConformingProgress::CubesEnd, progress);
      TriangulateCubesOnDelaunay(mesh, cubes, chunkCubes, table, threader, cubesPhase.Get());
    }
    if (mesh.conformity.facets != mesh.conformity.triangles)
    {
      Refine(mesh, cubes, table, parameters);
    }
    // The surface is final: the stages after it (the inner cells) walk CGAL's cells, never ask
    // about facets through the index.
    mesh.delaunay->ReleaseFacetIndex();
    ReportProgress(progress, ConformingProgress::RefinementEnd);
    mesh.conformingSeconds = SecondsSince(start);
  }

private:
  /** What one chunk of cubes counted. */
  struct ChunkCounts
  {
    std::uint64_t conformingLoops{ 0 }, nonConformingLoops{ 0 }, facets{ 0 };
  };

  static double SecondsSince(std::chrono::steady_clock::time_point start)
  {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /** The Delaunay triangulation of every C-vertex, on the coordinates that will be written (the
   * extractor's conversion at its end gives the same doubles). */
  static void Triangulate(IsoSurfaceMesh & mesh,
                          const IsoSurfaceParameters & parameters,
                          itk::MultiThreaderBase * threader)
  {
    const auto start = std::chrono::steady_clock::now();
    const std::size_t n = mesh.NumberOfPoints();
    LargeArray<double> physical(3 * n);
    ToPhysical(parameters.geometry, mesh.points.data(), physical.data(), n, threader);
    const unsigned threads = threader ? std::max(1u, unsigned(threader->GetNumberOfWorkUnits())) : 1u;
    // Every query of the facet programme is a triangle of one grid cube: only the facets that fit
    // in a cube's physical bounding box are indexed.
    const auto extent = parameters.geometry.CubeExtent();
    mesh.delaunay = DelaunayTriangulation::Build(physical.data(), n, true, threads, extent.data());
    mesh.triangulationSeconds = SecondsSince(start);
  }

  /** Each recorded cube's loops of 4 or more, and its tubes, triangulated again with facets (read-only
   * queries, a chunk of cubes per task); its record says whether all its triangles are facets. */
  static void TriangulateCubesOnDelaunay(IsoSurfaceMesh & mesh,
                                         SurfaceCubeRecords & cubes,
                                         const std::vector<std::uint64_t> & chunkCubes,
                                         const CubeConfigurationTable & table,
                                         itk::MultiThreaderBase * threader,
                                         itk::ProcessObject * progress)
  {
    const DelaunayTriangulation & delaunay = *mesh.delaunay;
    std::vector<ChunkCounts> statistics(chunkCubes.size() - 1);
    ForEach(
      threader,
      statistics.size(),
      [&](std::size_t chunk)
      {
        for (std::uint64_t k = chunkCubes[chunk]; k < chunkCubes[chunk + 1]; ++k)
        {
          TriangulateCubeOnDelaunay(cubes[k], table, delaunay, mesh.triangles.data(), statistics[chunk]);
        }
      },
      progress);
    mesh.conformity = {};
    mesh.conformity.triangles = mesh.NumberOfTriangles();
    for (const ChunkCounts & st : statistics)
    {
      mesh.conformity.facets += st.facets;
      mesh.conformingLoops += st.conformingLoops;
      mesh.nonConformingLoops += st.nonConformingLoops;
    }
  }

  static void TriangulateCubeOnDelaunay(SurfaceCubeRecord & job,
                                        const CubeConfigurationTable & table,
                                        const DelaunayTriangulation & delaunay,
                                        std::uint32_t * triangles,
                                        ChunkCounts & st)
  {
    const CubeConfiguration & conf = table[job.configuration];
    std::uint32_t * cubeTriangles = triangles + 3 * job.firstTriangle;
    ConformingCubeOutcome o;
    if (conf.tube || conf.largestLoop >= 4)
    {
      o = RetriangulateCubeOnDelaunay(job.configuration, table, job.ids.data(), delaunay, cubeTriangles);
      st.conformingLoops += o.conformingLoops;
      st.nonConformingLoops += o.nonConformingLoops;
    }
    // Facets only here (the edge share is the validation suite's business). The facet
    // programme's triangles are facets; the other loops are asked about.
    const std::size_t count = conf.numberOfTriangles;
    std::size_t found = 0;
    if (o.nonConformingLoops > 0)
    {
      found = CountDelaunayFacets(delaunay, cubeTriangles, count, true);
    }
    else if (conf.tube)
    {
      found = count;
    }
    else
    {
      for (int l = 0, t = 0; l < conf.numberOfLoops; t += conf.loops[l].size - 2, ++l)
      {
        found += conf.loops[l].size > 3 ? conf.loops[l].size - 2
                                        : CountDelaunayFacets(delaunay, cubeTriangles + 3 * t, 1, true);
      }
    }
    job.allFacets = found == count;
    st.facets += found;
  }

  /** The Steiner refinement, sequential and in output order: deterministic. */
  static void Refine(IsoSurfaceMesh & mesh,
                     const SurfaceCubeRecords & cubes,
                     const CubeConfigurationTable & table,
                     const IsoSurfaceParameters & parameters)
  {
    const auto start = std::chrono::steady_clock::now();
    const SteinerRefinementOutcome refined =
      RefineWithSteinerPoints(table, cubes, parameters.geometry, *mesh.delaunay, mesh.points, mesh.triangles);
    mesh.steinerPoints = refined.steinerPoints;
    mesh.residualNonConformingLoops = refined.residualLoops;
    mesh.refinementRounds = refined.rounds;
    mesh.mergedPatches = refined.mergedPatches;
    mesh.subdividedPatches = refined.subdividedPatches;
    mesh.cornerRingRepairs = refined.cornerRingRepairs;
    mesh.edgeSplits = refined.edgeSplits;
    mesh.mergesWithNewPoints = refined.mergesWithNewPoints;
    mesh.untangledLoops = refined.untangledLoops;
    mesh.subdivisionPointsTakenBack = refined.subdivisionPointsTakenBack;
    mesh.refinementSeconds = SecondsSince(start);
    mesh.conformity.triangles = mesh.NumberOfTriangles();
    mesh.conformity.facets = mesh.NumberOfTriangles() - refined.nonFacetTriangles;
  }
};
} // namespace

template<typename TPixel>
IsoSurfaceMesh ExtractConformingIsoSurface(const TPixel * buffer,
                                           const std::array<std::size_t, 3> & size,
                                           const IsoSurfaceParameters & parameters,
                                           itk::MultiThreaderBase * threader,
                                           itk::ProcessObject * progress)
{
  const DelaunayConformingStep step;
  return ExtractIsoSurface(buffer, size, parameters, threader, progress, &step);
}

#define DCISO_INSTANTIATE_CONFORMING(T)                                                                                \
  template IsoSurfaceMesh ExtractConformingIsoSurface<T>(const T *,                                                    \
                                                         const std::array<std::size_t, 3> &,                           \
                                                         const IsoSurfaceParameters &,                                 \
                                                         itk::MultiThreaderBase *,                                     \
                                                         itk::ProcessObject *);
DCISO_INSTANTIATE_CONFORMING(unsigned char)
DCISO_INSTANTIATE_CONFORMING(short)
DCISO_INSTANTIATE_CONFORMING(unsigned short)
DCISO_INSTANTIATE_CONFORMING(float)
DCISO_INSTANTIATE_CONFORMING(double)
#undef DCISO_INSTANTIATE_CONFORMING
} // namespace dciso
