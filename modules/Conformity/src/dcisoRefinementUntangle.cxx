// The untangling: where a loop's triangles cross another loop of its cube, that loop is given a
// triangulation of its boundary that crosses none, so that the subdivision, which keeps a patch's
// shape, can make both of facets.
#include "dcisoRefinement.h"

#include "dcisoCrossingTriangles.h"
#include "dcisoVector3.h"

#include <cmath>

namespace dciso
{
namespace
{
/** Answers the facet-surface search with the triangles over the problem's vertices that cross none
 * of `obstacles` and are not degenerate: the embedded surfaces, not the Delaunay facets. */
class NonCrossingTriangles : public FacetQuery
{
public:
  NonCrossingTriangles(const double * points, std::vector<std::uint32_t> vertices, std::vector<Triangle> obstacles)
    : m_Points(points)
    , m_Vertices(std::move(vertices))
    , m_Obstacles(std::move(obstacles))
  {
  }

  bool IsFacet(std::uint32_t a, std::uint32_t b, std::uint32_t c) const override
  {
    const Triangle t{ a, b, c };
    if (Degenerate(t))
    {
      return false;
    }
    return std::none_of(
      m_Obstacles.begin(), m_Obstacles.end(), [&](const Triangle & o) { return TrianglesCross(m_Points, t, o); });
  }

  void FacetsOnEdge(std::uint32_t a, std::uint32_t b, std::vector<std::uint32_t> & out) const override
  {
    out.clear();
    for (const std::uint32_t w : m_Vertices)
    {
      if (w != a && w != b && IsFacet(a, b, w))
      {
        out.push_back(w);
      }
    }
  }

private:
  /** Flat: some corner's sine under RefinementLimits::UntangleMinimumSine. A split point and the
   * ends of the edge it split are collinear but for rounding, and such a triangle cannot be
   * subdivided (its edge's midpoint is its third vertex). */
  bool Degenerate(const Triangle & t) const
  {
    const Vector3 p = At(t[0]), q = At(t[1]), r = At(t[2]);
    const double twiceArea =
      std::sqrt(Dot(Cross(Subtract(q, p), Subtract(r, p)), Cross(Subtract(q, p), Subtract(r, p))));
    const double a = Length(Subtract(q, r)), b = Length(Subtract(r, p)), c = Length(Subtract(p, q));
    // The sine at each corner is twice the area over the product of its two sides.
    const double longest = std::max({ a * b, b * c, c * a });
    return !(twiceArea > RefinementLimits::UntangleMinimumSine * longest);
  }

  Vector3 At(std::uint32_t v) const { return { m_Points[3 * v], m_Points[3 * v + 1], m_Points[3 * v + 2] }; }
  static double Length(const Vector3 & d) { return std::sqrt(Dot(d, d)); }

  const double * m_Points;
  std::vector<std::uint32_t> m_Vertices;
  std::vector<Triangle> m_Obstacles;
};
} // namespace

/** Loop j's triangles, made again over its boundary alone so that none crosses `obstacles`: its
 * Steiner points off the boundary (inside the cube) are then taken out of the triangulation. The
 * old state goes to `undo`. False, with nothing changed, if another loop uses one of those points
 * or the search finds no such triangulation. */
bool Refinement::TriangulateAvoiding(std::uint32_t j, const std::vector<Triangle> & obstacles, UntangledLoop & undo)
{
  FacetSurfaceProblem problem;
  std::vector<std::uint32_t> inner, next;
  if (!PatchProblem({ j }, problem, inner, next))
  {
    return false;
  }
  bool own = true;
  for (const std::uint32_t v : inner)
  {
    ForLoopsOfVertex(v, [&](std::uint32_t k) { own = own && Absorber(k) == j; });
  }
  if (!own)
  {
    return false; // another loop uses one of them
  }
  RemoveVertices(problem, inner);
  std::vector<Triangle> found;
  if (!FindFacetSurface(problem,
                        NonCrossingTriangles(m_Points.data(), problem.vertices, obstacles),
                        found,
                        RefinementLimits::UntangleNodeLimit))
  {
    return false;
  }
  undo.loop = j;
  undo.settled = settled[j] != 0;
  undo.before = Loop(j).triangles;
  undo.removed = inner;
  undo.interior = Loop(j).interior;
  for (const std::uint32_t v : inner)
  {
    m_Delaunay.Remove(v);
  }
  Loop(j).interior.clear();
  Loop(j).triangles = found;
  settled[j] = 0;
  return true;
}

Refinement::Untangling Refinement::Untangle(std::size_t i, std::vector<UntangledLoop> & undo)
{
  const std::uint32_t self = std::uint32_t(i);
  if (Absorber(self) != self || !CrossesOtherLoopsOfItsCube(i, Loop(i).triangles))
  {
    return Untangling::NotNeeded;
  }
  std::vector<std::uint32_t> others = OtherLoopsOfItsCube(i);
  const auto trianglesOf = [&](const std::vector<std::uint32_t> & loops, std::uint32_t except)
  {
    std::vector<Triangle> all;
    for (const std::uint32_t j : loops)
    {
      if (j != except)
      {
        ForTriangles(j, [&](const Triangle & t) { all.push_back(t); });
      }
    }
    return all;
  };
  // Each other loop that i crosses, made again without the Steiner points its repair put inside
  // the cube, around i and the rest.
  others.push_back(self);
  for (const std::uint32_t j : others)
  {
    if (j == self || !CrossesOtherLoopsOfItsCube(j, Loop(j).triangles))
    {
      continue;
    }
    undo.emplace_back();
    if (!TriangulateAvoiding(j, trianglesOf(others, j), undo.back()))
    {
      undo.pop_back();
    }
  }
  return undo.empty() ? Untangling::Impossible : Untangling::Untangled;
}

void Refinement::Tangle(std::vector<UntangledLoop> & undo)
{
  for (auto it = undo.rbegin(); it != undo.rend(); ++it)
  {
    Loop(it->loop).triangles = it->before;
    Loop(it->loop).interior = it->interior;
    if (!it->removed.empty())
    {
      PutBack({ it->loop }, it->removed, Loop(it->loop).cycles[0][0]);
    }
    settled[it->loop] = it->settled;
  }
  undo.clear();
}

bool Refinement::SubdivideUntangled(std::size_t i, std::size_t maximumPoints, SubdivisionRule rule, bool fewest)
{
  std::vector<UntangledLoop> undo;
  if (Untangle(i, undo) == Untangling::Impossible)
  {
    return false;
  }
  for (const UntangledLoop & u : undo)
  {
    subdivideAlso.push_back(u.loop);
  }
  const bool ok = fewest ? SubdivideWithFewestPoints(i, maximumPoints, rule) : Subdivide(i, maximumPoints, rule);
  subdivideAlso.clear();
  if (!ok)
  {
    Tangle(undo);
    return false;
  }
  for (const UntangledLoop & u : undo)
  {
    m_Removed.insert(m_Removed.end(), u.removed.begin(), u.removed.end());
  }
  untangledLoops += undo.size();
  return true;
}
} // namespace dciso
