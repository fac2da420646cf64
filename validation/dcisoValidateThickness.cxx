// dciso-validate-thickness: the local thickness (Hildebrand and Ruegsegger: the diameter of the
// largest skeleton ball that holds a voxel) against analytic truth, as the voxels shrink: a slab
// 6 mm thick (on the middle 80 % of its extent), a cylinder of radius 4 mm (on the middle 80 % of
// its length) and a sphere of radius 5 mm, each a grey image of its signed distance. Prints a
// Markdown table: the mean error, the largest error and the share of voxels within a voxel.
#include "dcisoMedialBalls.h"
#include "dcisoVector3.h"
#include "dcisoVoronoiSkeleton.h"
#include "dcisoValidationSkeletons.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <iostream>
#include <string>
#include <vector>

namespace
{
using ImageType = itk::Image<float, 3>;

struct Solid
{
  std::string name;
  double thickness;      // mm
  dciso::Vector3 extent; // mm, the box the image covers
  /** Signed distance (mm, positive inside) at a physical point. */
  std::function<double(const dciso::Vector3 &)> distance;
  /** Does a point count (the middle part, away from the ends of a slab or a cylinder)? */
  std::function<bool(const dciso::Vector3 &)> counts;
};

std::vector<Solid> Solids()
{
  // Centred a fraction of a voxel off the grid's symmetry by the offsets below.
  const double slabCentre = 6.13, cylinderCentre = 5.11, sphereCentre = 6.07;
  return {
    { "slab 6 mm",
      6.0,
      { 30, 30, 12 },
      [=](const dciso::Vector3 & p) { return 3.0 - std::abs(p[2] - slabCentre); },
      [](const dciso::Vector3 & p) { return p[0] >= 3 && p[0] <= 27 && p[1] >= 3 && p[1] <= 27; } },
    { "cylinder, radius 4 mm",
      8.0,
      { 10.2, 10.2, 25 },
      [=](const dciso::Vector3 & p) { return 4.0 - std::hypot(p[0] - cylinderCentre, p[1] - cylinderCentre); },
      [](const dciso::Vector3 & p) { return p[2] >= 2.5 && p[2] <= 22.5; } },
    { "sphere, radius 5 mm",
      10.0,
      { 12.2, 12.2, 12.2 },
      [=](const dciso::Vector3 & p)
      { return 5.0 - std::hypot(p[0] - sphereCentre, p[1] - sphereCentre, p[2] - sphereCentre); },
      [](const dciso::Vector3 &) { return true; } },
  };
}

struct Result
{
  double meanError, largestError, withinVoxel;
  std::size_t voxels;
};

Result Measure(const Solid & solid, double h)
{
  auto image = ImageType::New();
  ImageType::SizeType size;
  for (int a = 0; a < 3; ++a)
  {
    size[a] = static_cast<itk::SizeValueType>(std::ceil(solid.extent[a] / h)) + 1;
  }
  image->SetRegions(size);
  const double spacing[3] = { h, h, h };
  image->SetSpacing(spacing);
  image->Allocate();
  dciso::VoxelGrid grid;
  grid.size = { size[0], size[1], size[2] };
  grid.geometry = dciso::IndexToPhysical::FromSpacing({ h, h, h });
  std::vector<std::uint8_t> inner(grid.NumberOfVoxels());
  for (std::size_t z = 0; z < size[2]; ++z)
    for (std::size_t y = 0; y < size[1]; ++y)
      for (std::size_t x = 0; x < size[0]; ++x)
      {
        const std::size_t o = x + size[0] * (y + size[1] * z);
        // The level set 100 of 100 + 20 d / h is the solid's boundary.
        const float value = static_cast<float>(100 + 20 * solid.distance({ x * h, y * h, z * h }) / h);
        image->GetBufferPointer()[o] = value;
        inner[o] = value >= 100.0f;
      }
  const auto raster = dciso::RasterizeMedialBalls(dciso::validation::ToolkitSkeleton(image, 100).skeleton, grid, inner);
  Result r{ 0, 0, 0, 0 };
  std::size_t within = 0;
  for (std::size_t z = 0; z < size[2]; ++z)
    for (std::size_t y = 0; y < size[1]; ++y)
      for (std::size_t x = 0; x < size[0]; ++x)
      {
        const std::size_t o = x + size[0] * (y + size[1] * z);
        if (!inner[o] || !solid.counts({ x * h, y * h, z * h }))
          continue;
        const double error = raster.thickness[o] - solid.thickness;
        r.meanError += error;
        r.largestError = std::max(r.largestError, std::abs(error));
        within += std::abs(error) <= h;
        ++r.voxels;
      }
  r.meanError = r.voxels ? r.meanError / double(r.voxels) : NAN;
  r.withinVoxel = r.voxels ? double(within) / double(r.voxels) : 0;
  return r;
}
} // namespace

int main(int argc, char * argv[])
{
  std::vector<double> voxels{ 1.0, 0.5, 0.25 };
  if (argc == 3 && std::strcmp(argv[1], "--voxels") == 0)
  {
    voxels.clear();
    for (char * item = std::strtok(argv[2], ","); item; item = std::strtok(nullptr, ","))
      voxels.push_back(std::atof(item));
  }
  else if (argc != 1)
  {
    std::cerr << "usage: dciso-validate-thickness [--voxels 1,0.5,0.25]\n";
    return 2;
  }
  std::cout << "| solid | analytic thickness (mm) | voxel (mm) | voxels measured | mean error (mm) | largest error "
               "(mm) | within a voxel |\n|---|---|---|---|---|---|---|\n";
  for (const Solid & solid : Solids())
  {
    for (const double h : voxels)
    {
      const Result r = Measure(solid, h);
      std::printf("| %s | %.1f | %.3g | %zu | %+.3f | %.3f | %.1f %% |\n",
                  solid.name.c_str(),
                  solid.thickness,
                  h,
                  r.voxels,
                  r.meanError,
                  r.largestError,
                  100 * r.withinVoxel);
      std::fflush(stdout);
    }
  }
  return 0;
}
