#ifndef dcisoHullCube_h
#define dcisoHullCube_h

#include "dcisoLoopTriangulation.h"

#include <array>

namespace dciso
{
/** The edge parameter t of the C-vertex between corner values ha (t = 0) and hb (t = 1): the
 * linear interpolation of `level`, kept EdgeParameterEpsilon off both corners, so that a C-vertex
 * never sits on a voxel. */
double EdgeCrossing(double ha, double hb, double level);

/** One 8-cube of the hull mode, from its corner values. */
struct HullCube
{
  /** Bit i set when corner i (at (i&1, (i>>1)&1, (i>>2)&1)) is inner: value >= level. */
  unsigned configuration{ 0 };
  /** The C-vertex on each cube edge of the configuration's loops, cube-local. */
  std::array<LocalPoint, 12> edgePoints{};
  /** Triples of cube edge ids, outward. */
  std::array<LoopTriangle, 12> triangles{};
  CubeTriangulationOutcome outcome;
};

/** \brief What the extractor does for one surface cube in hull mode: the configuration, the
 * C-vertices by EdgeCrossing, and TriangulateCube. The sharing of C-vertices between neighbouring
 * cubes is left out; this is the unit that the per-cube benchmarks time. A cube with no loop
 * (all corners inner, or all outer) stops after its configuration, and its other fields keep their
 * old values: the extractor never visits such a cube. */
void TriangulateCubeOfValues(const std::array<double, 8> & values,
                             double level,
                             const CubeConfigurationTable & table,
                             HullCube & cube);

} // namespace dciso

#endif
