#include "dcisoIsoSurfaceTestSupport.h"

namespace dciso::test
{
SurfaceMeshReport Analyze(const SurfaceMesh * mesh)
{
  const MeshArrays arrays = ToArrays(mesh);
  return AnalyzeSurfaceMesh(arrays.points, arrays.triangles);
}
} // namespace dciso::test
