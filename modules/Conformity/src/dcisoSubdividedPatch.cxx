#include "dcisoSubdividedPatch.h"

#include "dcisoVector3.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace dciso
{
using Point = SubdividedPatch::Point;

Point SubdividedPatch::Circumcentre(const Point & a, const Point & b, const Point & c, double & radius)
{
  const Point u = Subtract(b, a), v = Subtract(c, a);
  const Point n = Cross(u, v);
  const double nn = Dot(n, n);
  const double uu = Dot(u, u), vv = Dot(v, v);
  const Point w{ uu * v[0] - vv * u[0], uu * v[1] - vv * u[1], uu * v[2] - vv * u[2] };
  const Point offset = Cross(w, n);
  if (!(nn > 0))
  {
    radius = 1e300;
    return a;
  }
  const Point centre{ a[0] + offset[0] / (2 * nn), a[1] + offset[1] / (2 * nn), a[2] + offset[2] / (2 * nn) };
  const Point r = Subtract(centre, a);
  radius = std::sqrt(Dot(r, r));
  return centre;
}

bool SubdividedPatch::InnerCircumcentre(const Point & a, const Point & b, const Point & c, Point & centre)
{
  double radius = 0;
  centre = Circumcentre(a, b, c, radius);
  const Point corners[3] = { a, b, c };
  const Point normal = Cross(Subtract(b, a), Subtract(c, a));
  bool inside = Dot(normal, normal) > 0;
  for (int e = 0; e < 3; ++e)
  {
    const Point & p = corners[e];
    const Point & q = corners[(e + 1) % 3];
    // Twice the area of (p, q, centre) against the triangle's, along its normal.
    inside = inside && Dot(Cross(Subtract(q, p), Subtract(centre, p)), normal) > 1e-3 * Dot(normal, normal);
  }
  return inside;
}

void SubdividedPatch::Add(const Triangle & t, std::uint32_t owner)
{
  for (int k = 0; k < 3; ++k)
  {
    if (m_HalfEdges.count(Key(t[k], t[(k + 1) % 3])) != 0)
    {
      throw SharedHalfEdge();
    }
  }
  const auto f = std::uint32_t(m_Parent.size());
  m_Parent.push_back(f);
  const std::size_t k = Append(t, owner, f);
  if (!m_JoinFlatNeighbours)
  {
    return;
  }
  for (int e = 0; e < 3; ++e)
  {
    const long n = Find(t[(e + 1) % 3], t[e]);
    if (n >= 0 && m_Owner[std::size_t(n)] == owner && Coplanar(t, m_Triangles[std::size_t(n)]))
    {
      m_Parent[Group(f)] = Group(m_Facet[std::size_t(n)]);
    }
  }
  for (int e = 0; e < 3; ++e)
  {
    const Triangle & now = m_Triangles[k];
    Legalize(now[e], now[(e + 1) % 3], now[(e + 2) % 3]);
  }
}

std::uint32_t SubdividedPatch::Group(std::uint32_t f)
{
  while (m_Parent[f] != f)
  {
    m_Parent[f] = m_Parent[m_Parent[f]];
    f = m_Parent[f];
  }
  return f;
}

bool SubdividedPatch::Coplanar(const Triangle & a, const Triangle & b) const
{
  const Point pa[3] = { m_Position(a[0]), m_Position(a[1]), m_Position(a[2]) };
  const Point pb[3] = { m_Position(b[0]), m_Position(b[1]), m_Position(b[2]) };
  const Point na = Cross(Subtract(pa[1], pa[0]), Subtract(pa[2], pa[0]));
  const Point nb = Cross(Subtract(pb[1], pb[0]), Subtract(pb[2], pb[0]));
  const Point c = Cross(na, nb);
  const double scale = std::sqrt(Dot(na, na) * Dot(nb, nb));
  return scale > 0 && Dot(na, nb) > 0 && std::sqrt(Dot(c, c)) < CoplanarSine * scale;
}

long SubdividedPatch::Find(std::uint32_t a, std::uint32_t b) const
{
  const auto found = m_HalfEdges.find(Key(a, b));
  return found == m_HalfEdges.end() ? -1 : long(found->second);
}

const std::vector<std::uint32_t> & SubdividedPatch::Around(std::uint32_t v) const
{
  static const std::vector<std::uint32_t> none;
  const auto found = m_Around.find(v);
  return found == m_Around.end() ? none : found->second;
}

void SubdividedPatch::Set(std::size_t k, const Triangle & t)
{
  m_Triangles[k] = t;
  for (int e = 0; e < 3; ++e)
  {
    m_HalfEdges[Key(t[e], t[(e + 1) % 3])] = std::uint32_t(k);
    m_Around[t[e]].push_back(std::uint32_t(k));
  }
  m_Changed.push_back(k);
}

void SubdividedPatch::Unset(std::size_t k)
{
  const Triangle & t = m_Triangles[k];
  for (int e = 0; e < 3; ++e)
  {
    m_HalfEdges.erase(Key(t[e], t[(e + 1) % 3]));
    auto & around = m_Around[t[e]];
    around.erase(std::find(around.begin(), around.end(), std::uint32_t(k)));
  }
}

std::size_t SubdividedPatch::Append(const Triangle & t, std::uint32_t owner, std::uint32_t facet)
{
  m_Triangles.emplace_back();
  m_Owner.push_back(owner);
  m_Facet.push_back(facet);
  Set(m_Triangles.size() - 1, t);
  return m_Triangles.size() - 1;
}

void SubdividedPatch::SplitEdge(std::uint32_t a, std::uint32_t b, std::uint32_t p)
{
  const long first = Find(a, b), second = Find(b, a);
  if (first < 0 || second < 0)
  {
    throw std::logic_error("an edge split needs both triangles on the edge");
  }
  std::vector<std::array<std::uint32_t, 2>> exposed;
  for (const long k : { first, second })
  {
    Triangle t = m_Triangles[std::size_t(k)];
    while (!((t[0] == a && t[1] == b) || (t[0] == b && t[1] == a)))
    {
      t = { t[1], t[2], t[0] };
    }
    // (x, y, c) with the edge x -> y becomes (x, p, c) and (p, y, c).
    Unset(std::size_t(k));
    Set(std::size_t(k), { t[0], p, t[2] });
    Append({ p, t[1], t[2] }, m_Owner[std::size_t(k)], m_Facet[std::size_t(k)]);
    exposed.push_back({ t[2], t[0] });
    exposed.push_back({ t[1], t[2] });
  }
  for (const auto & [x, y] : exposed)
  {
    Legalize(x, y, p);
  }
}

void SubdividedPatch::SplitTriangle(std::size_t k, std::uint32_t p)
{
  const Triangle t = m_Triangles[k];
  Unset(k);
  Set(k, { t[0], t[1], p });
  Append({ t[1], t[2], p }, m_Owner[k], m_Facet[k]);
  Append({ t[2], t[0], p }, m_Owner[k], m_Facet[k]);
  for (int e = 0; e < 3; ++e)
  {
    Legalize(t[e], t[(e + 1) % 3], p);
  }
}

void SubdividedPatch::Legalize(std::uint32_t x, std::uint32_t y, std::uint32_t p)
{
  const long mine = Find(x, y), across = Find(y, x);
  if (mine < 0 || across < 0 || Group(m_Facet[std::size_t(mine)]) != Group(m_Facet[std::size_t(across)]))
  {
    return;
  }
  const Triangle & own = m_Triangles[std::size_t(mine)];
  if (own[0] != p && own[1] != p && own[2] != p)
  {
    return;
  }
  const Triangle & other = m_Triangles[std::size_t(across)];
  const std::uint32_t d = other[0] != x && other[0] != y   ? other[0]
                          : other[1] != x && other[1] != y ? other[1]
                                                           : other[2];
  if (d == p || Find(p, d) >= 0 || Find(d, p) >= 0)
  {
    return;
  }
  const Point px = m_Position(x), py = m_Position(y), pp = m_Position(p), pd = m_Position(d);
  double radius = 0;
  const Point centre = Circumcentre(px, py, pp, radius);
  const Point r = Subtract(pd, centre);
  if (!(Dot(r, r) < radius * radius * (1 - 1e-9)))
  {
    return;
  }
  // The quadrilateral x, d, y, p must be convex: both new triangles face the old one's way, each
  // with an area of at least a millionth of the old one's (not three points on a line, which
  // rounding can make look convex).
  const Point normal = Cross(Subtract(py, px), Subtract(pp, px));
  const double least = 1e-6 * Dot(normal, normal);
  if (!(Dot(Cross(Subtract(pd, px), Subtract(pp, px)), normal) > least) ||
      !(Dot(Cross(Subtract(py, pd), Subtract(pp, pd)), normal) > least))
  {
    return;
  }
  Unset(std::size_t(mine));
  Unset(std::size_t(across));
  Set(std::size_t(mine), { x, d, p });
  Set(std::size_t(across), { d, y, p });
  Legalize(x, d, p);
  Legalize(d, y, p);
}

std::vector<std::size_t> SubdividedPatch::TakeChanged()
{
  std::vector<std::size_t> changed;
  changed.swap(m_Changed);
  return changed;
}
} // namespace dciso
