// Prints the cube configuration table generated from the rules, for one pair or all four.
#include "dcisoCubeConfigurationTable.h"

#include <iostream>
#include <stdexcept>

int main(int argc, char * argv[])
{
  try
  {
    if (argc > 2)
    {
      std::cerr << "usage: dciso-print-cube-table [6,18|6,26|18,6|26,6]\n";
      return 2;
    }
    for (const auto pair : dciso::AllConnectednessPairs)
    {
      if (argc == 2 && dciso::ParseConnectednessPair(argv[1]) != pair)
      {
        continue;
      }
      std::cout << dciso::CubeConfigurationTable::Get(pair).Describe();
    }
    return 0;
  }
  catch (const std::exception & e)
  {
    std::cerr << "dciso-print-cube-table: " << e.what() << "\n";
    return 2;
  }
}
