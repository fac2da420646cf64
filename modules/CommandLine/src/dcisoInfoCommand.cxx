#include "dcisoArguments.h"
#include "dcisoCommands.h"
#include "dcisoImageIO.h"
#include "dcisoResourceChecks.h"

#include <iomanip>
#include <iostream>

namespace dciso::cli
{
namespace
{
struct PrintValueRange
{
  const std::string & path;
  template<typename TPixel>
  int operator()() const
  {
    const auto image = dciso::ReadScalarImage<TPixel>(path);
    const auto stats = dciso::ComputeValueStatistics<TPixel>(image);
    std::cout << "value range:  [" << stats.minimum << ", " << stats.maximum << "]\n";
    std::cout << "NaN voxels:   " << stats.nanVoxels << "\n";
    if (stats.infiniteVoxels > 0)
    {
      std::cout << "infinite:     " << stats.infiniteVoxels << "\n";
    }
    return 0;
  }
};
} // namespace

int RunInfo(const std::vector<std::string> & argv)
{
  Arguments args("info", {}, { "IMAGE" });
  args.Parse(argv);
  if (args.HelpRequested())
  {
    std::cout << args.Usage("Describes a 3D image (a file ITK reads, or a folder holding a DICOM series): size, "
                            "spacing, origin, direction, pixel type and value range.");
    return 0;
  }
  const std::string path = args.Positionals()[0];
  const auto info = dciso::ReadImageInformation(path);
  std::cout << std::setprecision(10);
  std::cout << "image:        " << path << " (" << info.format << ")\n";
  std::cout << "size:         " << info.size[0] << " x " << info.size[1] << " x " << info.size[2] << " voxels\n";
  std::cout << "spacing:      " << info.spacing[0] << " x " << info.spacing[1] << " x " << info.spacing[2] << " mm\n";
  std::cout << "origin:       " << info.origin[0] << ", " << info.origin[1] << ", " << info.origin[2] << " mm\n";
  std::cout << "direction:    ";
  for (int i = 0; i < 3; ++i)
  {
    std::cout << (i ? "; " : "[") << info.direction[i][0] << " " << info.direction[i][1] << " " << info.direction[i][2];
  }
  const double error = dciso::OrthogonalityError(info.direction);
  std::cout << "] ("
            << (error > 1e-4                             ? "NOT orthogonal: dciso will refuse it"
                : dciso::Determinant(info.direction) < 0 ? "rotation with a flip"
                                                         : "rotation")
            << ")\n";
  std::cout << "pixel type:   " << info.componentType << " (read as " << dciso::ToString(info.pixelType) << ")\n";
  return dciso::DispatchScalarPixelType(info.pixelType, PrintValueRange{ path });
}

} // namespace dciso::cli
