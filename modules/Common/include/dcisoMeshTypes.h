#ifndef dcisoMeshTypes_h
#define dcisoMeshTypes_h

// Header-only: needs ITK's include path (every module that produces meshes has it).
#include <itkDefaultStaticMeshTraits.h>
#include <itkMesh.h>

#include <cstdint>
#include <vector>

namespace dciso
{
/** The mesh every dciso filter produces: double point data and *double coordinates*.
 *
 * `itk::Mesh<double, 3>` stores its coordinates as float (the traits' CoordRepType defaults to
 * float). Rounding C-vertices to float moved 1 in 3 coordinates of a 24^3 ellipsoid surface and
 * turned 6 of its 1,980 Delaunay facets into non-facets; so the toolkit uses double throughout. */
using SurfaceMesh = itk::Mesh<double, 3, itk::DefaultStaticMeshTraits<double, 3, 3, double, double, double>>;

/** Marks a filter's output mesh as holding what was asked of it. A mesh comes out of
 * itk::PointSet::Initialize with no buffered region, so without this every downstream Update sees
 * the request as not met and runs the filter again (and everything above it). Call it last in
 * GenerateData. */
template<typename TMesh>
void MarkOutputBuffered(TMesh * output)
{
  output->SetBufferedRegion(output->GetRequestedRegion());
}

/** A mesh as flat arrays: x, y, z per point and the point ids of each cell, cell after cell. */
struct MeshArrays
{
  std::vector<double> points;
  std::vector<std::uint32_t> triangles;
};

inline MeshArrays ToArrays(const SurfaceMesh * mesh)
{
  MeshArrays arrays;
  arrays.points.reserve(3 * mesh->GetNumberOfPoints());
  for (auto it = mesh->GetPoints()->Begin(); it != mesh->GetPoints()->End(); ++it)
  {
    arrays.points.insert(arrays.points.end(), { it.Value()[0], it.Value()[1], it.Value()[2] });
  }
  arrays.triangles.reserve(3 * mesh->GetNumberOfCells());
  for (auto it = mesh->GetCells()->Begin(); it != mesh->GetCells()->End(); ++it)
  {
    for (auto id = it.Value()->PointIdsBegin(); id != it.Value()->PointIdsEnd(); ++id)
    {
      arrays.triangles.push_back(static_cast<std::uint32_t>(*id));
    }
  }
  return arrays;
}
} // namespace dciso

#endif
