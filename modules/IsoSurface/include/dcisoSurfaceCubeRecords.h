#ifndef dcisoSurfaceCubeRecords_h
#define dcisoSurfaceCubeRecords_h

#include "dcisoLargeArrayAllocator.h"

#include <array>
#include <cstdint>

namespace dciso
{
/** One surface cube as the extractor wrote it: where its triangles start, its configuration and
 * the vertex ids of its C-vertices by cube edge. */
struct SurfaceCubeRecord
{
  std::uint64_t firstTriangle;
  std::array<std::uint32_t, 12> ids;
  std::uint8_t configuration;
  /** Are all its triangles Delaunay facets (set once the cube is re-triangulated)? */
  bool allFacets;
};

/** Written in place by the extractor's slabs, every record whole: not zero-filled first. */
using SurfaceCubeRecords = LargeArray<SurfaceCubeRecord>;
} // namespace dciso

#endif
