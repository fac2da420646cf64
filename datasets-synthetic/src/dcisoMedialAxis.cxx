#include "dcisoMedialAxis.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dciso
{
namespace
{
/** Distance from (u, v) to the filled ellipse x^2/A^2 + y^2/B^2 <= 1, A >= B > 0: 0 inside, else
 * to the boundary's nearest point x = A^2 u / (t + A^2), y = B^2 v / (t + B^2), where t >= 0
 * solves (A u / (t + A^2))^2 + (B v / (t + B^2))^2 = 1 (bisection; Eberly's method). */
double DistanceToFilledEllipse(double A, double B, double u, double v)
{
  u = std::abs(u);
  v = std::abs(v);
  if ((u / A) * (u / A) + (v / B) * (v / B) <= 1.0)
  {
    return 0.0;
  }
  auto f = [&](double t)
  {
    const double x = A * u / (t + A * A), y = B * v / (t + B * B);
    return x * x + y * y - 1.0;
  };
  double low = 0.0, high = std::max(A * u, B * v) + A * A; // f(high) < 0
  for (int i = 0; i < 200 && high - low > 1e-15 * high; ++i)
  {
    const double mid = 0.5 * (low + high);
    (f(mid) > 0 ? low : high) = mid;
  }
  const double t = 0.5 * (low + high);
  const double x = A * A * u / (t + A * A), y = B * B * v / (t + B * B);
  return std::hypot(u - x, v - y);
}
} // namespace

EllipsoidMedialAxis::EllipsoidMedialAxis(const Vector3 & semiAxes, const Vector3 & center)
  : m_Center(center)
{
  std::iota(m_Axis.begin(), m_Axis.end(), 0);
  std::stable_sort(m_Axis.begin(), m_Axis.end(), [&](int i, int j) { return semiAxes[i] > semiAxes[j]; });
  const double a = semiAxes[m_Axis[0]], b = semiAxes[m_Axis[1]], c = semiAxes[m_Axis[2]];
  m_A = (a * a - c * c) / a;
  m_B = (b * b - c * c) / b;
  if (b == c)
  {
    m_A = (a * a - b * b) / a; // prolate: a segment
    m_B = 0.0;
  }
}

Vector3 EllipsoidMedialAxis::Local(const Vector3 & p) const
{
  return { p[m_Axis[0]] - m_Center[m_Axis[0]], p[m_Axis[1]] - m_Center[m_Axis[1]], p[m_Axis[2]] - m_Center[m_Axis[2]] };
}

double EllipsoidMedialAxis::Distance(const Vector3 & p) const
{
  const Vector3 q = Local(p);
  if (m_B == 0.0)
  {
    // A segment along the first axis (a point when A = 0).
    const double along = std::clamp(q[0], -m_A, m_A);
    return std::sqrt((q[0] - along) * (q[0] - along) + q[1] * q[1] + q[2] * q[2]);
  }
  const double inPlane = DistanceToFilledEllipse(m_A, m_B, q[0], q[1]);
  return std::hypot(inPlane, q[2]);
}

std::vector<Vector3> EllipsoidMedialAxis::Sample(double spacing) const
{
  std::vector<Vector3> out;
  auto global = [&](double x, double y)
  {
    Vector3 p = m_Center;
    p[m_Axis[0]] += x;
    p[m_Axis[1]] += y;
    out.push_back(p);
  };
  const int nx = static_cast<int>(std::ceil(m_A / spacing));
  if (m_B == 0.0)
  {
    for (int i = -nx; i <= nx; ++i)
    {
      global(std::clamp(i * spacing, -m_A, m_A), 0.0);
    }
    return out;
  }
  const int ny = static_cast<int>(std::ceil(m_B / spacing));
  for (int i = -nx; i <= nx; ++i)
  {
    for (int j = -ny; j <= ny; ++j)
    {
      const double x = i * spacing, y = j * spacing;
      if ((x / m_A) * (x / m_A) + (y / m_B) * (y / m_B) <= 1.0)
      {
        global(x, y);
      }
    }
  }
  // The rim too: the farthest sheet points from a pruned skeleton are there.
  const int rim = static_cast<int>(std::ceil(2 * M_PI * m_A / spacing));
  for (int k = 0; k < rim; ++k)
  {
    const double angle = 2 * M_PI * k / rim;
    global(m_A * std::cos(angle), m_B * std::sin(angle));
  }
  return out;
}
} // namespace dciso
