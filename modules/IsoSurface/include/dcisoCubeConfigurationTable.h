#ifndef dcisoCubeConfigurationTable_h
#define dcisoCubeConfigurationTable_h

#include "dcisoConnectednessPair.h"

#include <array>
#include <cstdint>
#include <string>

namespace dciso
{
/** Geometry of the 8-cube (paper, section 3.1). Corner i sits at (i&1, (i>>1)&1, (i>>2)&1).
 * Cube edge e (0..11) runs along axis a = e / 4 from corner Corner0 (bit a clear) to Corner1. */
struct CubeEdge
{
  std::uint8_t axis;
  std::uint8_t corner0;
  std::uint8_t corner1;
};

/** The 12 cube edges, e = 4 * axis + (bit of the lower other axis) + 2 * (bit of the higher). */
const std::array<CubeEdge, 12> & CubeEdges();

/** Do two cube edges lie on a common face of the cube? A chord between C-vertices on a common
 * face lies on that face, which the neighbouring cube shares. */
bool CubeEdgesShareAFace(int e1, int e2);

constexpr int MaximumLoopsPerCube = 4;
constexpr int MaximumLoopSize = 12;

/** A C-loop: the cycle of C-edges within one cube, as cube edge ids (one C-vertex each). The
 * order is the loop's orientation: any triangle (v_i, v_j, v_k) with i < j < k of its disk faces
 * outward, from the inner to the outer voxels. */
struct CLoop
{
  std::uint8_t size{ 0 };
  std::array<std::uint8_t, MaximumLoopSize> edges{};
};

/** Everything the iso-surface needs to know about one configuration (the 8-bit mask of inner
 * corners) under one connectedness pair. */
struct CubeConfiguration
{
  std::uint8_t numberOfLoops{ 0 };
  std::array<CLoop, MaximumLoopsPerCube> loops{};
  /** Special case of figure 1(d): loops[0] and loops[1] (two 3-loops around opposite corners)
   * are joined by a tube of 6 triangles instead of being closed by one triangle each. */
  bool tube{ false };
  /** k - 2 per loop of k C-vertices, or 6 for a tube: the count does not depend on geometry. */
  std::uint8_t numberOfTriangles{ 0 };
  /** Largest loop in this configuration: loops of 4 or more depend on the C-vertex geometry. */
  std::uint8_t largestLoop{ 0 };
};

/** \brief The per-configuration table of section 3.4, for one connectedness pair.
 *
 * Generate() derives it from the rules, it is never typed by hand:
 *  - a C-vertex on every cube edge between an inner and an outer corner;
 *  - on a face with 2 C-vertices one C-edge; on a face with 4 (inner corners on one diagonal) the
 *    C-edges cut off the outer corners when kappa is 18 or 26 and the inner corners when kappa is 6;
 *  - every C-edge is oriented so that, seen from outside the cube, the outer side is on its left;
 *  - C-loops are the cycles of C-edges, each started at its smallest cube edge;
 *  - (26,6) with exactly two opposite inner corners, and (6,26) with exactly two opposite outer
 *    corners, join the two 3-loops by a tube.
 * Which triangulation a loop of 4 or more C-vertices gets is decided at run time by exact
 * orientation tests on its C-vertices (Lemma 1), see dcisoLoopTriangulation.h. */
class CubeConfigurationTable
{
public:
  static CubeConfigurationTable Generate(ConnectednessPair pair);

  /** The table of a pair, generated once (thread-safe) on first use. */
  static const CubeConfigurationTable & Get(ConnectednessPair pair);

  const CubeConfiguration & operator[](unsigned configuration) const { return m_Configurations[configuration]; }

  ConnectednessPair Pair() const { return m_Pair; }

  /** A human-readable listing of the whole table (for docs/ and for review). */
  std::string Describe() const;

private:
  ConnectednessPair m_Pair{ ConnectednessPair::Pair6_18 };
  std::array<CubeConfiguration, 256> m_Configurations{};
};

} // namespace dciso

#endif
