#ifndef dcisoMedialAxis_h
#define dcisoMedialAxis_h

#include "dcisoImplicitShapes.h"

#include <vector>

namespace dciso
{
/** \brief The analytic medial axis of an ellipsoid whose axes are the coordinate axes.
 *
 * With semi-axes a >= b >= c (in any order along x, y, z) centred at `center`:
 * - a > b > c: the elliptic disc in the plane of the two largest axes, semi-axes
 *   A = (a^2 - c^2) / a and B = (b^2 - c^2) / b;
 * - a > b = c (prolate): the segment of half-length (a^2 - b^2) / a along the largest axis;
 * - a = b > c (oblate): the disc of radius (a^2 - c^2) / a;
 * - a sphere: its centre. */
class EllipsoidMedialAxis
{
public:
  EllipsoidMedialAxis(const Vector3 & semiAxes, const Vector3 & center);

  /** Euclidean distance from p to the medial axis. */
  double Distance(const Vector3 & p) const;
  /** Points of the medial axis about `spacing` apart (a grid on a disc, steps on a segment). */
  std::vector<Vector3> Sample(double spacing) const;
  /** The semi-axes of the disc (A, B; B = 0 for a segment, both 0 for a point). */
  double SheetSemiAxisA() const { return m_A; }
  double SheetSemiAxisB() const { return m_B; }

private:
  /** p in the frame of the axis: coordinates along the largest, middle and smallest axes. */
  Vector3 Local(const Vector3 & p) const;
  Vector3 m_Center;
  std::array<int, 3> m_Axis; // largest, middle, smallest
  double m_A{ 0 }, m_B{ 0 };
};
} // namespace dciso

#endif
