#ifndef dcisoDigitalTopology_h
#define dcisoDigitalTopology_h

#include "dcisoConnectednessPair.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace dciso
{
/** \brief The Euler characteristic of the digital object X (the inner voxels) under a
 * connectedness pair, computed from the voxels alone (docs/construction.md, "How this is checked").
 *
 * `inner` has size[0] * size[1] * size[2] entries (x fastest), non-zero for inner voxels; the
 * image is padded with one outer voxel all round.
 *  - 26: chi of the union of the closed unit cubes centred on the inner voxels;
 *  - 18: that plus the 2x2x2 blocks whose only inner voxels are two opposite corners;
 *  - (6,26): chi of the complex of inner voxels, their 6-adjacent pairs, planar 2x2 squares and
 *    2x2x2 cubes, all inner;
 *  - (6,18): that plus the 2x2x2 blocks whose only outer voxels are two opposite corners.
 * A closed surface bounding X then has chi(surface) = 2 chi(X). */
long long DigitalEulerCharacteristic(const std::vector<std::uint8_t> & inner,
                                     const std::array<std::size_t, 3> & size,
                                     ConnectednessPair pair);

} // namespace dciso

#endif
