#include "dcisoIsoSurfaceTestSupport.h"

namespace dciso::test
{
MeshArrays ToArrays(const SurfaceMesh * mesh)
{
  MeshArrays arrays;
  arrays.points.reserve(3 * mesh->GetNumberOfPoints());
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    const auto & p = it.Value();
    arrays.points.insert(arrays.points.end(), { p[0], p[1], p[2] });
  }
  arrays.triangles.reserve(3 * mesh->GetNumberOfCells());
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    const auto * cell = it.Value();
    for (auto id = cell->PointIdsBegin(); id != cell->PointIdsEnd(); ++id)
    {
      arrays.triangles.push_back(static_cast<std::uint32_t>(*id));
    }
  }
  return arrays;
}

SurfaceMeshReport Analyze(const SurfaceMesh * mesh)
{
  const MeshArrays arrays = ToArrays(mesh);
  return AnalyzeSurfaceMesh(arrays.points, arrays.triangles);
}
} // namespace dciso::test
