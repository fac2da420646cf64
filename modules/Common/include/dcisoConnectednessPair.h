#ifndef dcisoConnectednessPair_h
#define dcisoConnectednessPair_h

#include <array>
#include <string>

namespace dciso
{
/** The connectedness pair (kappa, lambda) of Attali & Lachaud, section 3.2: kappa is the
 * adjacency of the inner voxels (value >= level), lambda that of the outer voxels. Only the
 * four valid pairs exist. */
enum class ConnectednessPair
{
  Pair6_18,
  Pair6_26,
  Pair18_6,
  Pair26_6
};

constexpr std::array<ConnectednessPair, 4> AllConnectednessPairs = { ConnectednessPair::Pair6_18,
                                                                     ConnectednessPair::Pair6_26,
                                                                     ConnectednessPair::Pair18_6,
                                                                     ConnectednessPair::Pair26_6 };

/** Parses exactly "6,18", "6,26", "18,6" or "26,6"; throws std::invalid_argument otherwise. */
ConnectednessPair ParseConnectednessPair(const std::string & text);

/** "6,18" etc. */
std::string ToString(ConnectednessPair pair);

/** kappa: 6, 18 or 26. */
int InnerAdjacency(ConnectednessPair pair);

/** lambda: 6, 18 or 26. */
int OuterAdjacency(ConnectednessPair pair);

/** True when the inner voxels are the "fat" side (kappa in {18, 26}): C-edges on an ambiguous face
 * cut off the outer corners and loops are triangulated on the hull of the inner voxels. */
inline bool InnerIsFat(ConnectednessPair pair)
{
  return InnerAdjacency(pair) != 6;
}

} // namespace dciso

#endif
