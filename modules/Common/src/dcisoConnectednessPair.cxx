#include "dcisoConnectednessPair.h"

#include <stdexcept>

namespace dciso
{
ConnectednessPair ParseConnectednessPair(const std::string & text)
{
  for (const ConnectednessPair pair : AllConnectednessPairs)
  {
    if (text == ToString(pair))
    {
      return pair;
    }
  }
  throw std::invalid_argument("invalid connectedness pair '" + text +
                              "': expected one of 6,18 6,26 18,6 26,6 (inner,outer adjacency)");
}

std::string ToString(ConnectednessPair pair)
{
  switch (pair)
  {
    case ConnectednessPair::Pair6_18:
      return "6,18";
    case ConnectednessPair::Pair6_26:
      return "6,26";
    case ConnectednessPair::Pair18_6:
      return "18,6";
    case ConnectednessPair::Pair26_6:
      return "26,6";
  }
  throw std::invalid_argument("invalid connectedness pair value");
}

int InnerAdjacency(ConnectednessPair pair)
{
  switch (pair)
  {
    case ConnectednessPair::Pair6_18:
    case ConnectednessPair::Pair6_26:
      return 6;
    case ConnectednessPair::Pair18_6:
      return 18;
    case ConnectednessPair::Pair26_6:
      return 26;
  }
  throw std::invalid_argument("invalid connectedness pair value");
}

int OuterAdjacency(ConnectednessPair pair)
{
  switch (pair)
  {
    case ConnectednessPair::Pair6_18:
      return 18;
    case ConnectednessPair::Pair6_26:
      return 26;
    case ConnectednessPair::Pair18_6:
    case ConnectednessPair::Pair26_6:
      return 6;
  }
  throw std::invalid_argument("invalid connectedness pair value");
}

} // namespace dciso
