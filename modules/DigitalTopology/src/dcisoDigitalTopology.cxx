#include "dcisoDigitalTopology.h"

#include <stdexcept>

namespace dciso
{
namespace
{
/** The padded image: P(x, y, z) for x in [-1, nx] etc., outer outside. */
class PaddedImage
{
public:
  PaddedImage(const std::vector<std::uint8_t> & inner, const std::array<std::size_t, 3> & size)
    : m_Inner(inner)
    , m_N{ static_cast<long>(size[0]), static_cast<long>(size[1]), static_cast<long>(size[2]) }
  {
    if (inner.size() != size[0] * size[1] * size[2])
    {
      throw std::invalid_argument("inner flags do not match the image size");
    }
  }
  bool operator()(long x, long y, long z) const
  {
    if (x < 0 || y < 0 || z < 0 || x >= m_N[0] || y >= m_N[1] || z >= m_N[2])
    {
      return false;
    }
    return m_Inner[x + m_N[0] * (y + m_N[1] * z)] != 0;
  }
  long N(int axis) const { return m_N[axis]; }

private:
  const std::vector<std::uint8_t> & m_Inner;
  std::array<long, 3> m_N;
};

/** Calls f(mask) for every 2x2x2 block of the padded image; bit i of mask is corner
 * (i&1, (i>>1)&1, (i>>2)&1) of the block. */
template<typename F>
void ForEachBlock(const PaddedImage & image, F && f)
{
  for (long z = -1; z < image.N(2); ++z)
  {
    for (long y = -1; y < image.N(1); ++y)
    {
      for (long x = -1; x < image.N(0); ++x)
      {
        unsigned mask = 0;
        for (int i = 0; i < 8; ++i)
        {
          mask |= unsigned(image(x + (i & 1), y + ((i >> 1) & 1), z + ((i >> 2) & 1))) << i;
        }
        f(mask);
      }
    }
  }
}

bool IsOppositePair(unsigned mask)
{
  return mask == 0x81u || mask == 0x42u || mask == 0x24u || mask == 0x18u;
}

/** chi of the union of closed unit cubes centred on the inner voxels. A lattice k-cell of the
 * dual grid belongs to the union iff one of the 2^(3-k) voxels sharing it is inner. */
long long EulerOfCubeUnion(const PaddedImage & image)
{
  long long vertices = 0, edges = 0, faces = 0, cubes = 0;
  // Vertices: one per 2x2x2 block with an inner voxel.
  ForEachBlock(image, [&](unsigned mask) { vertices += mask != 0; });
  for (long z = -1; z <= image.N(2); ++z)
  {
    for (long y = -1; y <= image.N(1); ++y)
    {
      for (long x = -1; x <= image.N(0); ++x)
      {
        const bool v = image(x, y, z);
        cubes += v;
        // Faces shared by (x,y,z) and its +axis neighbour.
        faces += v || image(x + 1, y, z);
        faces += v || image(x, y + 1, z);
        faces += v || image(x, y, z + 1);
        // Edges along each axis: shared by the 2x2 voxels of the plane orthogonal to it.
        edges += v || image(x, y + 1, z) || image(x, y, z + 1) || image(x, y + 1, z + 1);
        edges += v || image(x + 1, y, z) || image(x, y, z + 1) || image(x + 1, y, z + 1);
        edges += v || image(x + 1, y, z) || image(x, y + 1, z) || image(x + 1, y + 1, z);
      }
    }
  }
  return vertices - edges + faces - cubes;
}

/** chi of the complex of inner voxels, 6-adjacent pairs, planar 2x2 squares and 2x2x2 cubes. */
long long EulerOfVoxelComplex(const PaddedImage & image)
{
  long long vertices = 0, edges = 0, squares = 0, cubes = 0;
  for (long z = -1; z <= image.N(2); ++z)
  {
    for (long y = -1; y <= image.N(1); ++y)
    {
      for (long x = -1; x <= image.N(0); ++x)
      {
        if (!image(x, y, z))
        {
          continue;
        }
        ++vertices;
        edges += image(x + 1, y, z) + image(x, y + 1, z) + image(x, y, z + 1);
        squares += image(x + 1, y, z) && image(x, y + 1, z) && image(x + 1, y + 1, z);
        squares += image(x + 1, y, z) && image(x, y, z + 1) && image(x + 1, y, z + 1);
        squares += image(x, y + 1, z) && image(x, y, z + 1) && image(x, y + 1, z + 1);
      }
    }
  }
  ForEachBlock(image, [&](unsigned mask) { cubes += mask == 0xFFu; });
  return vertices - edges + squares - cubes;
}
} // namespace

long long DigitalEulerCharacteristic(const std::vector<std::uint8_t> & inner,
                                     const std::array<std::size_t, 3> & size,
                                     ConnectednessPair pair)
{
  const PaddedImage image(inner, size);
  long long opposite = 0;
  switch (pair)
  {
    case ConnectednessPair::Pair26_6:
      return EulerOfCubeUnion(image);
    case ConnectednessPair::Pair18_6:
      ForEachBlock(image, [&](unsigned mask) { opposite += IsOppositePair(mask); });
      return EulerOfCubeUnion(image) + opposite;
    case ConnectednessPair::Pair6_26:
      return EulerOfVoxelComplex(image);
    case ConnectednessPair::Pair6_18:
      ForEachBlock(image, [&](unsigned mask) { opposite += IsOppositePair(~mask & 0xFFu); });
      return EulerOfVoxelComplex(image) + opposite;
  }
  throw std::invalid_argument("invalid connectedness pair");
}

} // namespace dciso
