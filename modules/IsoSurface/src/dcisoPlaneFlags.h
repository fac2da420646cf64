#ifndef dcisoPlaneFlags_h
#define dcisoPlaneFlags_h

// Private to the extractor: the per-plane data of its slab sweep.
#include "dcisoLargeArrayAllocator.h"

#include <array>
#include <cstdint>
#include <cstring>
#include <vector>

namespace dciso
{
/** 8 flags at once (unaligned load). */
inline std::uint64_t Word(const std::uint8_t * p)
{
  std::uint64_t w;
  std::memcpy(&w, p, sizeof w);
  return w;
}

constexpr std::uint64_t AllOnes = 0x0101010101010101ull;

/** True when the 8 flags of w are all 0 or all 1. */
inline bool UniformWord(std::uint64_t w)
{
  return w == 0 || w == AllOnes;
}

/** Inner flags of one padded plane z (x and y padded by one outer voxel), and a state per row:
 * 0 all outer, 1 all inner (over the image voxels), 2 mixed. */
struct PlaneFlags
{
  std::vector<std::uint8_t> flags;
  std::vector<std::uint8_t> rowState;
};

enum RowState : std::uint8_t
{
  AllOuter = 0,
  AllInner = 1,
  Mixed = 2
};

/** C-vertex ids of one plane: x- and y-edges in the plane, and z-edges to the next plane. */
struct PlaneVertexIds
{
  // Only the entries of edges with a C-vertex are written and read: no need to initialise.
  std::array<LargeArray<std::uint32_t>, 3> ids;
};

/** Per-slab counts: in-plane C-vertices of plane p, z-edge C-vertices from p to p + 1, triangles,
 * surface cubes. */
struct SlabCounts
{
  std::uint64_t inPlane{ 0 }, zEdges{ 0 }, triangles{ 0 }, cubes{ 0 };
};

} // namespace dciso

#endif
