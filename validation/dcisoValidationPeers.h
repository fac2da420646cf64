#ifndef dcisoValidationPeers_h
#define dcisoValidationPeers_h

// The surface peers of the validation suite, run on the same voxels as the toolkit: VTK's marching
// cubes and flying edges, and ITK's BinaryMask3DMeshSource. Each runs in index space on the volume
// padded with one voxel below the level all round (so that its surface closes), and its points are
// then mapped to physical space by the image's own index-to-physical map, as the toolkit's are.

#include "dcisoIndexToPhysical.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dciso::validation
{
enum class Peer
{
  MarchingCubes,         // vtkMarchingCubes
  FlyingEdges,           // vtkFlyingEdges3D
  BinaryMask3DMeshSource // itk::BinaryMask3DMeshSource, binary inputs only
};

std::string ToString(Peer peer);

/** A peer's surface: x, y, z per point (physical) and three point ids per triangle. Coincident
 * points (marching cubes puts one on each side of a voxel equal to the level) are merged and the
 * triangles that collapse are dropped, so that the points can be triangulated. */
struct PeerSurface
{
  std::vector<double> points;
  std::vector<std::uint32_t> triangles;
};

/** `values` has size[0] * size[1] * size[2] voxels, x fastest; inner voxels are >= level. */
PeerSurface ExtractPeerSurface(Peer peer,
                               const float * values,
                               const std::array<std::size_t, 3> & size,
                               double level,
                               const IndexToPhysical & geometry);

/** Merges coincident points and drops collapsed triangles (see PeerSurface). */
PeerSurface MergeCoincidentPoints(const std::vector<double> & points, const std::vector<std::uint32_t> & triangles);
} // namespace dciso::validation

#endif
