// dciso-validate-skeleton: how fast the pruned Voronoi skeleton of a grey ellipsoid converges to
// its analytic medial sheet (the heart of figure 4 of Attali & Lachaud).
//
// For each resolution (voxels across the longest diameter) it renders the ellipsoid with
// semi-axes 12, 8, 5 mm off the grid's centre, builds the conforming surface, the inner cells and
// the skeleton, prunes it, and measures both one-sided Hausdorff distances between the skeleton
// (its polygons and edges sampled, not only its vertices) and the elliptic disc z = 0,
// x^2/A^2 + y^2/B^2 <= 1, A = (a^2 - c^2)/a, B = (b^2 - c^2)/b. Distances are in voxels.
//
// With --method circumcentre-inside, the peer the way VMTK builds a skeleton: the Delaunay
// triangulation of the marching-cubes vertices (vtkFlyingEdges3D), a tetrahedron being inner when
// its circumcentre lies inside the surface (here: the image, trilinearly interpolated, at or above
// the level), then the same Voronoi dual and pruning. It shows what the Delaunay constraint buys.
//
// With --method voxel-thinning, the voxel peer: the voxels at or above the level thinned by
// scikit-image's skeletonize_3d (Debian's python3-skimage), each skeleton voxel with the ball that
// reaches the nearest outer voxel centre; measured the same way (its voxel centres are its samples).
#include "dcisoMedialAxis.h"
#include "dcisoMedialBalls.h"
#include "dcisoSkeletonSampling.h"
#include "dcisoValidationCases.h"
#include "dcisoValidationSkeletons.h"
#include "dcisoVoronoiSkeleton.h"
#include "itkImplicitShapeImageSource.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
using ImageType = itk::Image<float, 3>;

std::vector<double> ParseList(const char * text)
{
  std::vector<double> values;
  std::stringstream s(text);
  std::string item;
  while (std::getline(s, item, ','))
  {
    values.push_back(std::stod(item));
  }
  return values;
}

struct Row
{
  int across;
  double voxel;
  std::size_t surfaceVertices, vertices, edges, polygons, prunedPolygons;
  long long euler, prunedEuler;
  double skeletonToSheetMax, skeletonToSheetMean, sheetToSkeletonMax, seconds;
  double threshold; // as applied: mm for lambda, degrees for the angle
  double reconstruction;
  long long objectEuler{ 1 }; // the voxel peer's object voxels (26-connected)
};

enum class Method
{
  Ours,               // the conforming surface's own triangulation, cells inner by the surface
  CircumcentreInside, // the peer: marching-cubes vertices, cells inner by their circumcentre
  VoxelThinning       // the peer: the voxels thinned (scikit-image's skeletonize_3d)
};

Row Measure(const dciso::Vector3 & semiAxes,
            int across,
            Method method,
            dciso::PruningScore score,
            double threshold,
            bool thresholdInVoxels)
{
  const auto start = std::chrono::steady_clock::now();
  const double a = *std::max_element(semiAxes.begin(), semiAxes.end());
  const double h = 2 * a / across;
  // Two voxels of margin beyond the ellipsoid on every side, and a centre off the grid's symmetry.
  std::array<unsigned, 3> size;
  dciso::Vector3 center;
  for (int i = 0; i < 3; ++i)
  {
    size[i] = static_cast<unsigned>(std::ceil(2 * semiAxes[i] / h)) + 5;
    center[i] = 0.5 * (size[i] - 1) * h + (0.37 - 0.12 * i) * h;
  }
  auto source = itk::EllipsoidImageSource<ImageType>::New();
  source->SetSemiAxes(semiAxes);
  source->SetCenter(center);
  const auto image = dciso::RenderPhantom(source.GetPointer(), size, { h, h, h });
  Row r;
  r.across = across;
  r.voxel = h;
  dciso::VoronoiSkeleton pruned;
  std::vector<std::array<double, 3>> samples;
  if (method == Method::VoxelThinning)
  {
    // Voxels, not a complex: the skeleton voxels' centres are its samples, and nothing is pruned.
    const auto thinning = dciso::validation::VoxelThinningSkeleton(image, 100);
    pruned = thinning.balls;
    for (std::size_t v = 0; v < pruned.NumberOfVertices(); ++v)
      samples.push_back({ pruned.points[3 * v], pruned.points[3 * v + 1], pruned.points[3 * v + 2] });
    r.surfaceVertices = r.edges = r.polygons = r.prunedPolygons = 0;
    r.vertices = pruned.NumberOfVertices();
    r.euler = r.prunedEuler = thinning.skeletonEuler;
    r.objectEuler = thinning.objectEuler;
    r.threshold = 0;
  }
  else
  {
    const dciso::validation::SkeletonRun run = method == Method::Ours
                                                 ? dciso::validation::ToolkitSkeleton(image, 100)
                                                 : dciso::validation::CircumcentreInsideSkeleton(image, 100);
    const dciso::VoronoiSkeleton & skeleton = run.skeleton;
    r.threshold = threshold == 0 ? dciso::DefaultPruningLambda(h) : thresholdInVoxels ? threshold * h : threshold;
    pruned = dciso::PruneSkeleton(skeleton, score, r.threshold);
    // Sampled at a tenth of a voxel.
    samples = dciso::SampleSkeleton(pruned, 0.1 * h);
    r.surfaceVertices = run.surfaceVertices;
    r.vertices = skeleton.NumberOfVertices();
    r.edges = skeleton.NumberOfEdges();
    r.polygons = skeleton.NumberOfPolygons();
    r.prunedPolygons = pruned.NumberOfPolygons();
    r.euler = skeleton.EulerCharacteristic();
    r.prunedEuler = pruned.EulerCharacteristic();
  }
  // Both ways: from the skeleton's samples to the sheet, and from the sheet, sampled at a quarter
  // of a voxel, to the skeleton's samples.
  const dciso::EllipsoidMedialAxis sheet(semiAxes, center);
  double maxOut = 0, sumOut = 0;
  for (const auto & p : samples)
  {
    const double d = sheet.Distance(p);
    maxOut = std::max(maxOut, d);
    sumOut += d;
  }
  const dciso::PointSetDistance toSkeleton(samples, h);
  double maxIn = 0;
  for (const auto & q : sheet.Sample(0.25 * h))
  {
    maxIn = std::max(maxIn, toSkeleton.Distance(q));
  }
  r.skeletonToSheetMax = maxOut / h;
  r.skeletonToSheetMean = samples.empty() ? 0 : sumOut / samples.size() / h;
  r.sheetToSkeletonMax = maxIn / h;
  // The union of the pruned skeleton's balls against the object's voxels.
  dciso::VoxelGrid grid;
  grid.size = { size[0], size[1], size[2] };
  grid.geometry = dciso::IndexToPhysical::FromSpacing({ h, h, h });
  std::vector<std::uint8_t> innerVoxels(grid.NumberOfVoxels());
  for (std::size_t i = 0; i < innerVoxels.size(); ++i)
  {
    innerVoxels[i] = image->GetBufferPointer()[i] >= 100;
  }
  r.reconstruction =
    dciso::CompareReconstruction(dciso::RasterizeMedialBalls(pruned, grid, innerVoxels), innerVoxels).Share();
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return r;
}
/** The homotopy check on shapes with holes, thin plates and noise (the torus, the double torus, the
 * bone phantoms, noise, at 48 voxels across): the Euler characteristic of each skeleton against
 * the solid's (half the surface's), and the volume of the inner cells against the volume the
 * surface encloses, for the toolkit and the VMTK-style peer; with `withThinning`, the voxel peer's
 * skeleton against its own voxels' (26-connected). Returns the toolkit's failures. */
int CompareHomotopy(bool withThinning)
{
  std::cout << "| case | method | surface vertices | solid chi (surface / 2) | skeleton chi | pruned chi | inner cells "
               "volume / enclosed volume |\n|---|---|---|---|---|---|---|\n";
  auto mark = [](long long value, long long expected)
  { return (value == expected ? "" : "**") + std::to_string(value) + (value == expected ? "" : "**"); };
  int failures = 0;
  for (const auto & c : dciso::validation::MakeValidationCases({ 48 }))
  {
    if (c.family != "torus" && c.family != "double torus" && c.family != "bone" && c.family != "noise")
    {
      continue;
    }
    const double h = *std::max_element(c.image->GetSpacing().Begin(), c.image->GetSpacing().End());
    for (const bool ours : { true, false })
    {
      const auto run = ours ? dciso::validation::ToolkitSkeleton(c.image, c.level)
                            : dciso::validation::CircumcentreInsideSkeleton(c.image, c.level);
      const auto pruned =
        dciso::PruneSkeleton(run.skeleton, dciso::PruningScore::Lambda, dciso::DefaultPruningLambda(h));
      const long long solid = run.surfaceEuler / 2;
      const bool same = run.skeleton.EulerCharacteristic() == solid && pruned.EulerCharacteristic() == solid;
      failures += ours && !same ? 1 : 0;
      std::printf("| %s | %s | %zu | %lld | %s | %s | %.6f |\n",
                  c.name.c_str(),
                  ours ? "toolkit" : "circumcentre inside (VMTK-style)",
                  run.surfaceVertices,
                  solid,
                  mark(run.skeleton.EulerCharacteristic(), solid).c_str(),
                  mark(pruned.EulerCharacteristic(), solid).c_str(),
                  run.innerCellsVolume / run.enclosedVolume);
      std::fflush(stdout);
    }
    if (withThinning)
    {
      const auto thinning = dciso::validation::VoxelThinningSkeleton(c.image, c.level);
      std::printf("| %s | voxel thinning (skeletonize_3d; chi of its voxels, 26-connected) | - | %lld | %s | - | - |\n",
                  c.name.c_str(),
                  thinning.objectEuler,
                  mark(thinning.skeletonEuler, thinning.objectEuler).c_str());
      std::fflush(stdout);
    }
  }
  return failures;
}

/** The goals of the skeleton (issue 13), on the rows of one threshold; prints each failure. For the
 * voxel peer, what checks the way it is run and measured: the object's voxels and their thinned
 * skeleton are a ball (chi 1), and the skeleton voxels lie on the sheet (within a voxel; an axis
 * swapped between the two programs would put them far off). */
int CheckGoals(const std::vector<Row> & rows, const dciso::Vector3 & semiAxes, Method method)
{
  int failures = 0;
  auto fail = [&](const Row & r, const std::string & what)
  {
    std::cerr << "dciso-validate-skeleton: " << r.across << " voxels across: " << what << "\n";
    ++failures;
  };
  const bool segment = semiAxes[1] == semiAxes[2] || semiAxes[0] == semiAxes[1] || semiAxes[0] == semiAxes[2];
  for (std::size_t i = 0; i < rows.size(); ++i)
  {
    const Row & r = rows[i];
    // The homotopy type of the solid (a ball: chi = 1), before and after pruning.
    if (r.euler != 1 || r.prunedEuler != 1)
      fail(r, "the skeleton's Euler characteristic is not the ball's (1)");
    if (method == Method::VoxelThinning)
    {
      if (r.objectEuler != 1)
        fail(r, "the object's voxels do not have the ball's Euler characteristic (1)");
      if (r.skeletonToSheetMax > 1.0)
        fail(r, "a skeleton voxel is more than a voxel from the medial sheet");
      continue;
    }
    if (segment)
    {
      // A spheroid: within 2 voxels of the analytic segment or disc.
      if (r.skeletonToSheetMax > 2.0)
        fail(r, "the skeleton is more than 2 voxels from the spheroid's medial axis");
      continue;
    }
    if (r.across >= 96 && (r.skeletonToSheetMax > 1.5 || r.sheetToSkeletonMax > 2.0))
      fail(r, "skeleton to sheet over 1.5 voxels, or sheet to skeleton over 2");
    if (r.across >= 96 && r.reconstruction < 0.99)
      fail(r, "the union of the balls agrees with under 99 % of the object's voxels");
    // Both distances fall, in mm, as the resolution grows.
    if (i > 0 && (r.skeletonToSheetMax * r.voxel >= rows[i - 1].skeletonToSheetMax * rows[i - 1].voxel ||
                  r.sheetToSkeletonMax * r.voxel >= rows[i - 1].sheetToSkeletonMax * rows[i - 1].voxel))
      fail(r, "a distance (mm) did not fall from the coarser resolution");
  }
  return failures;
}

/** The convergence table (and CSV) for each threshold over the resolutions; with `check`, the
 * number of goals missed. */
int Converge(const dciso::Vector3 & semiAxes,
             const std::vector<double> & resolutions,
             const std::vector<double> & thresholds,
             Method method,
             dciso::PruningScore score,
             bool check,
             const std::string & csvPath)
{
  std::cout
    << "| voxels across | voxel (mm) | threshold | surface vertices | skeleton V / E / F | chi | pruned F | "
       "pruned chi | skeleton to sheet, max (voxels) | mean | sheet to skeleton, max (voxels) | union of balls agrees "
       "| time (s) |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  int failures = 0;
  std::FILE * csv = csvPath.empty() ? nullptr : std::fopen(csvPath.c_str(), "w");
  if (!csvPath.empty() && csv == nullptr)
  {
    std::cerr << "dciso-validate-skeleton: cannot write '" << csvPath << "'\n";
    return 1;
  }
  if (csv)
  {
    std::fprintf(csv, "across,voxel_mm,threshold,skeleton_to_sheet_voxels,sheet_to_skeleton_voxels,reconstruction\n");
  }
  for (const double threshold : thresholds)
  {
    std::vector<Row> rows;
    for (const double across : resolutions)
    {
      const Row r = Measure(semiAxes, int(across), method, score, threshold, score == dciso::PruningScore::Lambda);
      rows.push_back(r);
      char applied[64] = "none (voxels are not pruned)";
      if (method != Method::VoxelThinning)
        std::snprintf(
          applied, sizeof applied, "%.3g %s", r.threshold, score == dciso::PruningScore::Lambda ? "mm" : "deg");
      std::printf(
        "| %d | %.4g | %s | %zu | %zu / %zu / %zu | %lld | %zu | %lld | %.3f | %.3f | %.3f | %.2f %% | %.1f |\n",
        r.across,
        r.voxel,
        applied,
        r.surfaceVertices,
        r.vertices,
        r.edges,
        r.polygons,
        r.euler,
        r.prunedPolygons,
        r.prunedEuler,
        r.skeletonToSheetMax,
        r.skeletonToSheetMean,
        r.sheetToSkeletonMax,
        100 * r.reconstruction,
        r.seconds);
      std::fflush(stdout);
      if (csv)
      {
        std::fprintf(csv,
                     "%d,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                     r.across,
                     r.voxel,
                     r.threshold,
                     r.skeletonToSheetMax,
                     r.sheetToSkeletonMax,
                     r.reconstruction);
      }
    }
    if (check)
    {
      failures += CheckGoals(rows, semiAxes, method);
    }
  }
  if (csv)
  {
    std::fclose(csv);
  }
  return failures == 0 ? 0 : 1;
}

} // namespace

int main(int argc, char * argv[])
{
  std::vector<double> resolutions{ 24, 48, 96 };
  std::vector<double> thresholds{ 0.0 };
  dciso::Vector3 semiAxes{ 12, 8, 5 };
  dciso::PruningScore score = dciso::PruningScore::Lambda;
  bool check = false, homotopy = false;
  Method method = Method::Ours;
  std::string csvPath;
  for (int i = 1; i < argc; ++i)
  {
    const std::string arg = argv[i];
    if (arg == "--check")
      check = true;
    else if (arg == "--homotopy")
      homotopy = true;
    else if (arg == "--method" && i + 1 < argc)
    {
      const std::string m = argv[++i];
      if (m != "ours" && m != "circumcentre-inside" && m != "voxel-thinning")
      {
        std::cerr << "--method is ours, circumcentre-inside or voxel-thinning\n";
        return 2;
      }
      method = m == "ours" ? Method::Ours : m == "voxel-thinning" ? Method::VoxelThinning : Method::CircumcentreInside;
    }
    else if (arg == "--csv" && i + 1 < argc)
      csvPath = argv[++i];
    else if (arg == "--resolutions" && i + 1 < argc)
      resolutions = ParseList(argv[++i]);
    else if (arg == "--thresholds" && i + 1 < argc)
      thresholds = ParseList(argv[++i]);
    else if (arg == "--semi-axes" && i + 1 < argc)
    {
      const auto v = ParseList(argv[++i]);
      if (v.size() != 3)
      {
        std::cerr << "--semi-axes takes three numbers\n";
        return 2;
      }
      semiAxes = { v[0], v[1], v[2] };
    }
    else if (arg == "--score" && i + 1 < argc)
    {
      const std::string s = argv[++i];
      if (s != "lambda" && s != "angle")
      {
        std::cerr << "--score is lambda or angle\n";
        return 2;
      }
      score = s == "lambda" ? dciso::PruningScore::Lambda : dciso::PruningScore::Angle;
    }
    else
    {
      std::cerr
        << "usage: dciso-validate-skeleton [--check] [--csv FILE] [--resolutions 24,48,96] [--score lambda|angle]\n"
           "         [--thresholds 0 (0: the default lambda; else lambda in voxels, angle in degrees)]\n"
           "         [--semi-axes 12,8,5] [--method ours|circumcentre-inside|voxel-thinning]\n"
           "       dciso-validate-skeleton --homotopy [--method voxel-thinning]\n"
           "         (torus, double torus, bone, noise: ours and the VMTK-style peer; the voxel peer too)\n";
      return 2;
    }
  }
  try
  {
    if (homotopy)
      return CompareHomotopy(method == Method::VoxelThinning) == 0 ? 0 : 1;
    return Converge(semiAxes, resolutions, thresholds, method, score, check, csvPath);
  }
  catch (const std::exception & e)
  {
    std::cerr << "dciso-validate-skeleton: " << e.what() << "\n";
    return 1;
  }
}
