// The triangulation as it would be with one more point: ConflictZone, worked out as it is asked.
#include "dcisoDelaunayTriangulationImpl.h"

#include <algorithm>
#include <iterator>
#include <stdexcept>

namespace dciso
{
/** The point, the cell that holds it, and the cells around the edge asked last (kept to reuse
 * their storage). */
struct ConflictZone::Located
{
  DelaunayKernel::Point_3 point;
  CgalDelaunay::Cell_handle cell;
  mutable std::vector<CgalDelaunay::Cell_handle> ring;
  mutable std::vector<char> inConflict;
};

namespace
{
/** Is cell h in conflict with the zone's point (RingAround's test)? */
bool InConflict(const CgalDelaunay & t, const ConflictZone::Located & at, CgalDelaunay::Cell_handle h)
{
  return h == at.cell || t.side_of_sphere(h, at.point, true) == CGAL::ON_BOUNDED_SIDE;
}

/** Appends the cells around the edge (u, v) of a 3D triangulation to `out`, in order; none if
 * (u, v) is no edge. */
void AppendCellsAround(const CgalDelaunay & t,
                       CgalDelaunay::Vertex_handle u,
                       CgalDelaunay::Vertex_handle v,
                       std::vector<CgalDelaunay::Cell_handle> & out)
{
  const CgalDelaunay::Cell_handle cell = CellAroundHolding(u, v, CgalDelaunay::Vertex_handle());
  if (cell == CgalDelaunay::Cell_handle())
  {
    return;
  }
  const auto first = t.incident_cells(cell, cell->index(u), cell->index(v));
  auto c = first;
  do
  {
    out.push_back(c);
  } while (++c != first);
}

/** The cells around the edge (u, v) of a 3D triangulation, in order, into at.ring, and whether
 * each is in conflict with the point: CGAL's own test in find_conflicts (the point inside the
 * circumsphere, under its symbolic perturbation; the cell that holds the point always is). The
 * conflict zone is connected, so these are the cells around (u, v) that it holds. None if (u, v) is
 * no edge. */
void RingAround(const CgalDelaunay & t,
                const ConflictZone::Located & at,
                CgalDelaunay::Vertex_handle u,
                CgalDelaunay::Vertex_handle v)
{
  at.ring.clear();
  at.inConflict.clear();
  AppendCellsAround(t, u, v, at.ring);
  for (const auto & h : at.ring)
  {
    at.inConflict.push_back(InConflict(t, at, h));
  }
}
} // namespace

/** The rings, one after another, and where each starts (one more at the end); the generation of
 * the triangulation they were walked on. */
struct EdgeRings::Rings
{
  std::vector<CgalDelaunay::Cell_handle> cells;
  std::vector<std::size_t> start;
  std::uint64_t generation{ 0 };
};

EdgeRings::EdgeRings(const DelaunayTriangulation & base, std::vector<std::array<std::uint32_t, 2>> edges)
  : m_Base(base)
  , m_Edges(std::move(edges))
{
}

EdgeRings::~EdgeRings() = default;
EdgeRings::EdgeRings(EdgeRings &&) noexcept = default;

std::size_t EdgeRings::CountFacetsWithPoint(const ConflictZone & zone, std::vector<std::size_t> & count) const
{
  const DelaunayTriangulation::Impl & impl = m_Base.Implementation();
  const CgalDelaunay & t = impl.triangulation;
  if (m_Rings == nullptr || m_Rings->generation != impl.generation)
  {
    m_Rings = std::make_unique<Rings>();
    m_Rings->generation = impl.generation;
    m_Rings->start.push_back(0);
    for (const auto & [a, b] : m_Edges)
    {
      if (a != b)
      {
        AppendCellsAround(t, impl.vertex[a], impl.vertex[b], m_Rings->cells);
      }
      m_Rings->start.push_back(m_Rings->cells.size());
    }
  }
  std::size_t lost = 0;
  for (std::size_t e = 0; e < m_Edges.size(); ++e)
  {
    // A facet through the edge between a cell in conflict and one that is not; no edge left when
    // every cell around it is in conflict.
    const std::size_t first = m_Rings->start[e], end = m_Rings->start[e + 1];
    if (first == end)
    {
      ++lost;
      continue;
    }
    const bool front = InConflict(t, *zone.m_Located, m_Rings->cells[first]);
    bool mixed = false;
    for (std::size_t k = first + 1; k < end && !mixed; ++k)
    {
      mixed = InConflict(t, *zone.m_Located, m_Rings->cells[k]) != front;
    }
    count[e] += mixed ? 1 : 0;
    lost += !mixed && front ? 1 : 0;
  }
  return lost;
}

ConflictZone DelaunayTriangulation::Conflicts(double x, double y, double z, std::uint32_t near) const
{
  const Impl & impl = *m_Impl;
  const CgalDelaunay & t = impl.triangulation;
  if (t.dimension() < 3)
  {
    throw std::logic_error("Conflicts needs a 3D Delaunay triangulation");
  }
  ConflictZone zone(*this);
  zone.m_PointId = static_cast<std::uint32_t>(impl.vertex.size());
  auto located = std::make_shared<ConflictZone::Located>();
  located->point = DelaunayKernel::Point_3(x, y, z);
  CgalDelaunay::Locate_type type;
  int li, lj;
  located->cell = t.locate(located->point, type, li, lj, impl.StartCell(near));
  zone.m_OnVertex = type == CgalDelaunay::VERTEX;
  zone.m_Located = std::move(located);
  return zone;
}

void ConflictZone::FindZone() const
{
  if (m_ZoneFound)
  {
    return;
  }
  m_ZoneFound = true;
  const CgalDelaunay & t = m_Base.Implementation().triangulation;
  std::vector<CgalDelaunay::Facet> boundary;
  t.find_conflicts(m_Located->point, m_Located->cell, std::back_inserter(boundary), CGAL::Emptyset_iterator());
  // The ids of a facet's finite vertices, sorted; how many there are.
  const auto infinite = t.infinite_vertex();
  auto finiteIds = [&](const CgalDelaunay::Facet & f, std::array<std::uint32_t, 3> & out)
  {
    int n = 0;
    for (int k = 0; k < 3; ++k)
    {
      const auto v = f.first->vertex((f.second + 1 + k) & 3);
      if (v != infinite)
      {
        out[n++] = v->info();
      }
    }
    std::sort(out.begin(), out.begin() + n);
    return n;
  };
  std::array<std::uint32_t, 3> v;
  // Each edge of a boundary facet makes a facet with the point; a boundary facet with the infinite
  // vertex still has one finite edge.
  for (const auto & facet : boundary)
  {
    const int n = finiteIds(facet, v);
    for (int a = 0; a < n; ++a)
    {
      for (int b = a + 1; b < n; ++b)
      {
        m_BoundaryEdges.push_back({ v[a], v[b] });
      }
    }
  }
  std::sort(m_BoundaryEdges.begin(), m_BoundaryEdges.end());
  m_BoundaryEdges.erase(std::unique(m_BoundaryEdges.begin(), m_BoundaryEdges.end()), m_BoundaryEdges.end());
}

bool ConflictZone::OnZoneBoundary(std::uint32_t a, std::uint32_t b) const
{
  const DelaunayTriangulation::Impl & impl = m_Base.Implementation();
  RingAround(impl.triangulation, *m_Located, impl.vertex[a], impl.vertex[b]);
  const auto & in = m_Located->inConflict;
  // A facet through (a, b) between a cell in conflict and one that is not.
  return !in.empty() && std::find(in.begin(), in.end(), char(!in.front())) != in.end();
}

bool ConflictZone::IsFacet(std::uint32_t a, std::uint32_t b, std::uint32_t c) const
{
  std::array<std::uint32_t, 3> ids{ a, b, c };
  std::sort(ids.begin(), ids.end());
  if (ids[2] == m_PointId)
  {
    return ids[1] != m_PointId && ids[0] != ids[1] && OnZoneBoundary(ids[0], ids[1]);
  }
  if (!m_Base.IsFacet(a, b, c))
  {
    return false;
  }
  std::vector<std::uint32_t> thirds;
  FacetsOnEdge(a, b, thirds);
  return std::find(thirds.begin(), thirds.end(), c) != thirds.end();
}

void ConflictZone::FacetsOnEdge(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t> & out) const
{
  out.clear();
  if (a == b)
  {
    return;
  }
  if (a == m_PointId || b == m_PointId)
  {
    // The facets through the point: its edge to the other vertex with each boundary edge there.
    FindZone();
    const std::uint32_t other = a == m_PointId ? b : a;
    for (const auto & e : m_BoundaryEdges)
    {
      if (e[0] == other || e[1] == other)
      {
        out.push_back(e[0] == other ? e[1] : e[0]);
      }
    }
    return;
  }
  const DelaunayTriangulation::Impl & impl = m_Base.Implementation();
  const CgalDelaunay & t = impl.triangulation;
  const CgalDelaunay::Vertex_handle u = impl.vertex[a], v = impl.vertex[b];
  RingAround(t, *m_Located, u, v);
  const auto & ring = m_Located->ring;
  const auto & in = m_Located->inConflict;
  const std::size_t m = ring.size();
  bool mixed = false;
  // Consecutive cells k and k + 1 share the facet (u, v, x): the insertion destroys it if both
  // are in conflict, and makes (u, v, point) if one of the two is.
  for (std::size_t k = 0; k < m; ++k)
  {
    const CgalDelaunay::Cell_handle c = ring[k], next = ring[(k + 1) % m];
    mixed = mixed || in[k] != in[(k + 1) % m];
    for (int i = 0; i < 4; ++i)
    {
      const CgalDelaunay::Vertex_handle x = c->vertex(i);
      if (x != u && x != v && next->has_vertex(x))
      {
        if (x != t.infinite_vertex() && !(in[k] && in[(k + 1) % m]))
        {
          out.push_back(x->info());
        }
        break;
      }
    }
  }
  if (mixed)
  {
    out.push_back(m_PointId);
  }
}
} // namespace dciso
