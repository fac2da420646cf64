#ifndef dcisoSurfaceStage_h
#define dcisoSurfaceStage_h

#include "dcisoArguments.h"
#include "dcisoConnectednessPair.h"
#include "dcisoDelaunayTriangulation.h"
#include "dcisoIsoSurfaceExtractor.h"
#include "dcisoMeshTypes.h"
#include "dcisoMedialBalls.h"
#include "dcisoMeshQuality.h"

#include <nlohmann/json_fwd.hpp>

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace dciso::cli
{
/** Seconds since `start`, for the reports' timings. */
inline double SecondsSince(std::chrono::steady_clock::time_point start)
{
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/** The process's peak resident memory so far, in MB (getrusage). */
double PeakResidentMegabytes();

/** \brief The seconds each stage took and the process's peak resident memory once it ended, in
 * the order of the stages: the reports' timings_s and peak_memory_mb. The peak never falls, so
 * the stage after which it grows is the one that holds the most. */
class StageLog
{
public:
  void Mark(const std::string & stage, std::chrono::steady_clock::time_point start);
  double Seconds(const std::string & stage) const;
  /** Writes timings_s and peak_memory_mb into `report`. */
  void Report(nlohmann::json & report) const;

private:
  struct Entry
  {
    std::string stage;
    double seconds, peakMegabytes;
  };
  std::vector<Entry> m_Entries;
};

/** The options of every command that starts from an iso-surface (surface, volume, skeleton,
 * thickness, run), after its own. */
std::vector<OptionSpec> SurfaceOptions(std::vector<OptionSpec> own);

/** What the filter reports about the surface it built. */
struct SurfaceCounts
{
  std::uint64_t surfaceCubes{ 0 }, tubes{ 0 }, tieTriangles{ 0 }, triangulationFailures{ 0 };
  std::uint64_t conformingLoops{ 0 }, nonConformingLoops{ 0 }, steinerPoints{ 0 }, mergedPatches{ 0 },
    subdividedPatches{ 0 }, delaunayFacets{ 0 }, edgeSplits{ 0 }, cornerRingRepairs{ 0 }, mergesWithNewPoints{ 0 },
    untangledLoops{ 0 }, subdivisionPointsTakenBack{ 0 };
  double conformingSeconds{ 0 }, triangulationSeconds{ 0 }, refinementSeconds{ 0 };
};

/** The surface of an image, and what the later stages need from the image: its grid and which
 * voxels are inner. */
struct SurfaceStage
{
  std::string input;
  bool byLabel{ false };
  double level{ 0 };
  ConnectednessPair pair{ ConnectednessPair::Pair6_18 };
  TriangulationMode mode{ TriangulationMode::Conforming };
  SurfaceMesh::Pointer mesh;
  std::shared_ptr<const DelaunayTriangulation> delaunay;
  SurfaceCounts counts;
  VoxelGrid grid;
  std::vector<std::uint8_t> inner;
  /** The largest spacing (mm). */
  double voxelSize{ 1 };
  /** The work units of the surface filter (--threads, else ITK's default: the cores), which the
   * later stages use too. */
  unsigned threads{ 1 };
  /** "read" and "surface". */
  StageLog log;
};

/** Checks the options of SurfaceOptions (level or label, pair, mode, threads), reads the image,
 * refuses NaN voxels, a level outside the data range, a non-orthogonal direction and an empty
 * surface, and builds the surface. With `needsConforming` the hull mode is a usage error (the
 * volume and the skeleton need every triangle a Delaunay facet), and a surface left with
 * non-conforming loops is refused. */
SurfaceStage RunSurfaceStage(const Arguments & args, const std::string & command, bool needsConforming);

/** The surface part of a report: the parameters and the filter's counts. */
void ReportSurfaceStage(const SurfaceStage & stage, nlohmann::json & report);

/** The shape of a mesh's elements (dciso::MeshQuality) as a report's "surface_quality" or
 * "tetrahedra_quality": with the shortest edge in voxels too (of the grid's smallest spacing). */
nlohmann::json ReportMeshQuality(const MeshQuality & quality, const VoxelGrid & grid);

/** Where the Steiner points of a conforming surface lie: "steiner_points_per_cube", the grid cubes
 * that hold one or more (by the floor of their index coordinates; the Steiner points are the
 * surface's last points) and the one that holds the most, with its first voxel's index. */
void ReportSteinerPointsPerCube(const SurfaceStage & stage, const std::vector<double> & points, nlohmann::json & j);

/** Throws UsageError unless `path` ends in one of `extensions` ("output mesh 'x': use ..."). */
void CheckExtension(const std::string & what, const std::string & path, const std::vector<std::string> & extensions);
} // namespace dciso::cli

#endif
