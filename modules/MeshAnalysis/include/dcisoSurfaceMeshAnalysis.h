#ifndef dcisoSurfaceMeshAnalysis_h
#define dcisoSurfaceMeshAnalysis_h

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dciso
{
/** What a triangle surface is, measured independently of how it was built. */
struct SurfaceMeshReport
{
  std::size_t numberOfPoints{ 0 };
  std::size_t numberOfReferencedPoints{ 0 };
  std::size_t numberOfTriangles{ 0 };
  std::size_t numberOfEdges{ 0 };
  /** V - E + F over the referenced points. */
  long long eulerCharacteristic{ 0 };
  std::size_t boundaryEdges{ 0 };       // edges with one triangle
  std::size_t nonManifoldEdges{ 0 };    // edges with three or more triangles
  std::size_t misorientedEdges{ 0 };    // edges whose two triangles traverse them the same way
  std::size_t nonManifoldVertices{ 0 }; // vertices whose triangles do not form one fan cycle
  std::size_t degenerateTriangles{ 0 }; // repeated vertex or zero area
  std::size_t duplicatePoints{ 0 };     // points equal to an earlier point
  std::size_t connectedComponents{ 0 };
  double area{ 0.0 };
  /** Signed enclosed volume (divergence theorem): positive when the triangles point outward. */
  double volume{ 0.0 };

  bool IsClosedOrientedManifold() const
  {
    return boundaryEdges == 0 && nonManifoldEdges == 0 && misorientedEdges == 0 && nonManifoldVertices == 0;
  }
  /** One line naming every defect found, or "closed oriented 2-manifold". */
  std::string Summary() const;
};

/** `points` holds x, y, z per point; `triangles` three point ids per triangle. */
SurfaceMeshReport AnalyzeSurfaceMesh(const std::vector<double> & points, const std::vector<std::uint32_t> & triangles);

/** Generalised winding number of a closed oriented triangle surface at `query` (x, y, z): the sum
 * of the solid angles of its triangles over 4 pi. About 1 inside, 0 outside. */
double WindingNumber(const std::vector<double> & points,
                     const std::vector<std::uint32_t> & triangles,
                     const double * query);

/** Winding numbers at many query points (x, y, z each); multithreaded with std::thread. */
std::vector<double> WindingNumbers(const std::vector<double> & points,
                                   const std::vector<std::uint32_t> & triangles,
                                   const std::vector<double> & queries);

} // namespace dciso

#endif
