#ifndef dcisoIndexToPhysical_h
#define dcisoIndexToPhysical_h

#include <array>

namespace dciso
{
/** \brief The map from continuous image index to physical coordinates: p = origin + D diag(spacing) i.
 *
 * This is the one function that computes the coordinates the toolkit writes. The Delaunay
 * triangulation, the facet tests, the Steiner points and the measure in a report all run on its
 * results, so that what is triangulated is, bit for bit, what is written: a rotation or a flip
 * applied afterwards would change CGAL's tie-breaking on cospherical points and round the
 * coordinates. Apply is compiled once (not inline), so every caller gets the same doubles.
 *
 * With the identity direction and a zero origin, Apply(i) is exactly i * spacing (the added terms
 * are exact zeros). */
class IndexToPhysical
{
public:
  using Vector = std::array<double, 3>;
  using Matrix = std::array<std::array<double, 3>, 3>;

  /** The identity: unit spacing, zero origin, identity direction. */
  IndexToPhysical();
  /** `direction` row by row; it must be a rotation, possibly with a flip (see
   * CheckDirectionIsOrthogonal); throws std::invalid_argument for a singular map. */
  IndexToPhysical(const Vector & origin, const Vector & spacing, const Matrix & direction);
  static IndexToPhysical FromSpacing(const Vector & spacing);

  /** origin + M index, summed in the order origin, column 0, 1, 2. */
  Vector Apply(const Vector & index) const;
  void Apply(const double * index, double * physical) const;
  /** M^-1 (physical - origin): the index of a physical point, to rounding. */
  Vector Inverse(const Vector & physical) const;

  /** The size, along each physical axis, of the bounding box of one voxel cube: sum_j |M_ij|. */
  Vector CubeExtent() const;
  /** det(D) < 0: triangles oriented outward in index space must be reversed. */
  bool Flips() const { return m_Flips; }
  const Vector & Origin() const { return m_Origin; }
  const Vector & Spacing() const { return m_Spacing; }
  const Matrix & Direction() const { return m_Direction; }
  /** D diag(spacing), row by row. */
  const Matrix & Linear() const { return m_Linear; }

private:
  Vector m_Origin{ 0, 0, 0 };
  Vector m_Spacing{ 1, 1, 1 };
  Matrix m_Direction{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
  Matrix m_Linear{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
  Matrix m_InverseLinear{ { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 } } };
  bool m_Flips{ false };
};
} // namespace dciso

#endif
