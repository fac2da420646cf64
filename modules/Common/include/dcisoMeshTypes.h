#ifndef dcisoMeshTypes_h
#define dcisoMeshTypes_h

// Header-only: needs ITK's include path (every module that produces meshes has it).
#include <itkDefaultStaticMeshTraits.h>
#include <itkMesh.h>

namespace dciso
{
/** The mesh every dciso filter produces: double point data and *double coordinates*.
 *
 * `itk::Mesh<double, 3>` stores its coordinates as float (the traits' CoordRepType defaults to
 * float). Rounding C-vertices to float moved 1 in 3 coordinates of a 24^3 ellipsoid surface and
 * turned 6 of its 1,980 Delaunay facets into non-facets; so the toolkit uses double throughout. */
using SurfaceMesh = itk::Mesh<double, 3, itk::DefaultStaticMeshTraits<double, 3, 3, double, double, double>>;
} // namespace dciso

#endif
