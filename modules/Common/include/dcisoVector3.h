#ifndef dcisoVector3_h
#define dcisoVector3_h

#include <array>

namespace dciso
{
/** Three-vectors as std::array<double, 3>, and the few operations the geometry code needs. */
using Vector3 = std::array<double, 3>;

inline Vector3 Subtract(const Vector3 & a, const Vector3 & b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}

inline Vector3 Cross(const Vector3 & a, const Vector3 & b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}

inline double Dot(const Vector3 & a, const Vector3 & b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
} // namespace dciso

#endif
