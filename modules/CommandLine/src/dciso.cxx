// dciso: Delaunay-conforming iso-surfaces, volume meshes and skeletons from 3D images.
#include "dcisoArguments.h"
#include "dcisoAtomicOutput.h"
#include "dcisoCommands.h"

#include <itkMacro.h>
#include <itkOutputWindow.h>

#include <cstring>
#include <iostream>
#include <new>
#include <string>
#include <vector>

namespace
{
const char * const Help =
  "usage: dciso COMMAND [arguments] [options]\n"
  "\n"
  "Iso-surfaces that lie in the Delaunay triangulation of their vertices (Attali & Lachaud, 1999).\n"
  "\n"
  "commands:\n"
  "  phantom SHAPE -o IMAGE    write a synthetic phantom and its analytic facts (.json)\n"
  "  info IMAGE                describe an image: size, spacing, direction, pixel type, range\n"
  "  surface IMAGE -o MESH     the iso-surface as a closed oriented triangle mesh\n"
  "  volume IMAGE -o MESH      the inner Delaunay tetrahedra as a volume mesh (.vtu)\n"
  "  skeleton IMAGE -o MESH    the pruned Voronoi skeleton with ball radii (.vtp)\n"
  "  thickness IMAGE -o IMAGE  local thickness per voxel from the skeleton's balls\n"
  "  run IMAGE -o DIR          surface, volume, skeleton, thickness and one report\n"
  "\n"
  "'dciso COMMAND --help' describes each command. Exit codes: 0 done, 1 failed (the message says\n"
  "why, and no partial output is left), 2 bad command line.\n";
} // namespace

int main(int argc, char * argv[])
{
  // ITK warnings go to stderr through our own messages, not ITK's window.
  itk::OutputWindow::SetGlobalWarningDisplay(false);
  dciso::RemovePartialOutputsOnSignals();
  if (argc < 2 || std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)
  {
    std::cout << Help;
    return argc < 2 ? 2 : 0;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try
  {
    if (command == "phantom")
      return dciso::cli::RunPhantom(args);
    if (command == "info")
      return dciso::cli::RunInfo(args);
    if (command == "surface")
      return dciso::cli::RunSurface(args);
    if (command == "volume")
      return dciso::cli::RunVolume(args);
    if (command == "skeleton")
      return dciso::cli::RunSkeleton(args);
    if (command == "thickness")
      return dciso::cli::RunThickness(args);
    if (command == "run")
      return dciso::cli::RunAll(args);
    std::cerr << "dciso: unknown command '" << command << "' (see dciso --help)\n";
    return 2;
  }
  catch (const dciso::cli::UsageError & e)
  {
    std::cerr << "dciso " << command << ": " << e.what() << "\n";
    return 2;
  }
  catch (const itk::ExceptionObject & e)
  {
    std::cerr << "dciso " << command << ": error: " << e.GetDescription() << "\n";
    return 1;
  }
  catch (const std::bad_alloc &)
  {
    std::cerr << "dciso " << command << ": error: out of memory\n";
    return 1;
  }
  catch (const std::exception & e)
  {
    std::cerr << "dciso " << command << ": error: " << e.what() << "\n";
    return 1;
  }
}
