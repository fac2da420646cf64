#ifndef dcisoSubdividedPatch_h
#define dcisoSubdividedPatch_h

#include <array>
#include <cstdint>
#include <functional>
#include <stdexcept>
#include <unordered_map>
#include <vector>

namespace dciso
{
/** \brief A patch of an oriented triangle surface, subdivided without changing its shape: the
 * conforming refinement's last resort (docs/design-conforming.md, step 7).
 *
 * Each triangle added with Add is a facet of the piecewise linear surface the patch keeps. A point
 * goes on an edge (SplitEdge: both triangles on it are split) or inside a triangle
 * (SplitTriangle). Within one added triangle, its pieces are then kept a 2D Delaunay
 * triangulation by flips (Lawson's); an edge between pieces of two added triangles is never
 * flipped. So the patch always covers the same surface, with the same boundary, and stays an
 * oriented manifold: a subdivision changes neither its topology nor (up to rounding of the new
 * points) its geometry. Positions come from a callback, in physical coordinates. */
class SubdividedPatch
{
public:
  using Triangle = std::array<std::uint32_t, 3>;
  using Point = std::array<double, 3>;
  using PositionFunction = std::function<Point(std::uint32_t)>;

  /** With `joinFlatNeighbours`, a triangle added beside one of the same owner in the same plane
   * (their normals within CoplanarSine) counts as one added triangle with it: the flips may then
   * cross the edge between them, which changes no point of the surface. */
  explicit SubdividedPatch(PositionFunction position, bool joinFlatNeighbours = false)
    : m_Position(std::move(position))
    , m_JoinFlatNeighbours(joinFlatNeighbours)
  {
  }

  /** Two triangles are in one plane when the sine between their normals is below this: far above
   * the rounding of points split in index coordinates and mapped to mm (about 1e-16), far below
   * any bend of the surface. */
  static constexpr double CoplanarSine = 1e-9;

  /** What Add throws for a triangle with a half-edge that the patch has already. */
  struct SharedHalfEdge : std::invalid_argument
  {
    SharedHalfEdge()
      : std::invalid_argument("a half-edge is twice in the patch")
    {
    }
  };

  /** Adds a triangle of the surface, with the tag of its owner (a loop). Throws SharedHalfEdge if
   * one of its half-edges is in the patch already (not a manifold); the patch is then as before. */
  void Add(const Triangle & t, std::uint32_t owner);

  std::size_t Size() const { return m_Triangles.size(); }
  const Triangle & operator[](std::size_t k) const { return m_Triangles[k]; }
  std::uint32_t Owner(std::size_t k) const { return m_Owner[k]; }

  /** The triangles with vertex v. */
  const std::vector<std::uint32_t> & Around(std::uint32_t v) const;

  /** The triangle with half-edge a -> b, or -1. */
  long Find(std::uint32_t a, std::uint32_t b) const;

  /** Puts point p on edge {a, b}: the triangles on both sides of it, which must be in the patch,
   * become two each. */
  void SplitEdge(std::uint32_t a, std::uint32_t b, std::uint32_t p);
  /** Puts point p inside triangle k, which becomes three. */
  void SplitTriangle(std::size_t k, std::uint32_t p);

  /** The triangles made or changed since the last call. */
  std::vector<std::size_t> TakeChanged();

  /** The centre of the circle through the triangle's vertices, in its plane, and its radius. */
  static Point Circumcentre(const Point & a, const Point & b, const Point & c, double & radius);
  /** The circumcentre, and does it lie inside the triangle (off its edges by a margin)? */
  static bool InnerCircumcentre(const Point & a, const Point & b, const Point & c, Point & centre);

private:
  static std::uint64_t Key(std::uint32_t a, std::uint32_t b) { return (std::uint64_t(a) << 32) | b; }
  void Set(std::size_t k, const Triangle & t);
  void Unset(std::size_t k);
  std::size_t Append(const Triangle & t, std::uint32_t owner, std::uint32_t facet);
  /** Flips edge x -> y of the triangle (x, y, p) if the vertex across it is inside its circle
   * and both lie in one added triangle; then the edges the flip exposes, in turn. */
  void Legalize(std::uint32_t x, std::uint32_t y, std::uint32_t p);

  /** The added triangle that stands for added triangle f's group (union-find). */
  std::uint32_t Group(std::uint32_t f);
  /** Are triangles a and b in one plane, facing the same way? */
  bool Coplanar(const Triangle & a, const Triangle & b) const;

  PositionFunction m_Position;
  bool m_JoinFlatNeighbours{ false };
  std::vector<std::uint32_t> m_Parent;
  std::vector<Triangle> m_Triangles;
  std::vector<std::uint32_t> m_Owner;
  /** Which added triangle each triangle is a piece of. */
  std::vector<std::uint32_t> m_Facet;
  std::unordered_map<std::uint64_t, std::uint32_t> m_HalfEdges;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> m_Around;
  std::vector<std::size_t> m_Changed;
};
} // namespace dciso

#endif
