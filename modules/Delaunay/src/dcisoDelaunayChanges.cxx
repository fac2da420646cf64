#include "dcisoDelaunayTriangulationImpl.h"

#include <algorithm>
#include <array>
#include <iterator>
#include <stdexcept>
#include <utility>
#include <vector>

// The changes to a DelaunayTriangulation after its build: Steiner points inserted and removed,
// and the ids renumbered.
namespace dciso
{
namespace
{
/** Insertions whose cells are kept for RemoveLast: a try inserts a few points (one, a pair, a ring
 * or a stack of rings) and takes them back in reverse order, and a subdivision of the conforming
 * refinement that fails takes back all of its points, up to 20,000. With 64, the 415 stacks of
 * rings of more than 64 points (up to 282) on the noisy bone with 1.25 mm slices under (26,6) left
 * 17,824 removals to CGAL's removal, 7 % of the time. With 512, on uniform noise with 2.5 mm
 * slices the subdivisions taken back (271 k points) were 9 % of the time: 20,000 took that surface
 * from 55.4 to 52.5 s, and its peak from 349 to 375 MB (each kept insertion holds its zone's cells,
 * about 2 kB). A removal of another vertex (Remove) empties the list. */
constexpr std::size_t UndoableInsertions = 20000;

using CellVertices = std::array<CgalDelaunay::Vertex_handle, 4>;

CellVertices VerticesOf(CgalDelaunay::Cell_handle c)
{
  return { c->vertex(0), c->vertex(1), c->vertex(2), c->vertex(3) };
}

/** The cells in conflict with p, found as CGAL's insert finds them, and kept in `undo`; then the
 * point inserted in their hole, as CGAL's insert does. */
CgalDelaunay::Vertex_handle InsertKeepingTheZone(CgalDelaunay & t,
                                                 const DelaunayKernel::Point_3 & p,
                                                 CgalDelaunay::Cell_handle start,
                                                 InsertionUndo & undo)
{
  CgalDelaunay::Locate_type type;
  int li, lj;
  const CgalDelaunay::Cell_handle cell = t.locate(p, type, li, lj, start);
  if (type == CgalDelaunay::VERTEX)
  {
    return CgalDelaunay::Vertex_handle();
  }
  std::vector<CgalDelaunay::Cell_handle> zone;
  CgalDelaunay::Facet facet;
  t.find_conflicts(p, cell, CGAL::Oneset_iterator<CgalDelaunay::Facet>(facet), std::back_inserter(zone));
  undo.cells.clear();
  undo.info.clear();
  undo.across.clear();
  for (const auto & c : zone)
  {
    undo.cells.push_back(VerticesOf(c));
    undo.info.push_back(c->info());
    std::array<int, 4> across{ -1, -1, -1, -1 };
    for (int i = 0; i < 4; ++i)
    {
      const auto it = std::find(zone.begin(), zone.end(), c->neighbor(i));
      across[i] = it == zone.end() ? -1 : int(it - zone.begin());
    }
    undo.across.push_back(across);
  }
  undo.vertex = t.insert_in_hole(p, zone.begin(), zone.end(), facet.first, facet.second);
  return undo.vertex;
}

/** The three vertices of a cell's facet i, as a key: their addresses, sorted. */
std::array<const void *, 3> FacetKey(const CellVertices & c, int i)
{
  std::array<const void *, 3> key{ &*c[(i + 1) & 3], &*c[(i + 2) & 3], &*c[(i + 3) & 3] };
  std::sort(key.begin(), key.end());
  return key;
}

/** The link of a vertex: per facet of its star opposite it, the cell outside and the facet's index
 * there, by FacetKey. */
class Link
{
public:
  Link(const std::vector<CgalDelaunay::Cell_handle> & star, CgalDelaunay::Vertex_handle v)
  {
    for (const auto & s : star)
    {
      const int i = s->index(v);
      const CgalDelaunay::Cell_handle outside = s->neighbor(i);
      m_Facets.push_back({ FacetKey(VerticesOf(s), i), { outside, outside->index(s) } });
    }
    std::sort(m_Facets.begin(), m_Facets.end(), [](const auto & a, const auto & b) { return a.first < b.first; });
  }
  std::size_t Size() const { return m_Facets.size(); }
  /** The cell outside the facet with that key, and the facet's index there; a null cell if the link
   * has no such facet. */
  std::pair<CgalDelaunay::Cell_handle, int> Outside(const std::array<const void *, 3> & key) const
  {
    const auto it = std::lower_bound(
      m_Facets.begin(), m_Facets.end(), key, [](const auto & entry, const auto & k) { return entry.first < k; });
    return it != m_Facets.end() && it->first == key ? it->second : std::pair<CgalDelaunay::Cell_handle, int>{};
  }

private:
  std::vector<std::pair<std::array<const void *, 3>, std::pair<CgalDelaunay::Cell_handle, int>>> m_Facets;
};

/** Is each boundary facet of the kept zone a facet of the link, and are there as many? */
bool ZoneFillsTheLink(const InsertionUndo & undo, const Link & link)
{
  std::size_t boundary = 0;
  for (std::size_t k = 0; k < undo.cells.size(); ++k)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (undo.across[k][i] < 0)
      {
        ++boundary;
        if (link.Outside(FacetKey(undo.cells[k], i)).first == CgalDelaunay::Cell_handle())
        {
          return false;
        }
      }
    }
  }
  return boundary == link.Size();
}

/** Puts back the cells that the insertion of undo.vertex replaced, if its star is still the one
 * the insertion made (its link is the zone's boundary); false, with nothing changed, otherwise.
 * An insertion followed by a removal leaves the triangulation as it was (it is unique under
 * CGAL's symbolic perturbation); this gets there in the size of the star, where CGAL's removal
 * triangulates the hole again. */
bool PutTheZoneBack(CgalDelaunay & t, const InsertionUndo & undo)
{
  const CgalDelaunay::Vertex_handle v = undo.vertex;
  std::vector<CgalDelaunay::Cell_handle> star;
  t.incident_cells(v, std::back_inserter(star));
  const Link link(star, v);
  if (!ZoneFillsTheLink(undo, link))
  {
    return false;
  }
  auto & tds = t.tds();
  std::vector<CgalDelaunay::Cell_handle> made;
  for (std::size_t k = 0; k < undo.cells.size(); ++k)
  {
    const auto & c = undo.cells[k];
    made.push_back(tds.create_cell(c[0], c[1], c[2], c[3]));
    made.back()->info() = undo.info[k];
  }
  for (std::size_t k = 0; k < made.size(); ++k)
  {
    for (int i = 0; i < 4; ++i)
    {
      if (undo.across[k][i] >= 0)
      {
        made[k]->set_neighbor(i, made[std::size_t(undo.across[k][i])]);
        continue;
      }
      const auto [outside, j] = link.Outside(FacetKey(undo.cells[k], i));
      made[k]->set_neighbor(i, outside);
      outside->set_neighbor(j, made[k]);
    }
    for (int i = 0; i < 4; ++i)
    {
      made[k]->vertex(i)->set_cell(made[k]);
    }
  }
  tds.delete_cells(star.begin(), star.end());
  tds.delete_vertex(v);
  return true;
}
} // namespace

std::uint32_t DelaunayTriangulation::Insert(double x, double y, double z, std::uint32_t near)
{
  Impl & impl = *m_Impl;
  const std::size_t before = impl.triangulation.number_of_vertices();
  const auto id = static_cast<std::uint32_t>(impl.vertex.size());
  const DelaunayKernel::Point_3 p(x, y, z);
  CgalDelaunay::Vertex_handle v;
  if (impl.triangulation.dimension() == 3)
  {
    if (impl.undo.size() == UndoableInsertions)
    {
      impl.undo.pop_front();
    }
    impl.undo.emplace_back();
    v = InsertKeepingTheZone(impl.triangulation, p, impl.StartCell(near), impl.undo.back());
    if (v == CgalDelaunay::Vertex_handle())
    {
      impl.undo.pop_back();
    }
  }
  else
  {
    impl.undo.clear();
    v = impl.triangulation.insert(p, impl.StartCell(near));
  }
  if (v == CgalDelaunay::Vertex_handle() || impl.triangulation.number_of_vertices() == before)
  {
    throw std::invalid_argument("a Steiner point coincides with a surface vertex");
  }
  v->info() = id;
  impl.vertex.push_back(v);
  impl.MarkChangedAround(v);
  ++impl.generation;
  return id;
}

void DelaunayTriangulation::RemoveLast()
{
  Impl & impl = *m_Impl;
  const CgalDelaunay::Vertex_handle v = impl.vertex.back();
  impl.MarkChangedAround(v);
  ++impl.generation;
  const bool kept = !impl.undo.empty() && impl.undo.back().vertex == v;
  const bool undone = kept && PutTheZoneBack(impl.triangulation, impl.undo.back());
  if (kept)
  {
    impl.undo.pop_back();
  }
  if (!undone)
  {
    impl.undo.clear();
    impl.triangulation.remove(v);
  }
  impl.vertex.pop_back();
}

void DelaunayTriangulation::Remove(std::uint32_t id)
{
  Impl & impl = *m_Impl;
  if (id >= impl.vertex.size() || impl.vertex[id] == CgalDelaunay::Vertex_handle())
  {
    throw std::invalid_argument("no such vertex in the Delaunay triangulation");
  }
  impl.undo.clear();
  impl.MarkChangedAround(impl.vertex[id]);
  ++impl.generation;
  impl.triangulation.remove(impl.vertex[id]);
  impl.vertex[id] = CgalDelaunay::Vertex_handle();
}

void DelaunayTriangulation::Renumber(const std::vector<std::uint32_t> & newId)
{
  Impl & impl = *m_Impl;
  ++impl.generation;
  // In place: the ids only move down. The vertices that keep theirs are not touched (3 M of them
  // are scattered in memory).
  std::size_t present = 0;
  for (std::size_t old = 0; old < impl.vertex.size(); ++old)
  {
    if (impl.vertex[old] == CgalDelaunay::Vertex_handle())
    {
      continue;
    }
    if (newId[old] != present)
    {
      throw std::logic_error("Renumber: the ids of the vertices present must be 0, 1, ... in order");
    }
    if (present != old)
    {
      impl.vertex[old]->info() = std::uint32_t(present);
      impl.vertex[present] = impl.vertex[old];
    }
    ++present;
  }
  impl.vertex.resize(present);
  // The index holds the ids it was built with: it stays valid if those did not move.
  for (std::size_t old = 0; old < impl.changed.size() && impl.facetIndexValid; ++old)
  {
    impl.facetIndexValid = newId[old] == old;
  }
}
} // namespace dciso
