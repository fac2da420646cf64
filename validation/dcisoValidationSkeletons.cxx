#include "dcisoValidationSkeletons.h"

#include "dcisoDelaunayCells.h"
#include "dcisoDelaunayTriangulation.h"
#include "dcisoInnerCells.h"
#include "dcisoSurfaceMeshAnalysis.h"
#include "dcisoValidationCases.h"
#include "dcisoValidationPeers.h"
#include "itkDelaunayConformingIsoSurfaceFilter.h"
#include "itkInnerDelaunayTetrahedraFilter.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace dciso::validation
{
namespace
{
using ImageType = itk::Image<float, 3>;

/** The image, trilinearly interpolated at index coordinates x, or -infinity outside the grid. */
double Interpolate(const ImageType * image, const std::array<double, 3> & x)
{
  const auto size = image->GetLargestPossibleRegion().GetSize();
  std::array<std::size_t, 3> low;
  std::array<double, 3> t;
  for (int a = 0; a < 3; ++a)
  {
    if (!(x[a] >= 0 && x[a] <= double(size[a] - 1)))
    {
      return -HUGE_VAL;
    }
    low[a] = std::min(static_cast<std::size_t>(x[a]), std::size_t(size[a] - 2));
    t[a] = x[a] - double(low[a]);
  }
  double value = 0;
  for (int corner = 0; corner < 8; ++corner)
  {
    double w = 1;
    std::size_t offset = 0, stride = 1;
    for (int a = 0; a < 3; ++a)
    {
      const int bit = corner >> a & 1;
      w *= bit ? t[a] : 1 - t[a];
      offset += (low[a] + bit) * stride;
      stride *= size[a];
    }
    value += w * image->GetBufferPointer()[offset];
  }
  return value;
}

void DescribeSurface(SkeletonRun & run,
                     const std::vector<double> & points,
                     const std::vector<std::uint32_t> & triangles)
{
  const SurfaceMeshReport report = AnalyzeSurfaceMesh(points, triangles);
  run.surfaceVertices = points.size() / 3;
  run.surfaceEuler = report.eulerCharacteristic;
  run.enclosedVolume = std::abs(report.volume);
  run.surfacePoints = points;
  run.surfaceTriangles = triangles;
}
} // namespace

SkeletonRun ToolkitSkeleton(const ImageType * image, double level)
{
  auto surface = itk::DelaunayConformingIsoSurfaceFilter<ImageType>::New();
  surface->SetInput(image);
  surface->SetLevel(level);
  surface->Update();
  auto volume = itk::InnerDelaunayTetrahedraFilter<SurfaceMesh>::New();
  volume->SetInput(surface->GetOutput());
  volume->SetDelaunayTriangulation(surface->GetDelaunayTriangulation());
  volume->Update();
  const MeshArrays arrays = ToArrays(surface->GetOutput());
  SkeletonRun run;
  DescribeSurface(run, arrays.points, arrays.triangles);
  run.innerCellsVolume = InnerCellsVolume(*volume->GetInnerCells(), arrays.points.data());
  run.skeleton = BuildVoronoiSkeleton(*volume->GetInnerCells(), arrays.points.data());
  return run;
}

SkeletonRun CircumcentreInsideSkeleton(const ImageType * image, double level)
{
  const auto region = image->GetLargestPossibleRegion().GetSize();
  const IndexToPhysical geometry = GeometryOf(image);
  const PeerSurface surface = ExtractPeerSurface(
    Peer::FlyingEdges, image->GetBufferPointer(), { region[0], region[1], region[2] }, level, geometry);
  SkeletonRun run;
  DescribeSurface(run, surface.points, surface.triangles);
  const auto delaunay = DelaunayTriangulation::Build(surface.points.data(), surface.points.size() / 3);
  InnerCells inner;
  inner.cells = ExportCells(*delaunay);
  const std::size_t n = inner.cells.NumberOfCells();
  const std::vector<std::uint8_t> all(n, 1);
  ComputeCellGeometry(inner.cells, surface.points.data(), all.data());
  inner.inner.resize(n);
  for (std::size_t c = 0; c < n; ++c)
  {
    const double * x = &inner.cells.circumcentres[3 * c];
    inner.inner[c] = Interpolate(image, geometry.Inverse({ x[0], x[1], x[2] })) >= level ? 1 : 0;
    inner.numberOfInnerCells += inner.inner[c];
  }
  run.innerCellsVolume = InnerCellsVolume(inner, surface.points.data());
  run.skeleton = BuildVoronoiSkeleton(inner, surface.points.data());
  return run;
}

namespace
{
/** A scratch folder removed with everything in it when the run ends. */
struct ScratchFolder
{
  std::filesystem::path path;
  ScratchFolder()
  {
    path = std::filesystem::temp_directory_path() / ("dciso-thinning-" + std::to_string(::getpid()));
    std::filesystem::create_directories(path);
  }
  ~ScratchFolder()
  {
    std::error_code ignored;
    std::filesystem::remove_all(path, ignored);
  }
};
} // namespace

ThinningRun VoxelThinningSkeleton(const ImageType * image, double level)
{
  const auto size = image->GetLargestPossibleRegion().GetSize();
  const std::size_t n = size[0] * size[1] * size[2];
  const auto & spacing = image->GetSpacing();
  const ScratchFolder scratch;
  const auto maskPath = scratch.path / "mask.raw", skeletonPath = scratch.path / "skeleton.txt";
  {
    std::vector<char> mask(n);
    for (std::size_t i = 0; i < n; ++i)
    {
      mask[i] = image->GetBufferPointer()[i] >= level ? 1 : 0;
    }
    std::ofstream out(maskPath, std::ios::binary);
    out.write(mask.data(), static_cast<std::streamsize>(n));
    if (!out)
      throw std::runtime_error("voxel thinning: cannot write " + maskPath.string());
  }
  const char * python = std::getenv("DCISO_PYTHON");
  std::ostringstream command;
  command << (python ? python : "/usr/bin/python3") << " '" << DCISO_THINNING_SCRIPT << "' '" << maskPath.string()
          << "' '" << skeletonPath.string() << "' " << size[0] << ' ' << size[1] << ' ' << size[2];
  command.precision(17);
  command << ' ' << spacing[0] << ' ' << spacing[1] << ' ' << spacing[2];
  const int status = std::system(command.str().c_str());
  if (status != 0)
  {
    const bool missing = WIFEXITED(status) && WEXITSTATUS(status) == 3;
    throw std::runtime_error(missing ? "the voxel-thinning peer is not available: install Debian's python3-skimage"
                                     : "voxel thinning failed: " + command.str());
  }
  std::ifstream in(skeletonPath);
  ThinningRun run;
  std::string key;
  in >> key >> run.objectEuler >> key >> run.skeletonEuler;
  const IndexToPhysical geometry = GeometryOf(image);
  std::size_t i, j, k;
  double radius;
  while (in >> i >> j >> k >> radius)
  {
    const auto p = geometry.Apply({ double(i), double(j), double(k) });
    for (const double x : p)
      run.balls.points.push_back(x);
    // The ball reaches the nearest outer voxel centre; the raster paints closed balls.
    run.balls.radii.push_back(radius * (1 - 1e-9));
  }
  if (!in.eof())
    throw std::runtime_error("voxel thinning: unreadable output " + skeletonPath.string());
  return run;
}
} // namespace dciso::validation
