#include "dcisoIndexToPhysical.h"

#include "dcisoResourceChecks.h"

#include <cmath>
#include <stdexcept>

namespace dciso
{
IndexToPhysical::IndexToPhysical() = default;

IndexToPhysical::IndexToPhysical(const Vector & origin, const Vector & spacing, const Matrix & direction)
  : m_Origin(origin)
  , m_Spacing(spacing)
  , m_Direction(direction)
{
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      m_Linear[i][j] = direction[i][j] * spacing[j];
    }
  }
  const Matrix & m = m_Linear;
  const double det = Determinant(m);
  if (!(std::abs(det) > 0) || !std::isfinite(det))
  {
    throw std::invalid_argument("the index-to-physical map is singular (a zero or non-finite spacing or direction)");
  }
  // The inverse by cofactors: exact enough for a direction that is orthogonal only to float
  // precision (NIfTI headers), where the transpose would be off by 1e-7.
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      const int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
      m_InverseLinear[i][j] = (m[r0][c0] * m[r1][c1] - m[r0][c1] * m[r1][c0]) / det;
    }
  }
  m_Flips = Determinant(direction) < 0;
}

IndexToPhysical IndexToPhysical::FromSpacing(const Vector & spacing)
{
  return IndexToPhysical({ 0, 0, 0 }, spacing, { { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } });
}

void IndexToPhysical::Apply(const double * index, double * physical) const
{
  for (int i = 0; i < 3; ++i)
  {
    double p = m_Origin[i];
    p += m_Linear[i][0] * index[0];
    p += m_Linear[i][1] * index[1];
    p += m_Linear[i][2] * index[2];
    physical[i] = p;
  }
}

IndexToPhysical::Vector IndexToPhysical::Apply(const Vector & index) const
{
  Vector p;
  Apply(index.data(), p.data());
  return p;
}

IndexToPhysical::Vector IndexToPhysical::Inverse(const Vector & physical) const
{
  const Vector d{ physical[0] - m_Origin[0], physical[1] - m_Origin[1], physical[2] - m_Origin[2] };
  Vector index;
  for (int i = 0; i < 3; ++i)
  {
    index[i] = m_InverseLinear[i][0] * d[0] + m_InverseLinear[i][1] * d[1] + m_InverseLinear[i][2] * d[2];
  }
  return index;
}

IndexToPhysical::Vector IndexToPhysical::CubeExtent() const
{
  Vector extent;
  for (int i = 0; i < 3; ++i)
  {
    extent[i] = std::abs(m_Linear[i][0]) + std::abs(m_Linear[i][1]) + std::abs(m_Linear[i][2]);
  }
  return extent;
}
} // namespace dciso
