// Every inner voxel centre inside the surface and every outer one outside, for both modes, by the
// generalised winding number: independent of how the surface was built.
#include "dcisoPhantomCorpus.h"

TEST(ConformingMode, EveryInnerVoxelCentreIsInsideAndEveryOuterOneOutside)
{
  // A disk of Delaunay facets spans the same loop as the hull disk but may pass on another side of
  // a voxel centre: check both modes with the winding number (independent of how they were built).
  for (const auto & entry : Corpus())
  {
    const auto size = entry.image->GetLargestPossibleRegion().GetSize();
    auto innerAt = [&](long x, long y, long z)
    {
      if (x < 0 || y < 0 || z < 0 || x >= long(size[0]) || y >= long(size[1]) || z >= long(size[2]))
      {
        return false;
      }
      return entry.image->GetBufferPointer()[x + size[0] * (y + size[1] * z)] >= entry.level;
    };
    const auto spacing = entry.image->GetSpacing();
    std::vector<double> centres;
    std::vector<std::uint8_t> inner;
    for (unsigned z = 0; z < size[2]; ++z)
      for (unsigned y = 0; y < size[1]; ++y)
        for (unsigned x = 0; x < size[0]; ++x)
        {
          // Every voxel with a neighbour of the other kind (where a disk could pass on the wrong
          // side), and every 7th of the others.
          const bool here = innerAt(x, y, z);
          bool boundary = false;
          for (int d = 0; d < 27 && !boundary; ++d)
          {
            boundary = innerAt(long(x) + d % 3 - 1, long(y) + (d / 3) % 3 - 1, long(z) + d / 9 - 1) != here;
          }
          if (!boundary && (x + y + z) % 7 != 0)
          {
            continue;
          }
          centres.insert(centres.end(), { x * spacing[0], y * spacing[1], z * spacing[2] });
          inner.push_back(here);
        }
    for (const auto pair : dciso::AllConnectednessPairs)
    {
      for (const auto mode : { TriangulationMode::Hull, TriangulationMode::Conforming })
      {
        const Surface s = Extract(entry, pair, mode);
        const auto w = dciso::WindingNumbers(s.arrays.points, s.arrays.triangles, centres);
        std::size_t wrong = 0;
        for (std::size_t i = 0; i < w.size(); ++i)
        {
          wrong += (w[i] > 0.5) != bool(inner[i]);
        }
        EXPECT_EQ(wrong, 0u) << entry.name << " pair " << dciso::ToString(pair) << " "
                             << (mode == TriangulationMode::Hull ? "hull" : "conforming");
      }
    }
  }
}
