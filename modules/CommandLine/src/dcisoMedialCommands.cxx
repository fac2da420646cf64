// `dciso volume`, `dciso skeleton`, `dciso thickness` and `dciso run`: the stages after the surface
// (section 4 of Attali & Lachaud), on the surface's own Delaunay triangulation.
#include "dcisoArguments.h"
#include "dcisoAtomicOutput.h"
#include "dcisoLargeArrayAllocator.h"
#include "dcisoCommands.h"
#include "dcisoMedialBalls.h"
#include "dcisoMeshBridge.h"
#include "dcisoSurfaceMeshAnalysis.h"
#include "dcisoSurfaceStage.h"
#include "dcisoThicknessImage.h"
#include "dcisoVoronoiSkeleton.h"
#include "dcisoInnerCells.h"

#include <itkImage.h>
#include <itkImageFileWriter.h>
#include <nlohmann/json.hpp>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkDoubleArray.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <functional>
#include <iostream>

namespace dciso::cli
{
namespace
{
/** How the skeleton is pruned: by lambda (mm), by angle (degrees), or not at all. Without a
 * threshold given, the default lambda, capped by the object's mean thickness once it is known. */
struct Pruning
{
  bool enabled{ true };
  bool byDefault{ true };
  PruningScore score{ PruningScore::Lambda };
  double threshold{ 0 };
  std::string Describe() const
  {
    if (!enabled)
      return "none";
    return score == PruningScore::Lambda ? "lambda < " + std::to_string(threshold) + " mm"
                                         : "angle < " + std::to_string(threshold) + " degrees";
  }
};

Pruning ParsePruning(const Arguments & args, double voxelSize)
{
  const int given = int(args.Has("--prune-lambda")) + int(args.Has("--prune-angle")) + int(args.Has("--no-prune"));
  if (given > 1)
  {
    throw UsageError("give at most one of --prune-lambda, --prune-angle and --no-prune");
  }
  Pruning p;
  p.threshold = DefaultPruningLambda(voxelSize);
  if (args.Has("--no-prune"))
  {
    p.enabled = false;
  }
  else if (args.Has("--prune-lambda"))
  {
    p.byDefault = false;
    p.threshold = args.GetDouble("--prune-lambda", 0);
    if (!(p.threshold >= 0))
      throw UsageError("option '--prune-lambda' expects a length in mm, 0 or more");
  }
  else if (args.Has("--prune-angle"))
  {
    p.byDefault = false;
    p.score = PruningScore::Angle;
    p.threshold = args.GetDouble("--prune-angle", 0);
    if (!(p.threshold >= 0 && p.threshold <= 180))
      throw UsageError("option '--prune-angle' expects degrees between 0 and 180");
  }
  return p;
}

/** The skeleton as polygons and dangling edges, with the radius per point and lambda and the
 * angle per cell; .vtp or .vtk. */
void WriteSkeleton(const VoronoiSkeleton & s, const std::string & path)
{
  auto poly = vtkSmartPointer<vtkPolyData>::New();
  auto points = vtkSmartPointer<vtkPoints>::New();
  points->SetDataTypeToDouble();
  points->SetNumberOfPoints(static_cast<vtkIdType>(s.NumberOfVertices()));
  for (std::size_t v = 0; v < s.NumberOfVertices(); ++v)
  {
    points->SetPoint(static_cast<vtkIdType>(v), &s.points[3 * v]);
  }
  poly->SetPoints(points);
  auto radius = vtkSmartPointer<vtkDoubleArray>::New();
  radius->SetName("radius");
  for (const double r : s.radii)
    radius->InsertNextValue(r);
  poly->GetPointData()->AddArray(radius);
  poly->GetPointData()->SetActiveScalars("radius");
  // VTK orders cell data as vertices, lines, then polygons.
  auto lines = vtkSmartPointer<vtkCellArray>::New();
  auto polys = vtkSmartPointer<vtkCellArray>::New();
  auto lambda = vtkSmartPointer<vtkDoubleArray>::New();
  auto angle = vtkSmartPointer<vtkDoubleArray>::New();
  lambda->SetName("lambda");
  angle->SetName("angle");
  const std::vector<char> bounds = s.BoundingEdges();
  const auto dangling = static_cast<vtkIdType>(std::count(bounds.begin(), bounds.end(), 0));
  lines->AllocateExact(dangling, 2 * dangling);
  polys->AllocateExact(static_cast<vtkIdType>(s.NumberOfPolygons()), static_cast<vtkIdType>(s.polygonVertices.size()));
  for (std::size_t e = 0; e < s.NumberOfEdges(); ++e)
  {
    if (!bounds[e])
    {
      const vtkIdType ids[2] = { s.edges[e][0], s.edges[e][1] };
      lines->InsertNextCell(2, ids);
      lambda->InsertNextValue(s.edgeLambda[e]);
      angle->InsertNextValue(s.edgeAngle[e]);
    }
  }
  std::vector<vtkIdType> ids;
  for (std::size_t f = 0; f < s.NumberOfPolygons(); ++f)
  {
    ids.assign(s.polygonVertices.begin() + std::ptrdiff_t(s.polygonOffsets[f]),
               s.polygonVertices.begin() + std::ptrdiff_t(s.polygonOffsets[f + 1]));
    polys->InsertNextCell(static_cast<vtkIdType>(ids.size()), ids.data());
    lambda->InsertNextValue(s.polygonLambda[f]);
    angle->InsertNextValue(s.polygonAngle[f]);
  }
  poly->SetLines(lines);
  poly->SetPolys(polys);
  poly->GetCellData()->AddArray(lambda);
  poly->GetCellData()->AddArray(angle);
  WritePolyData(poly, path);
}

void WriteThicknessImage(const SurfaceStage & stage, const MedialBallRaster & raster, const std::string & path)
{
  using ImageType = itk::Image<float, 3>;
  const ImageType::Pointer image = MakeThicknessImage(raster, stage.grid);
  AtomicOutput output(path);
  auto writer = itk::ImageFileWriter<ImageType>::New();
  writer->SetInput(image);
  writer->SetFileName(output.TemporaryPath());
  writer->SetUseCompression(true);
  writer->Update();
  output.Commit();
}

/** What each stage measured, for the report and the summary lines. */
struct MedialResults
{
  SurfaceMeshReport surface;
  /** The surface's and the tetrahedra's "surface_quality", "tetrahedra_quality" and
   * "steiner_points_per_cube", for the report. */
  nlohmann::json shape;
  double tetrahedraVolume{ 0 };
  std::size_t tetrahedra{ 0 };
  /** The skeleton's counts before pruning (the skeleton itself is released once pruned). */
  nlohmann::json skeletonCounts;
  VoronoiSkeleton pruned;
  std::size_t unprunedPolygons{ 0 };
  PruningStatistics pruning;
  MedialBallRaster raster;
  ThicknessStatistics thickness;
  ReconstructionAgreement reconstruction;
  StageLog log;
};

nlohmann::json SkeletonCounts(const VoronoiSkeleton & s)
{
  return nlohmann::json{ { "vertices", s.NumberOfVertices() },
                         { "edges", s.NumberOfEdges() },
                         { "polygons", s.NumberOfPolygons() },
                         { "dangling_edges", s.NumberOfDanglingEdges() },
                         { "euler_characteristic", s.EulerCharacteristic() } };
}

void ReportVolume(const MedialResults & r, nlohmann::json & j)
{
  j["tetrahedra"] = r.tetrahedra;
  j["tetrahedra_volume_mm3"] = r.tetrahedraVolume;
  j["enclosed_volume_mm3"] = r.surface.volume;
  j["volume_relative_difference"] = std::abs(r.tetrahedraVolume - r.surface.volume) / r.surface.volume;
}

void ReportSkeleton(const MedialResults & r, const Pruning & pruning, nlohmann::json & j)
{
  j["skeleton"] = r.skeletonCounts;
  j["pruned_skeleton"] = SkeletonCounts(r.pruned);
  j["pruning"] = pruning.Describe();
  j["pruning_removed"] = { { "polygons", r.pruning.removedPolygons },
                           { "edges", r.pruning.removedEdges },
                           { "vertices", r.pruning.removedVertices } };
  j["object_euler_characteristic"] = r.surface.eulerCharacteristic / 2;
}

void ReportThickness(const MedialResults & r, nlohmann::json & j)
{
  const ThicknessStatistics & t = r.thickness;
  j["thickness_mm"] = { { "mean", t.mean },
                        { "standard_deviation", t.standardDeviation },
                        { "minimum", t.minimum },
                        { "maximum", t.maximum },
                        { "voxels", t.voxels },
                        { "inner_voxels_in_no_ball", t.voxelsWithoutBall },
                        { "histogram_bin_mm", t.binWidth },
                        { "histogram", t.histogram } };
  j["reconstruction"] = { { "object_voxels", r.reconstruction.objectVoxels },
                          { "union_of_balls_voxels", r.reconstruction.coveredVoxels },
                          { "agreement", r.reconstruction.Share() } };
}

/** What a command computes beyond the surface, where the tetrahedra go as soon as they exist
 * (they are released before the skeleton is built), and what is done with the surface once the
 * triangulation is freed. */
struct Wanted
{
  bool skeleton{ false }, thickness{ false };
  /** Gets a mesh of the surface's points (no cells) and the inner cells. */
  std::function<void(const SurfaceMesh *, const InnerCells &)> writeVolume;
  /** Runs after the volume stage with the surface's points (no cells if releaseSurface) and its
   * triangles: `run` writes it here, where its conversion to VTK no longer adds to the
   * triangulation's memory. */
  std::function<void(StageLog &, const SurfaceMesh *, const std::vector<std::uint32_t> &)> afterVolume;
  /** The command reads nothing more from the surface's ITK mesh: its cells (about 80 bytes per
   * triangle, 200 per vertex) are released before the classification, the volume stage's peak. */
  bool releaseSurface{ false };
};

/** The surface's points as a mesh without cells (the points container is shared, not copied). */
SurfaceMesh::Pointer PointsOnly(const SurfaceMesh * mesh)
{
  auto points = SurfaceMesh::New();
  points->SetPoints(const_cast<SurfaceMesh::PointsContainer *>(mesh->GetPoints()));
  return points;
}

/** The inner tetrahedra of the stage's surface on its own triangulation, which is freed once the
 * cells are classified, as flat arrays only (the stages after it read those, and WriteTetrahedra
 * writes them): itk::InnerDelaunayTetrahedraFilter's computation, on the surface's flat arrays, so
 * that ITK's triangle cells can go first. Written as soon as they exist. */
std::shared_ptr<const InnerCells> RunVolumeStage(SurfaceStage & stage,
                                                 MedialResults & r,
                                                 const Wanted & wanted,
                                                 MeshArrays & surface)
{
  auto start = std::chrono::steady_clock::now();
  surface = ToArrays(stage.mesh);
  const SurfaceMesh::Pointer points = PointsOnly(stage.mesh);
  if (wanted.releaseSurface)
  {
    stage.mesh = points;
  }
  std::shared_ptr<const InnerCells> inner = ComputeInnerTetrahedra(
    std::move(stage.delaunay), surface.triangles.data(), surface.triangles.size() / 3, surface.points.data());
  r.tetrahedra = inner->numberOfInnerCells;
  r.tetrahedraVolume = InnerCellsVolume(*inner, surface.points.data());
  r.log.Mark("volume", start);
  start = std::chrono::steady_clock::now();
  r.shape["tetrahedra_quality"] = ReportMeshQuality(
    TetrahedronQuality(
      surface.points.data(), inner->cells.vertices.data(), inner->cells.NumberOfCells(), inner->inner.data()),
    stage.grid);
  r.shape["surface_quality"] = ReportMeshQuality(TriangleQuality(surface.points, surface.triangles), stage.grid);
  ReportSteinerPointsPerCube(stage, surface.points, r.shape);
  r.log.Mark("mesh_quality", start);
  if (wanted.writeVolume)
  {
    start = std::chrono::steady_clock::now();
    wanted.writeVolume(points, *inner);
    r.log.Mark("write_volume", start);
  }
  return inner;
}

MedialResults RunMedialStages(SurfaceStage & stage, Pruning & pruning, const Wanted & wanted)
{
  MedialResults r;
  r.log = stage.log;
  // The surface as flat arrays: its measures (the tetrahedra's volume is checked against them),
  // its triangles for afterVolume, its points for the skeleton.
  MeshArrays surface;
  std::shared_ptr<const InnerCells> inner = RunVolumeStage(stage, r, wanted, surface);
  r.surface = AnalyzeSurfaceMesh(surface.points, surface.triangles);
  if (wanted.afterVolume)
  {
    wanted.afterVolume(r.log, stage.mesh, surface.triangles);
  }
  FreeStorage(surface.triangles);
  if (wanted.releaseSurface)
  {
    stage.mesh = nullptr;
  }
  if (!wanted.skeleton && !wanted.thickness)
  {
    return r;
  }
  auto start = std::chrono::steady_clock::now();
  // The angles are measured once pruned, unless the pruning needs them.
  const bool byAngle = pruning.enabled && pruning.score == PruningScore::Angle;
  VoronoiSkeleton skeleton =
    BuildVoronoiSkeleton(*inner, surface.points.data(), byAngle ? SkeletonAngles::Measured : SkeletonAngles::Deferred);
  inner.reset();
  r.skeletonCounts = SkeletonCounts(skeleton);
  r.unprunedPolygons = skeleton.NumberOfPolygons();
  r.log.Mark("skeleton", start);
  // Local thickness needs the largest inscribed balls: those of the whole skeleton centred in the
  // object (a lambda above a structure's thickness would peel the structure off). Its mean caps
  // the default pruning.
  if (wanted.thickness || (pruning.enabled && pruning.byDefault))
  {
    start = std::chrono::steady_clock::now();
    r.raster = RasterizeMedialBalls(skeleton, stage.grid, stage.inner, stage.threads);
    r.thickness = SummarizeThickness(r.raster, stage.inner);
    r.log.Mark("thickness", start);
    if (pruning.byDefault && r.thickness.voxels > 0)
    {
      pruning.threshold = DefaultPruningLambda(stage.voxelSize, r.thickness.mean);
    }
  }
  start = std::chrono::steady_clock::now();
  // The reconstruction is the pruned skeleton's: painted again only where the whole skeleton's
  // raster lost its largest ball to the pruning.
  std::vector<std::uint8_t> kept;
  r.pruned = pruning.enabled ? PruneSkeleton(std::move(skeleton), pruning.score, pruning.threshold, &r.pruning, &kept)
                             : std::move(skeleton);
  skeleton = {};
  r.log.Mark("pruning", start);
  if (!r.pruned.HasAngles())
  {
    start = std::chrono::steady_clock::now();
    MeasureSkeletonAngles(r.pruned, surface.points.data());
    r.log.Mark("angles", start);
  }
  FreeStorage(surface.points);
  if (wanted.thickness)
  {
    start = std::chrono::steady_clock::now();
    if (!pruning.enabled)
      kept.assign(r.pruned.NumberOfVertices(), 1);
    r.reconstruction = CompareReconstruction(
      CoveredByKeptBalls(r.raster, kept, r.pruned, stage.grid, stage.inner, stage.threads), stage.inner);
    FreeStorage(r.raster.largestBall); // only the thickness is written
    FreeStorage(r.raster.covered);
    r.log.Mark("reconstruction", start);
  }
  return r;
}

/** With --report: the surface stage's part, the output, what `stage` adds, the timings and the
 * peak memory. */
void WriteReport(const Arguments & args,
                 const SurfaceStage & stage,
                 const MedialResults & r,
                 const std::string & output,
                 const std::function<void(nlohmann::json &)> & stageReport)
{
  if (!args.Has("--report"))
  {
    return;
  }
  nlohmann::json j;
  ReportSurfaceStage(stage, j);
  j.update(r.shape);
  j["output"] = output;
  stageReport(j);
  r.log.Report(j);
  WriteTextFileAtomically(args.Get("--report"), j.dump(2) + "\n");
  std::cout << "wrote " << args.Get("--report") << "\n";
}

const std::vector<OptionSpec> PruningOptions{
  { "--prune-lambda",
    "L",
    "peel polygons whose generating points are under L mm apart (default: max(2h, min(2 sqrt(h), half the mean "
    "thickness)))" },
  { "--prune-angle", "DEG", "peel polygons seen under an angle below DEG degrees instead" },
  { "--no-prune", "", "keep the whole Voronoi skeleton" }
};

std::vector<OptionSpec> Concatenate(std::vector<OptionSpec> a, const std::vector<OptionSpec> & b)
{
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string RequireOutput(const Arguments & args, const std::string & command, const std::string & what)
{
  if (!args.Has("-o"))
  {
    throw UsageError("'dciso " + command + "' needs " + what + ": -o " +
                     (command == "run"         ? "DIR"
                      : command == "thickness" ? "IMAGE"
                                               : "MESH"));
  }
  return args.Get("-o");
}

/** Parses the arguments; prints the usage and returns false for --help. */
bool Parse(Arguments & args, const std::vector<std::string> & argv, const char * summary)
{
  args.Parse(argv);
  if (args.HelpRequested())
  {
    std::cout << args.Usage(summary);
    return false;
  }
  return true;
}
} // namespace

int RunVolume(const std::vector<std::string> & argv)
{
  Arguments args("volume", SurfaceOptions({ { "-o", "MESH", "output volume mesh: .vtu (tetrahedra)" } }), { "IMAGE" });
  if (!Parse(args,
             argv,
             "The inner Delaunay tetrahedra of the conforming iso-surface: a volume mesh of the solid, every\n"
             "tetrahedron positively oriented, their volumes adding up to the volume the surface encloses."))
    return 0;
  const std::string output = RequireOutput(args, "volume", "an output volume mesh");
  CheckExtension("output volume mesh", output, { ".vtu" });
  SurfaceStage stage = RunSurfaceStage(args, "volume", true);
  Pruning none;
  none.enabled = false;
  Wanted wanted;
  wanted.writeVolume = [&](const SurfaceMesh * points, const InnerCells & cells)
  { WriteTetrahedra(points, cells.cells.vertices.data(), cells.cells.NumberOfCells(), output); };
  wanted.releaseSurface = true;
  const MedialResults r = RunMedialStages(stage, none, wanted);
  std::cout << "wrote " << output << ": " << r.tetrahedra << " tetrahedra, volume " << r.tetrahedraVolume
            << " mm^3 (the surface encloses " << r.surface.volume << " mm^3)\n";
  WriteReport(args, stage, r, output, [&](nlohmann::json & j) { ReportVolume(r, j); });
  return 0;
}

int RunSkeleton(const std::vector<std::string> & argv)
{
  Arguments args("skeleton",
                 SurfaceOptions(Concatenate({ { "-o", "MESH", "output skeleton: .vtp or .vtk" } }, PruningOptions)),
                 { "IMAGE" });
  if (!Parse(args,
             argv,
             "The Voronoi skeleton of the inner Delaunay cells: ball centres with their radius (point data\n"
             "'radius'), Voronoi polygons and dangling edges with their scores (cell data 'lambda', mm, and\n"
             "'angle', degrees), pruned by collapses that keep its homotopy type."))
    return 0;
  const std::string output = RequireOutput(args, "skeleton", "an output skeleton");
  CheckExtension("output skeleton", output, { ".vtp", ".vtk" });
  ParsePruning(args, 1.0); // usage errors before the image is read
  SurfaceStage stage = RunSurfaceStage(args, "skeleton", true);
  Pruning pruning = ParsePruning(args, stage.voxelSize);
  Wanted wanted;
  wanted.skeleton = true;
  wanted.releaseSurface = true;
  const MedialResults r = RunMedialStages(stage, pruning, wanted);
  WriteSkeleton(r.pruned, output);
  std::cout << "wrote " << output << ": " << r.pruned.NumberOfVertices() << " vertices, " << r.pruned.NumberOfEdges()
            << " edges, " << r.pruned.NumberOfPolygons() << " polygons (pruning " << pruning.Describe() << " removed "
            << r.pruning.removedPolygons << " of " << r.unprunedPolygons << "); Euler "
            << r.pruned.EulerCharacteristic() << ", the object's " << r.surface.eulerCharacteristic / 2 << "\n";
  WriteReport(args, stage, r, output, [&](nlohmann::json & j) { ReportSkeleton(r, pruning, j); });
  return 0;
}

int RunThickness(const std::vector<std::string> & argv)
{
  Arguments args(
    "thickness",
    SurfaceOptions(Concatenate({ { "-o", "IMAGE", "output thickness image: .nrrd .nii .nii.gz .mha" },
                                 { "--surface-out", "MESH", "the surface with the thickness per vertex" } },
                               PruningOptions)),
    { "IMAGE" });
  if (!Parse(args,
             argv,
             "Local thickness (Hildebrand and Ruegsegger): at each inner voxel, the diameter of the largest\n"
             "skeleton ball inside the object that holds it (mm; 0 outside). Trabecular bone's Tb.Th is its mean."))
    return 0;
  const std::string output = RequireOutput(args, "thickness", "an output image");
  CheckExtension("output thickness image", output, { ".nrrd", ".nii", ".nii.gz", ".mha", ".mhd" });
  if (args.Has("--surface-out"))
    CheckExtension("surface mesh", args.Get("--surface-out"), SupportedMeshExtensions());
  ParsePruning(args, 1.0); // usage errors before the image is read
  SurfaceStage stage = RunSurfaceStage(args, "thickness", true);
  Pruning pruning = ParsePruning(args, stage.voxelSize);
  Wanted wanted;
  wanted.skeleton = wanted.thickness = true;
  wanted.releaseSurface = !args.Has("--surface-out");
  const MedialResults r = RunMedialStages(stage, pruning, wanted);
  WriteThicknessImage(stage, r.raster, output);
  std::cout << "wrote " << output << ": mean thickness " << r.thickness.mean << " mm (sd "
            << r.thickness.standardDeviation << ", " << r.thickness.voxels << " voxels)\n";
  if (args.Has("--surface-out"))
  {
    auto mesh = SurfaceMesh::New();
    mesh->Graft(stage.mesh);
    const auto values = ThicknessAtPoints(r.raster, stage.grid, stage.inner, ToArrays(stage.mesh).points);
    auto data = SurfaceMesh::PointDataContainer::New();
    data->Reserve(values.size());
    for (std::size_t i = 0; i < values.size(); ++i)
      data->SetElement(i, values[i]);
    mesh->SetPointData(data);
    WriteMesh(mesh, args.Get("--surface-out"), "thickness");
    std::cout << "wrote " << args.Get("--surface-out") << "\n";
  }
  WriteReport(args, stage, r, output, [&](nlohmann::json & j) { ReportThickness(r, j); });
  return 0;
}

int RunAll(const std::vector<std::string> & argv)
{
  Arguments args("run", SurfaceOptions(Concatenate({ { "-o", "DIR", "output folder" } }, PruningOptions)), { "IMAGE" });
  if (!Parse(args,
             argv,
             "Surface, inner tetrahedra, skeleton, thickness and one JSON report, into DIR: surface.vtp,\n"
             "volume.vtu, skeleton.vtp, thickness.nrrd, report.json."))
    return 0;
  const std::filesystem::path dir = RequireOutput(args, "run", "an output folder");
  if (std::filesystem::exists(dir) && !std::filesystem::is_directory(dir))
    throw UsageError("output folder '" + dir.string() + "' is a file");
  ParsePruning(args, 1.0); // usage errors before the image is read
  SurfaceStage stage = RunSurfaceStage(args, "run", true);
  Pruning pruning = ParsePruning(args, stage.voxelSize);
  std::filesystem::create_directories(dir);
  Wanted wanted;
  wanted.skeleton = wanted.thickness = true;
  wanted.writeVolume = [&](const SurfaceMesh * points, const InnerCells & cells)
  { WriteTetrahedra(points, cells.cells.vertices.data(), cells.cells.NumberOfCells(), (dir / "volume.vtu").string()); };
  wanted.afterVolume = [&](StageLog & log, const SurfaceMesh * points, const std::vector<std::uint32_t> & triangles)
  {
    const auto start = std::chrono::steady_clock::now();
    WriteTriangles(points, triangles.data(), triangles.size() / 3, (dir / "surface.vtp").string());
    log.Mark("write_surface", start);
  };
  wanted.releaseSurface = true;
  MedialResults r = RunMedialStages(stage, pruning, wanted);
  auto start = std::chrono::steady_clock::now();
  WriteSkeleton(r.pruned, (dir / "skeleton.vtp").string());
  WriteThicknessImage(stage, r.raster, (dir / "thickness.nrrd").string());
  nlohmann::json j;
  ReportSurfaceStage(stage, j);
  j["vertices"] = r.surface.numberOfPoints;
  j["triangles"] = r.surface.numberOfTriangles;
  j["area_mm2"] = r.surface.area;
  j["euler_characteristic"] = r.surface.eulerCharacteristic;
  j["closed_oriented_manifold"] = r.surface.IsClosedOrientedManifold();
  j.update(r.shape);
  ReportVolume(r, j);
  ReportSkeleton(r, pruning, j);
  ReportThickness(r, j);
  r.log.Mark("write", start);
  r.log.Report(j);
  WriteTextFileAtomically((dir / "report.json").string(), j.dump(2) + "\n");
  if (args.Has("--report"))
  {
    WriteTextFileAtomically(args.Get("--report"), j.dump(2) + "\n"); // a copy where it was asked for
  }
  std::cout << "wrote " << dir.string() << ": surface.vtp (" << r.surface.numberOfTriangles
            << " triangles), volume.vtu (" << r.tetrahedra << " tetrahedra), skeleton.vtp ("
            << r.pruned.NumberOfPolygons() << " polygons), thickness.nrrd (mean " << r.thickness.mean
            << " mm), report.json\n";
  return 0;
}
} // namespace dciso::cli
