#ifndef dcisoValidationCases_h
#define dcisoValidationCases_h

// The cases of the surface validation: phantoms rendered on a grid, with what is known of them
// analytically (area, volume, Euler characteristic, the distance of a point to the boundary).

#include "dcisoImplicitShapes.h"
#include "dcisoIndexToPhysical.h"

#include <itkImage.h>

#include <functional>
#include <string>
#include <vector>

namespace dciso::validation
{
using ImageType = itk::Image<float, 3>;

struct ValidationCase
{
  std::string name;
  /** The family the case belongs to, for the report's tables (ellipsoid, spheroid, torus, ...). */
  std::string family;
  ImageType::Pointer image;
  double level{ 100 };
  bool byLabel{ false };
  /** The voxels are 0 or 1 (ITK's BinaryMask3DMeshSource applies). */
  bool binary{ false };
  /** Voxels across the case's largest extent, for the convergence plots. */
  unsigned resolution{ 0 };
  /** The analytic facts, where known (0: unknown). */
  double area{ 0 }, volume{ 0 };
  bool knownEuler{ false };
  long long surfaceEuler{ 0 };
  /** Distance (mm) of a physical point to the analytic boundary; empty if unknown. */
  std::function<double(const Vector3 &)> distance;
};

/** The image's index-to-physical map (origin, spacing, direction). */
IndexToPhysical GeometryOf(const ImageType * image);

/** The exact distance from a point to the boundary of an axis-aligned ellipsoid centred at 0 (its
 * local frame): the root of the Lagrange condition, by bisection. */
double DistanceToEllipsoid(const Vector3 & local, const Vector3 & semiAxes);

/** All cases at each of `resolutions` voxels across (ellipsoids, spheroids, tori), plus the fixed
 * ones (bone phantoms, noise, a label map). */
std::vector<ValidationCase> MakeValidationCases(const std::vector<unsigned> & resolutions);
} // namespace dciso::validation

#endif
