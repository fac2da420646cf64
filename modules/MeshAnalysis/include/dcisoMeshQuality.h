#ifndef dcisoMeshQuality_h
#define dcisoMeshQuality_h

#include <cstddef>
#include <cstdint>
#include <vector>

namespace dciso
{
/** The width of the bins of MeshQuality::smallestAngleHistogram: 12 bins cover a triangle's
 * smallest angle (at most 60 degrees), 15 a tetrahedron's smallest dihedral angle (at most 70.53). */
constexpr double AngleBinWidthDegrees = 5.0;

/** \brief The shape of a mesh's elements, as a finite-element user reads it before meshing on.
 *
 * For triangles the angles are the interior angles, for tetrahedra the dihedral angles (between
 * the two faces at an edge), in degrees, as VTK's vtkMeshQuality measures them (TriangleMinAngle,
 * TriangleMaxAngle, TetMinAngle). A Delaunay surface mesh made from voxels has short edges where
 * its vertices fall near a voxel corner, and the Steiner refinement can add far shorter ones; the
 * inner Delaunay tetrahedra of a surface include slivers (four nearly coplanar vertices). */
struct MeshQuality
{
  std::size_t elements{ 0 };
  /** Over the edges of all the elements, in the points' unit (mm). */
  double shortestEdge{ 0 }, longestEdge{ 0 };
  /** The smallest and the largest angle over all the elements. */
  double smallestAngle{ 0 }, largestAngle{ 0 };
  /** The elements counted by their own smallest angle, in bins of AngleBinWidthDegrees from 0. */
  std::vector<std::size_t> smallestAngleHistogram;
  /** Tetrahedra only: the largest ratio of circumradius to three times the inradius (1 for the
   * regular tetrahedron, VTK's TetRadiusRatio); 0 for triangles. */
  double largestRadiusRatio{ 0 };
};

/** `points` holds x, y, z per point, `triangles` three point ids per triangle. */
MeshQuality TriangleQuality(const std::vector<double> & points, const std::vector<std::uint32_t> & triangles);

/** The tetrahedra i < n with four point ids each from `tetrahedra[4 i]`, those with selected[i] !=
 * 0 only if `selected` is given (the inner cells of a triangulation, say). */
MeshQuality TetrahedronQuality(const double * points,
                               const std::uint32_t * tetrahedra,
                               std::size_t n,
                               const std::uint8_t * selected = nullptr);
} // namespace dciso

#endif
