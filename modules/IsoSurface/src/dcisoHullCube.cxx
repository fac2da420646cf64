#include "dcisoHullCube.h"

#include "dcisoIsoSurfaceExtractor.h"

#include <algorithm>
#include <cmath>

namespace dciso
{
double EdgeCrossing(double ha, double hb, double level)
{
  double t = (level - ha) / (hb - ha);
  if (!std::isfinite(hb - ha) || !std::isfinite(level - ha))
  {
    // Values beyond half the double range (e.g. +-1.7e308): the differences overflow. Halved, the
    // same quotient (exact: halving is exact away from the subnormals).
    t = (level / 2 - ha / 2) / (hb / 2 - ha / 2);
  }
  return std::clamp(t, EdgeParameterEpsilon, 1.0 - EdgeParameterEpsilon);
}

void TriangulateCubeOfValues(const std::array<double, 8> & values,
                             double level,
                             const CubeConfigurationTable & table,
                             HullCube & cube)
{
  cube.configuration = 0;
  for (unsigned i = 0; i < 8; ++i)
  {
    cube.configuration |= (values[i] >= level ? 1u : 0u) << i;
  }
  const CubeConfiguration & conf = table[cube.configuration];
  if (conf.numberOfLoops == 0)
  {
    cube.outcome = CubeTriangulationOutcome();
    return;
  }
  const auto & edges = CubeEdges();
  for (int l = 0; l < conf.numberOfLoops; ++l)
  {
    for (int i = 0; i < conf.loops[l].size; ++i)
    {
      const int e = conf.loops[l].edges[i];
      const CubeEdge & edge = edges[e];
      const unsigned c = edge.corner0;
      LocalPoint & p = cube.edgePoints[e];
      p = { double(c & 1u), double((c >> 1) & 1u), double((c >> 2) & 1u) };
      p[edge.axis] = EdgeCrossing(values[edge.corner0], values[edge.corner1], level);
    }
  }
  cube.outcome = TriangulateCube(cube.configuration, table, cube.edgePoints.data(), cube.triangles.data());
}

} // namespace dciso
