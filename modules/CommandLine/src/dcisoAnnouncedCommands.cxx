// `dciso volume` and `dciso skeleton`: announced in the help, not built yet. They say so, exit 1,
// and never pretend to work.
#include "dcisoCommands.h"

#include <iostream>

namespace dciso::cli
{
int RunNotAvailableYet(const std::string & command, const std::vector<std::string> & argv)
{
  for (const auto & a : argv)
  {
    if (a == "--help" || a == "-h")
    {
      std::cout << "usage: dciso " << command << " IMAGE -o MESH [options]\n\n"
                << (command == "volume" ? "The inner Delaunay tetrahedra as a volume mesh."
                                        : "The Voronoi skeleton of the inner Delaunay elements, with ball radii.")
                << "\nNot available yet in this release: the stage after the Delaunay-conforming surface.\n";
      return 0;
    }
  }
  std::cerr << "dciso " << command << ": not available yet in this release (the next stage after the surface); "
            << "'dciso surface' builds the Delaunay-conforming surface it will start from\n";
  return 1;
}

} // namespace dciso::cli
