#include "dcisoMeshQuality.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace dciso
{
namespace
{
using Vector = std::array<double, 3>;

constexpr double DegreesPerRadian = 57.295779513082320876798154814105;
/** Bins of the histograms: the smallest angle of a triangle is at most 60 degrees, and the
 * smallest dihedral angle of a tetrahedron at most acos(1/3) = 70.53 degrees (the regular ones). */
constexpr std::size_t TriangleAngleBins = 12, TetrahedronAngleBins = 15;

Vector At(const double * points, std::uint32_t id)
{
  return { points[3 * std::size_t(id)], points[3 * std::size_t(id) + 1], points[3 * std::size_t(id) + 2] };
}
Vector Minus(const Vector & a, const Vector & b)
{
  return { a[0] - b[0], a[1] - b[1], a[2] - b[2] };
}
Vector Cross(const Vector & a, const Vector & b)
{
  return { a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0] };
}
double Dot(const Vector & a, const Vector & b)
{
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}
double Norm(const Vector & a)
{
  return std::sqrt(Dot(a, a));
}
/** The angle between two vectors, kept as (|a x b|, a . b), its sine and cosine times |a| |b|:
 * angles compare without an arc tangent, which the element's smallest and largest angle only need. */
struct Angle
{
  double sine{ 0 }, cosine{ 1 };
  Angle() = default;
  Angle(const Vector & a, const Vector & b)
    : sine(Norm(Cross(a, b)))
    , cosine(Dot(a, b))
  {
  }
  /** For angles in [0, 180]: sin(this - other) < 0, scaled by positive lengths; that is 0 for 0
   * against 180 too, which only a degenerate element has (both sines 0): there the cosines say. */
  bool operator<(const Angle & other) const
  {
    if (sine == 0 && other.sine == 0)
    {
      return cosine >= 0 && other.cosine < 0;
    }
    return sine * other.cosine < other.sine * cosine;
  }
  /** In degrees: atan2 keeps its digits near 0 and 180, where acos of a cosine does not. */
  double Degrees() const { return std::atan2(sine, cosine) * DegreesPerRadian; }
};

/** The smallest and largest of an element's angles, in degrees. */
template<std::size_t N>
std::array<double, 2> Extremes(const std::array<Angle, N> & angles)
{
  const auto [smallest, largest] = std::minmax_element(angles.begin(), angles.end());
  return { smallest->Degrees(), largest->Degrees() };
}

/** Accumulates the elements one by one. */
class Accumulator
{
public:
  Accumulator(MeshQuality & q, std::size_t bins)
    : m_Quality(q)
  {
    q.smallestAngleHistogram.assign(bins, 0);
    q.shortestEdge = q.smallestAngle = std::numeric_limits<double>::infinity();
  }
  void Edge(const Vector & e)
  {
    const double length = Norm(e);
    m_Quality.shortestEdge = std::min(m_Quality.shortestEdge, length);
    m_Quality.longestEdge = std::max(m_Quality.longestEdge, length);
  }
  /** The element's own angles, smallest and largest. */
  void Element(double smallest, double largest)
  {
    ++m_Quality.elements;
    m_Quality.smallestAngle = std::min(m_Quality.smallestAngle, smallest);
    m_Quality.largestAngle = std::max(m_Quality.largestAngle, largest);
    auto & h = m_Quality.smallestAngleHistogram;
    h[std::min(h.size() - 1, static_cast<std::size_t>(smallest / AngleBinWidthDegrees))] += 1;
  }
  /** After the last element: a mesh without elements has no edges or angles, reported as 0. */
  void Finish()
  {
    if (m_Quality.elements == 0)
    {
      m_Quality.shortestEdge = m_Quality.smallestAngle = 0;
    }
  }

private:
  MeshQuality & m_Quality;
};
} // namespace

MeshQuality TriangleQuality(const std::vector<double> & points, const std::vector<std::uint32_t> & triangles)
{
  if (points.size() % 3 != 0 || triangles.size() % 3 != 0)
  {
    throw std::invalid_argument("points and triangles must come in triples");
  }
  MeshQuality q;
  Accumulator add(q, TriangleAngleBins);
  for (std::size_t t = 0; t < triangles.size(); t += 3)
  {
    std::array<Vector, 3> p;
    for (int k = 0; k < 3; ++k)
    {
      if (triangles[t + k] >= points.size() / 3)
      {
        throw std::invalid_argument("a triangle refers to a point that does not exist");
      }
      p[k] = At(points.data(), triangles[t + k]);
    }
    std::array<Angle, 3> angles;
    for (int k = 0; k < 3; ++k)
    {
      const Vector & a = p[k];
      const Vector & b = p[(k + 1) % 3];
      const Vector & c = p[(k + 2) % 3];
      add.Edge(Minus(b, a));
      angles[k] = Angle(Minus(b, a), Minus(c, a));
    }
    const auto [smallest, largest] = Extremes(angles);
    add.Element(smallest, largest);
  }
  add.Finish();
  return q;
}

MeshQuality TetrahedronQuality(const double * points,
                               const std::uint32_t * tetrahedra,
                               std::size_t n,
                               const std::uint8_t * selected)
{
  // The corners of the two faces at each edge (i, j): the other two, k and l.
  constexpr int Edges[6][4] = { { 0, 1, 2, 3 }, { 0, 2, 3, 1 }, { 0, 3, 1, 2 },
                                { 1, 2, 0, 3 }, { 1, 3, 2, 0 }, { 2, 3, 0, 1 } };
  MeshQuality q;
  Accumulator add(q, TetrahedronAngleBins);
  for (std::size_t c = 0; c < n; ++c)
  {
    if (selected != nullptr && selected[c] == 0)
    {
      continue;
    }
    std::array<Vector, 4> p;
    for (int k = 0; k < 4; ++k)
    {
      p[k] = At(points, tetrahedra[4 * c + k]);
    }
    std::array<Angle, 6> angles;
    for (int k = 0; k < 6; ++k)
    {
      const auto & e = Edges[k];
      const Vector edge = Minus(p[e[1]], p[e[0]]);
      add.Edge(edge);
      // The faces' normals about the edge make the angle that the faces make (a quarter turn
      // about the edge takes each face's direction away from the edge to its normal).
      angles[k] = Angle(Cross(edge, Minus(p[e[2]], p[e[0]])), Cross(edge, Minus(p[e[3]], p[e[0]])));
    }
    const auto [smallest, largest] = Extremes(angles);
    add.Element(smallest, largest);
    // R / (3 r), with r = 3 V / (the faces' area) and the circumcentre from corner 0.
    const Vector a = Minus(p[1], p[0]), b = Minus(p[2], p[0]), d = Minus(p[3], p[0]);
    const double sixVolume = std::abs(Dot(a, Cross(b, d)));
    double faces = 0;
    for (int k = 0; k < 4; ++k)
    {
      faces += 0.5 * Norm(Cross(Minus(p[(k + 2) % 4], p[(k + 1) % 4]), Minus(p[(k + 3) % 4], p[(k + 1) % 4])));
    }
    const Vector bd = Cross(b, d), da = Cross(d, a), ab = Cross(a, b);
    Vector centre;
    for (int i = 0; i < 3; ++i)
    {
      centre[i] = Dot(a, a) * bd[i] + Dot(b, b) * da[i] + Dot(d, d) * ab[i];
    }
    // R = |centre| / (2 * 6V) and 3 r = 9 V / faces = 1.5 (6V) / faces, so R / (3 r) =
    // |centre| * faces / (3 (6V)^2).
    const double ratio =
      sixVolume > 0 ? Norm(centre) / sixVolume * faces / (3.0 * sixVolume) : std::numeric_limits<double>::infinity();
    q.largestRadiusRatio = std::max(q.largestRadiusRatio, ratio);
  }
  add.Finish();
  return q;
}
} // namespace dciso
