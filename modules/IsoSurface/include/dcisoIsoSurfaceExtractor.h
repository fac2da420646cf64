#ifndef dcisoIsoSurfaceExtractor_h
#define dcisoIsoSurfaceExtractor_h

#include "dcisoConnectednessPair.h"
#include "dcisoDelaunayConformity.h"
#include "dcisoIndexToPhysical.h"
#include "dcisoLargeArrayAllocator.h"
#include "dcisoSurfaceCubeRecords.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

namespace itk
{
class MultiThreaderBase;
class ProcessObject;
} // namespace itk

namespace dciso
{
class CubeConfigurationTable;
class DelaunayTriangulation;

/** How the C-loops are triangulated. */
enum class TriangulationMode
{
  /** The paper's rule: each loop on its local C-convex hull, decided by exact orientation tests. */
  Hull,
  /** The same C-loops, each triangulated with facets of the 3D Delaunay triangulation of all
   * C-vertices where such a triangulation exists (see docs/design-conforming.md). The Conformity
   * module does it: ExtractConformingIsoSurface. */
  Conforming
};

/** A C-vertex never sits on a voxel: the edge parameter t is clamped into [eps, 1 - eps]. */
constexpr double EdgeParameterEpsilon = 1.0 / 1024.0;

struct IsoSurfaceParameters
{
  /** Inner voxels: value >= Level. */
  double level{ 0.0 };
  ConnectednessPair pair{ ConnectednessPair::Pair6_18 };
  TriangulationMode mode{ TriangulationMode::Hull };
  /** When true, inner voxels are those with value == Label, and C-vertices sit at edge midpoints. */
  bool selectLabel{ false };
  double label{ 1.0 };
  /** Index to physical coordinates (origin, spacing, direction). The output points are
   * geometry.Apply(index point), and every Delaunay computation of the conforming mode (the
   * triangulation, the facet tests, the Steiner points) runs on those very doubles. The
   * combinatorics (C-vertices, C-edges, C-loops) and the hull rule's exact predicates stay in index
   * space: they are affine invariant. */
  IndexToPhysical geometry;
};

/** A triangle surface in physical coordinates: IsoSurfaceParameters::geometry applied to the
 * continuous index coordinates of its vertices (voxel centres at integers). */
struct IsoSurfaceMesh
{
  /** x, y, z per vertex, physical. One C-vertex per grid edge; ids go by plane z, then the plane's
   * x- and y-edges by (y, x, axis), then its z-edges by (y, x); Steiner points follow. */
  LargeArray<double> points;
  /** Three vertex ids per triangle, oriented outward in index space (reverse them when
   * geometry.Flips()). */
  LargeArray<std::uint32_t> triangles;
  std::uint64_t surfaceCubes{ 0 };
  std::uint64_t loopsOfFourOrMore{ 0 };
  std::uint64_t tubes{ 0 };
  /** Triangles chosen through an exact tie of the hull test (coplanar C-vertices). */
  std::uint64_t tieTriangles{ 0 };
  /** Loops for which no hull triangulation passed (never observed; a fan was used). */
  std::uint64_t triangulationFailures{ 0 };

  // Conforming mode only: filled by the Conformity module (ConformingStep).
  /** The Delaunay triangulation of the output points (vertex i is points[3i..3i+2], the same
   * doubles), for the next stages. */
  std::shared_ptr<DelaunayTriangulation> delaunay;
  /** Loops of 4 or more (and tubes) triangulated with Delaunay facets, and those that could not be. */
  std::uint64_t conformingLoops{ 0 };
  std::uint64_t nonConformingLoops{ 0 };
  /** Steiner points added so that every triangle is a Delaunay facet (appended after the C-vertices),
   * the loops still not conforming after the refinement, the patches of several loops it
   * triangulated again together, and the rounds it took. */
  std::uint64_t steinerPoints{ 0 };
  std::uint64_t residualNonConformingLoops{ 0 };
  std::uint64_t mergedPatches{ 0 };
  std::uint64_t subdividedPatches{ 0 };
  /** Three of the refinement's strategies at work (SteinerRefinementOutcome). */
  std::uint64_t cornerRingRepairs{ 0 };
  std::uint64_t mergesWithNewPoints{ 0 };
  std::uint64_t untangledLoops{ 0 };
  std::uint64_t subdivisionPointsTakenBack{ 0 };
  std::uint64_t edgeSplits{ 0 };
  int refinementRounds{ 0 };
  /** The share of the final triangles that are Delaunay facets (triangles and facets; the edge
   * counts are left at 0 here, MeasureDelaunayConformity gives them). */
  DelaunayConformity conformity;
  /** The whole conforming step (the triangulation, the cubes' loops on it, the Steiner refinement),
   * and in it the triangulation with its facet index, and the refinement. */
  double conformingSeconds{ 0.0 };
  double triangulationSeconds{ 0.0 };
  double refinementSeconds{ 0.0 };

  std::size_t NumberOfPoints() const { return points.size() / 3; }
  std::size_t NumberOfTriangles() const { return triangles.size() / 3; }
};

/** \brief What the conforming mode does to the extracted surface, as the extractor sees it (the
 * Conformity module implements it; this module knows no Delaunay triangulation).
 *
 * It runs once every slab is written, while the points are still in index coordinates (the
 * extractor makes them physical afterwards, Steiner points included), with the record of every
 * surface cube in output order: chunkCubes[k] to chunkCubes[k + 1] are those of chunk k of the
 * extractor's slabs, which may be worked on in parallel. */
class ConformingStep
{
public:
  virtual ~ConformingStep() = default;
  virtual void Run(IsoSurfaceMesh & mesh,
                   SurfaceCubeRecords & cubes,
                   const std::vector<std::uint64_t> & chunkCubes,
                   const CubeConfigurationTable & table,
                   const IsoSurfaceParameters & parameters,
                   itk::MultiThreaderBase * threader,
                   itk::ProcessObject * progress) const = 0;
};

/** \brief The iso-surface of section 3 over a whole image.
 *
 * `buffer` holds size[0] * size[1] * size[2] voxels, x fastest. Voxels outside the image are
 * outer, so the surface is always closed; a C-vertex between a border voxel and the outside sits
 * half a voxel out. The work runs in slabs of z on `threader` (may be null: one thread); the
 * result is the same for any number of threads. `progress` (may be null) receives ITK progress
 * events. Throws std::invalid_argument on NaN or infinite voxels, and in conforming mode without a
 * `conforming` step (ExtractConformingIsoSurface passes one). */
template<typename TPixel>
IsoSurfaceMesh ExtractIsoSurface(const TPixel * buffer,
                                 const std::array<std::size_t, 3> & size,
                                 const IsoSurfaceParameters & parameters,
                                 itk::MultiThreaderBase * threader,
                                 itk::ProcessObject * progress,
                                 const ConformingStep * conforming = nullptr);

} // namespace dciso

#endif
