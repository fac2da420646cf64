#include "dcisoSurfaceStage.h"

#include "dcisoAtomicOutput.h"
#include "dcisoImageIO.h"
#include "dcisoProgress.h"
#include "dcisoResourceChecks.h"
#include "itkDelaunayConformingIsoSurfaceFilter.h"

#include <nlohmann/json.hpp>
#include <sys/resource.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <map>
#include <sstream>

namespace dciso::cli
{
namespace
{
struct SurfaceJob
{
  const Arguments & args;
  SurfaceStage & stage;
  std::string command;

  template<typename TPixel>
  void operator()() const
  {
    using ImageType = itk::Image<TPixel, 3>;
    auto start = std::chrono::steady_clock::now();
    const auto image = ReadScalarImage<TPixel>(stage.input);
    const auto stats = ComputeValueStatistics<TPixel>(image);
    stage.log.Mark("read", start);
    if (stats.nanVoxels > 0)
    {
      throw std::runtime_error("image '" + stage.input + "' has " + std::to_string(stats.nanVoxels) +
                               " NaN voxels; replace them (e.g. by the background value) first");
    }
    if (stats.infiniteVoxels > 0)
    {
      // No C-vertex can be interpolated towards an infinite value.
      throw std::runtime_error("image '" + stage.input + "' has " + std::to_string(stats.infiniteVoxels) +
                               " infinite voxels; replace them (e.g. by the largest finite value) first");
    }
    const double level = stage.level;
    if (!(level >= stats.minimum && level <= stats.maximum))
    {
      std::ostringstream message;
      message << (stage.byLabel ? "label " : "level ") << level << " is outside the data range [" << stats.minimum
              << ", " << stats.maximum << "] of '" << stage.input << "': the surface would be "
              << (level < stats.minimum && !stage.byLabel ? "the image border" : "empty");
      throw std::runtime_error(message.str());
    }
    start = std::chrono::steady_clock::now();
    auto filter = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
    filter->SetInput(image);
    filter->SetLevel(level);
    filter->SetSelectLabel(stage.byLabel);
    filter->SetLabel(level);
    filter->SetConnectednessPair(stage.pair);
    filter->SetTriangulationMode(stage.mode);
    if (args.Has("--threads"))
    {
      filter->SetNumberOfWorkUnits(static_cast<unsigned>(args.GetInteger("--threads", 1, 1, 1024)));
    }
    stage.threads = filter->GetNumberOfWorkUnits();
    auto progress = ProgressBar::Attach(filter, "surface", args.Has("--quiet"));
    filter->Update();
    stage.log.Mark("surface", start);
    stage.mesh = filter->GetOutput();
    stage.delaunay = filter->GetDelaunayTriangulation();
    if (stage.mesh->GetNumberOfCells() == 0)
    {
      throw std::runtime_error("the surface is empty: no voxel of '" + stage.input +
                               "' is inner at this level; nothing written");
    }
    SurfaceCounts & c = stage.counts;
    c.surfaceCubes = filter->GetNumberOfSurfaceCubes();
    c.tubes = filter->GetNumberOfTubes();
    c.tieTriangles = filter->GetNumberOfTieTriangles();
    c.triangulationFailures = filter->GetNumberOfTriangulationFailures();
    c.conformingLoops = filter->GetNumberOfConformingLoops();
    c.nonConformingLoops = filter->GetNumberOfNonConformingLoops();
    c.steinerPoints = filter->GetNumberOfSteinerPoints();
    c.mergedPatches = filter->GetNumberOfMergedPatches();
    c.edgeSplits = filter->GetNumberOfEdgeSplits();
    c.cornerRingRepairs = filter->GetNumberOfCornerRingRepairs();
    c.mergesWithNewPoints = filter->GetNumberOfMergesWithNewPoints();
    c.untangledLoops = filter->GetNumberOfUntangledLoops();
    c.subdivisionPointsTakenBack = filter->GetNumberOfSubdivisionPointsTakenBack();
    c.subdividedPatches = filter->GetNumberOfSubdividedPatches();
    c.delaunayFacets = filter->GetNumberOfDelaunayFacets();
    c.conformingSeconds = filter->GetConformingSeconds();
    c.triangulationSeconds = filter->GetTriangulationSeconds();
    c.refinementSeconds = filter->GetRefinementSeconds();
    // The grid and the inner voxels, for the medial balls (thickness, reconstruction).
    const auto size = image->GetLargestPossibleRegion().GetSize();
    std::array<double, 3> spacing, origin;
    std::array<std::array<double, 3>, 3> direction;
    for (unsigned i = 0; i < 3; ++i)
    {
      spacing[i] = image->GetSpacing()[i];
      origin[i] = image->GetOrigin()[i];
      for (unsigned j = 0; j < 3; ++j)
      {
        direction[i][j] = image->GetDirection()[i][j];
      }
    }
    stage.grid.size = { size[0], size[1], size[2] };
    stage.grid.geometry = IndexToPhysical(origin, spacing, direction);
    stage.voxelSize = *std::max_element(spacing.begin(), spacing.end());
    stage.inner.resize(image->GetBufferedRegion().GetNumberOfPixels());
    for (std::size_t i = 0; i < stage.inner.size(); ++i)
    {
      const double v = static_cast<double>(image->GetBufferPointer()[i]);
      stage.inner[i] = stage.byLabel ? v == level : v >= level;
    }
  }
};
} // namespace

std::vector<OptionSpec> SurfaceOptions(std::vector<OptionSpec> own)
{
  const std::vector<OptionSpec> surface{
    { "--level", "C", "inner voxels have value >= C (required unless --label)" },
    { "--label", "N", "inner voxels have value == N (a label of a segmentation)" },
    { "--connectivity", "K,L", "connectedness pair: 6,18 6,26 18,6 26,6 (default 6,18)" },
    { "--triangulation", "MODE", "conforming (default: every triangle a Delaunay facet) or hull" },
    { "--report", "FILE.json", "write counts, measures and timings" },
    { "--threads", "N", "work units (default: all cores)" },
    { "--quiet", "", "no progress bar" }
  };
  own.insert(own.end(), surface.begin(), surface.end());
  return own;
}

void CheckExtension(const std::string & what, const std::string & path, const std::vector<std::string> & extensions)
{
  if (std::find(extensions.begin(), extensions.end(), LowerCaseExtension(path)) == extensions.end())
  {
    std::string list;
    for (std::size_t i = 0; i < extensions.size(); ++i)
    {
      list += (i == 0 ? "" : i + 1 == extensions.size() ? " or " : ", ") + extensions[i];
    }
    throw UsageError(what + " '" + path + "': use " + list);
  }
}

SurfaceStage RunSurfaceStage(const Arguments & args, const std::string & command, bool needsConforming)
{
  if (args.Has("--level") == args.Has("--label"))
  {
    throw UsageError("'dciso " + command + "' needs exactly one of --level C or --label N");
  }
  SurfaceStage stage;
  stage.input = args.Positionals()[0];
  stage.byLabel = args.Has("--label");
  stage.level = args.GetDouble(stage.byLabel ? "--label" : "--level", 0);
  try
  {
    stage.pair = ParseConnectednessPair(args.Get("--connectivity", "6,18"));
    stage.mode = ParseTriangulationMode(args.Get("--triangulation", "conforming"));
  }
  catch (const std::invalid_argument & e)
  {
    throw UsageError(e.what());
  }
  if (needsConforming && stage.mode != TriangulationMode::Conforming)
  {
    throw UsageError("'dciso " + command +
                     "' needs the conforming triangulation: the inner cells are defined only when every surface "
                     "triangle is a Delaunay facet");
  }
  if (args.Has("--threads"))
  {
    args.GetInteger("--threads", 1, 1, 1024); // usage check before the image is read
  }
  const auto info = ReadImageInformation(stage.input);
  try
  {
    CheckDirectionIsOrthogonal(info.direction);
  }
  catch (const std::invalid_argument & e)
  {
    throw std::runtime_error("image '" + stage.input + "': " + e.what());
  }
  DispatchScalarPixelType(info.pixelType, SurfaceJob{ args, stage, command });
  if (needsConforming && stage.counts.nonConformingLoops > 0)
  {
    throw std::runtime_error(std::to_string(stage.counts.nonConformingLoops) +
                             " loop(s) of the surface kept triangles that are not Delaunay facets (" +
                             std::to_string(stage.mesh->GetNumberOfCells() - stage.counts.delaunayFacets) +
                             " triangles): the inner cells are not defined; nothing written");
  }
  return stage;
}

double PeakResidentMegabytes()
{
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return double(usage.ru_maxrss) / 1024.0; // kB on Linux
}

void StageLog::Mark(const std::string & stage, std::chrono::steady_clock::time_point start)
{
  m_Entries.push_back({ stage, SecondsSince(start), PeakResidentMegabytes() });
}

double StageLog::Seconds(const std::string & stage) const
{
  for (const Entry & e : m_Entries)
  {
    if (e.stage == stage)
    {
      return e.seconds;
    }
  }
  return 0.0;
}

void StageLog::Report(nlohmann::json & report) const
{
  for (const Entry & e : m_Entries)
  {
    report["timings_s"][e.stage] = e.seconds;
    report["peak_memory_mb"][e.stage] = e.peakMegabytes;
  }
}

void ReportSurfaceStage(const SurfaceStage & stage, nlohmann::json & j)
{
  j["input"] = stage.input;
  j[stage.byLabel ? "label" : "level"] = stage.level;
  j["connectivity"] = ToString(stage.pair);
  j["triangulation"] = stage.mode == TriangulationMode::Hull ? "hull" : "conforming";
  const SurfaceCounts & c = stage.counts;
  j["surface_cubes"] = c.surfaceCubes;
  j["tubes"] = c.tubes;
  j["tie_triangles"] = c.tieTriangles;
  j["triangulation_failures"] = c.triangulationFailures;
  if (stage.mode == TriangulationMode::Conforming)
  {
    j["steiner_points"] = c.steinerPoints;
    j["edge_splits"] = c.edgeSplits;
    j["corner_ring_repairs"] = c.cornerRingRepairs;
    j["merged_patches"] = c.mergedPatches;
    j["merges_with_new_points"] = c.mergesWithNewPoints;
    j["untangled_loops"] = c.untangledLoops;
    j["subdivision_points_taken_back"] = c.subdivisionPointsTakenBack;
    j["subdivided_patches"] = c.subdividedPatches;
    j["non_conforming_loops"] = c.nonConformingLoops;
    j["conforming_loops"] = c.conformingLoops;
  }
}
nlohmann::json ReportMeshQuality(const MeshQuality & q, const VoxelGrid & grid)
{
  const auto & spacing = grid.geometry.Spacing();
  const double smallestSpacing = *std::min_element(spacing.begin(), spacing.end());
  nlohmann::json j{ { "elements", q.elements },
                    { "shortest_edge_mm", q.shortestEdge },
                    { "shortest_edge_voxels", q.shortestEdge / smallestSpacing },
                    { "longest_edge_mm", q.longestEdge },
                    { "smallest_angle_deg", q.smallestAngle },
                    { "largest_angle_deg", q.largestAngle },
                    { "smallest_angle_histogram",
                      { { "bin_deg", AngleBinWidthDegrees }, { "counts", q.smallestAngleHistogram } } } };
  if (q.largestRadiusRatio > 0)
  {
    j["largest_radius_ratio"] = q.largestRadiusRatio;
  }
  return j;
}

namespace
{
/** How near (in voxels) an index coordinate must be to a whole number for a point to count as on
 * that grid plane: far above the rounding of the physical-to-index map (1e-15 voxels times the
 * index), far below any distance the refinement puts between a Steiner point and a face. */
constexpr double OnGridPlane = 1e-9;
} // namespace

void ReportSteinerPointsPerCube(const SurfaceStage & stage, const std::vector<double> & points, nlohmann::json & j)
{
  const std::size_t n = points.size() / 3, steiner = std::min<std::size_t>(stage.counts.steinerPoints, n);
  std::map<std::array<long long, 3>, std::size_t> perCube;
  for (std::size_t p = n - steiner; p < n; ++p)
  {
    const auto index = stage.grid.geometry.Inverse({ points[3 * p], points[3 * p + 1], points[3 * p + 2] });
    // A point on a cube face (a midpoint of a C-edge there) goes to the cube above it, whatever the
    // last bit of its index coordinate.
    std::array<long long, 3> cube;
    for (int a = 0; a < 3; ++a)
    {
      const double nearest = std::round(index[a]);
      cube[a] = static_cast<long long>(std::abs(index[a] - nearest) <= OnGridPlane ? nearest : std::floor(index[a]));
    }
    ++perCube[cube];
  }
  auto most = perCube.cend();
  for (auto it = perCube.cbegin(); it != perCube.cend(); ++it)
  {
    most = most == perCube.cend() || it->second > most->second ? it : most;
  }
  j["steiner_points_per_cube"] = { { "cubes", perCube.size() },
                                   { "most_in_one_cube", most == perCube.cend() ? 0 : most->second },
                                   { "cube_with_most",
                                     most == perCube.cend() ? nlohmann::json(nullptr) : nlohmann::json(most->first) } };
}
} // namespace dciso::cli
