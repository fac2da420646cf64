#include "dcisoArguments.h"
#include "dcisoAtomicOutput.h"
#include "dcisoCommands.h"
#include "dcisoCrossingTriangles.h"
#include "dcisoDelaunayTriangulation.h"
#include "dcisoSurfaceStage.h"
#include "dcisoDigitalTopology.h"
#include "dcisoMeshBridge.h"
#include "dcisoSurfaceMeshAnalysis.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <array>
#include <map>
#include <chrono>
#include <iostream>

namespace dciso::cli
{
namespace
{
const char * const Summary =
  "Extracts the iso-surface of Attali & Lachaud (1999): a closed, oriented triangle surface separating the\n"
  "inner voxels (value >= C, or == N with --label) from the others, with the topology of the chosen\n"
  "connectedness pair (inner,outer). Coordinates are physical (spacing, origin, direction).";

Arguments MakeArguments()
{
  return Arguments(
    "surface", SurfaceOptions({ { "-o", "MESH", "output mesh: .vtp .vtu .vtk .obj .ply .stl .off" } }), { "IMAGE" });
}

/** The Delaunay conformity of the file as written, and what it was measured on; and the pairs of
 * triangles that cross, on the surface's doubles. */
struct WrittenConformity
{
  dciso::DelaunayConformity conformity;
  std::string measuredOn;
  std::size_t crossingPairs{ 0 };
};

/** Does the triangulation hold, as its vertex i, exactly the doubles of point i? */
bool HoldsThePoints(const dciso::DelaunayTriangulation & delaunay, const std::vector<double> & points)
{
  const std::size_t n = points.size() / 3;
  if (delaunay.NumberOfVertices() != n)
  {
    return false;
  }
  for (std::size_t v = 0; v < n; ++v)
  {
    const auto p = delaunay.VertexPoint(static_cast<std::uint32_t>(v));
    if (p[0] != points[3 * v] || p[1] != points[3 * v + 1] || p[2] != points[3 * v + 2])
    {
      return false;
    }
  }
  return true;
}

/** STL stores float coordinates and no shared vertices: its readers merge equal points. The
 * share of facets among the triangles as a reader gets them back (a triangle whose corners merged
 * is no facet). */
dciso::DelaunayConformity ConformityAfterRoundingToFloat(const std::vector<double> & points,
                                                         const std::vector<std::uint32_t> & triangles)
{
  std::map<std::array<float, 3>, std::uint32_t> unique;
  std::vector<double> rounded;
  std::vector<std::uint32_t> id(points.size() / 3);
  for (std::size_t v = 0; v < id.size(); ++v)
  {
    const std::array<float, 3> key{ float(points[3 * v]), float(points[3 * v + 1]), float(points[3 * v + 2]) };
    const auto [it, added] = unique.emplace(key, static_cast<std::uint32_t>(rounded.size() / 3));
    if (added)
    {
      // One push_back per coordinate: GCC 12.2 at -O2 loses the rounding to float when the three
      // converted values go through insert(end, { ... }) (seen here: x and y kept their doubles).
      for (const float c : key)
      {
        rounded.push_back(static_cast<double>(c));
      }
    }
    id[v] = it->second;
  }
  std::vector<std::uint32_t> kept;
  std::size_t collapsed = 0;
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    const std::uint32_t a = id[triangles[t]], b = id[triangles[t + 1]], c = id[triangles[t + 2]];
    if (a == b || b == c || a == c)
    {
      ++collapsed;
      continue;
    }
    kept.insert(kept.end(), { a, b, c });
  }
  dciso::DelaunayConformity conformity = dciso::MeasureDelaunayConformity(rounded, kept);
  conformity.triangles += collapsed;
  return conformity;
}

/** The report measures the file the user gets: the written coordinates, after the rounding of the
 * output format. Where the format keeps doubles, the conforming mode's own triangulation holds
 * those very doubles (checked here, point by point); else a fresh triangulation is built. */
WrittenConformity MeasureWrittenConformity(const dciso::DelaunayTriangulation * delaunay,
                                           const std::vector<double> & points,
                                           const std::vector<std::uint32_t> & triangles,
                                           const std::string & extension)
{
  WrittenConformity written;
  // The triangulation of the doubles: the filter's if it holds them, else a fresh one.
  const bool filters = delaunay != nullptr && HoldsThePoints(*delaunay, points);
  std::shared_ptr<const dciso::DelaunayTriangulation> fresh;
  if (!filters)
  {
    fresh = dciso::DelaunayTriangulation::Build(points.data(), points.size() / 3, true);
  }
  const dciso::DelaunayTriangulation & ofTheDoubles = filters ? *delaunay : *fresh;
  // Two facets of one triangulation never cross: the triangles that are not facets are the only
  // ones that may (none where all are facets), each tested against the triangles near it.
  std::vector<std::uint32_t> nonFacets;
  const dciso::DelaunayConformity onTheDoubles = dciso::MeasureDelaunayConformity(ofTheDoubles, triangles, &nonFacets);
  written.crossingPairs = dciso::CountCrossingTrianglePairs(points, triangles, nonFacets);
  if (extension == ".stl")
  {
    written.conformity = ConformityAfterRoundingToFloat(points, triangles);
    written.measuredOn = "written coordinates rounded to float (.stl stores float), a fresh Delaunay triangulation";
  }
  else
  {
    written.conformity = onTheDoubles;
    written.measuredOn =
      filters ? "written coordinates, double (the filter's Delaunay triangulation holds exactly these points)"
              : "written coordinates, double, a fresh Delaunay triangulation";
  }
  return written;
}

} // namespace

int RunSurface(const std::vector<std::string> & argv)
{
  Arguments args = MakeArguments();
  args.Parse(argv);
  if (args.HelpRequested())
  {
    std::cout << args.Usage(Summary);
    return 0;
  }
  if (!args.Has("-o"))
  {
    throw UsageError("'dciso surface' needs an output mesh: -o MESH");
  }
  const std::string output = args.Get("-o");
  CheckExtension("output mesh", output, dciso::SupportedMeshExtensions());
  const SurfaceStage stage = RunSurfaceStage(args, "surface", false);
  const auto * mesh = stage.mesh.GetPointer();
  const SurfaceCounts & counts = stage.counts;
  const bool conforming = stage.mode == dciso::TriangulationMode::Conforming;
  auto start = std::chrono::steady_clock::now();
  const auto [points, triangles] = dciso::ToArrays(mesh);
  const auto report = dciso::AnalyzeSurfaceMesh(points, triangles);
  const auto & size = stage.grid.size;
  const long long digital = dciso::DigitalEulerCharacteristic(stage.inner, { size[0], size[1], size[2] }, stage.pair);
  const auto [conformity, measuredOn, crossingPairs] =
    MeasureWrittenConformity(stage.delaunay.get(), points, triangles, dciso::LowerCaseExtension(output));
  const dciso::MeshQuality quality = dciso::TriangleQuality(points, triangles);
  const double analysisSeconds = SecondsSince(start);
  if (conforming && counts.nonConformingLoops > 0)
  {
    std::cerr << "dciso surface: warning: " << counts.nonConformingLoops
              << " loop(s) kept triangles that are not Delaunay facets ("
              << mesh->GetNumberOfCells() - counts.delaunayFacets << " of " << mesh->GetNumberOfCells()
              << " triangles); the surface is still a closed oriented manifold, but "
              << (crossingPairs > 0 ? std::to_string(crossingPairs) + " pair(s) of its triangles cross each other"
                                    : std::string("none of its triangles cross each other"))
              << ", and the volume and skeleton stages will refuse it\n";
  }
  if (dciso::LowerCaseExtension(output) == ".stl" && conformity.facets < conformity.triangles)
  {
    std::cerr << "dciso surface: warning: .stl stores float coordinates; after that rounding "
              << conformity.triangles - conformity.facets << " of " << conformity.triangles
              << " triangles are no longer Delaunay facets (" << 100.0 * conformity.FacetShare()
              << " % are). Write .vtp, .ply, .obj or .off to keep the doubles\n";
  }
  start = std::chrono::steady_clock::now();
  dciso::WriteMesh(mesh, output);
  const double writeSeconds = SecondsSince(start);

  std::cout << "wrote " << output << ": " << report.numberOfPoints << " vertices, " << report.numberOfTriangles
            << " triangles, area " << report.area << " mm^2, volume " << report.volume << " mm^3, Euler "
            << report.eulerCharacteristic << " (" << report.Summary() << "; digital topology predicts " << 2 * digital
            << "); Delaunay facets " << conformity.facets << " of " << conformity.triangles << " ("
            << 100.0 * conformity.FacetShare() << " %)"
            << (conforming ? ", Steiner points " + std::to_string(counts.steinerPoints) : std::string())
            << (conformity.facets < conformity.triangles
                  ? "; pairs of triangles that cross: " + std::to_string(crossingPairs)
                  : std::string())
            << "\n";
  if (args.Has("--report"))
  {
    nlohmann::json j;
    ReportSurfaceStage(stage, j);
    j["output"] = output;
    j["vertices"] = report.numberOfPoints;
    j["triangles"] = report.numberOfTriangles;
    j["edges"] = report.numberOfEdges;
    j["area_mm2"] = report.area;
    j["enclosed_volume_mm3"] = report.volume;
    j["euler_characteristic"] = report.eulerCharacteristic;
    j["euler_characteristic_digital"] = 2 * digital;
    j["connected_components"] = report.connectedComponents;
    j["closed_oriented_manifold"] = report.IsClosedOrientedManifold();
    j["defects"] = report.Summary();
    j["degenerate_triangles"] = report.degenerateTriangles;
    j["delaunay_facets"] = conformity.facets;
    j["delaunay_facet_share"] = conformity.FacetShare();
    j["delaunay_measured_on"] = measuredOn;
    j["delaunay_edges"] = conformity.delaunayEdges;
    j["delaunay_edge_share"] = conformity.EdgeShare();
    j["crossing_triangle_pairs"] = crossingPairs;
    j["surface_quality"] = ReportMeshQuality(quality, stage.grid);
    if (conforming)
    {
      ReportSteinerPointsPerCube(stage, points, j);
    }
    j["timings_s"] = { { "read", stage.log.Seconds("read") },
                       { "surface", stage.log.Seconds("surface") },
                       { "conforming_within_surface", counts.conformingSeconds },
                       { "triangulation_within_surface", counts.triangulationSeconds },
                       { "refinement_within_surface", counts.refinementSeconds },
                       { "analysis", analysisSeconds },
                       { "write", writeSeconds } };
    j["peak_memory_mb"] = PeakResidentMegabytes();
    dciso::WriteTextFileAtomically(args.Get("--report"), j.dump(2) + "\n");
    std::cout << "wrote " << args.Get("--report") << "\n";
  }
  return 0;
}

} // namespace dciso::cli
