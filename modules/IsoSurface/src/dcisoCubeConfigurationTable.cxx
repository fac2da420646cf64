#include "dcisoCubeConfigurationTable.h"

#include "dcisoVector3.h"

#include <bitset>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace dciso
{
namespace
{
std::array<CubeEdge, 12> MakeCubeEdges()
{
  std::array<CubeEdge, 12> edges{};
  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = axis == 0 ? 1 : 0;
    const int v = axis == 2 ? 1 : 2;
    for (int bits = 0; bits < 4; ++bits)
    {
      const int c0 = ((bits & 1) << u) | (((bits >> 1) & 1) << v);
      edges[4 * axis + bits] = { static_cast<std::uint8_t>(axis),
                                 static_cast<std::uint8_t>(c0),
                                 static_cast<std::uint8_t>(c0 | (1 << axis)) };
    }
  }
  return edges;
}

int EdgeBetweenCorners(int a, int b)
{
  const auto & edges = CubeEdges();
  for (int e = 0; e < 12; ++e)
  {
    if ((edges[e].corner0 == a && edges[e].corner1 == b) || (edges[e].corner0 == b && edges[e].corner1 == a))
    {
      return e;
    }
  }
  throw std::logic_error("corners are not adjacent");
}

using Vec = std::array<double, 3>;

Vec CornerPoint(int c)
{
  return { double(c & 1), double((c >> 1) & 1), double((c >> 2) & 1) };
}

Vec EdgeMidpoint(int e)
{
  const auto & edge = CubeEdges()[e];
  Vec p = CornerPoint(edge.corner0);
  p[edge.axis] = 0.5;
  return p;
}

bool IsInner(unsigned configuration, int corner)
{
  return (configuration >> corner) & 1u;
}

CubeConfiguration GenerateConfiguration(unsigned configuration, ConnectednessPair pair)
{
  // successor[e] = the C-vertex that follows e along its loop, -1 where e carries no C-vertex.
  std::array<int, 12> successor;
  successor.fill(-1);

  for (int axis = 0; axis < 3; ++axis)
  {
    const int u = axis == 0 ? 1 : 0;
    const int v = axis == 2 ? 1 : 2;
    for (int side = 0; side < 2; ++side)
    {
      Vec normal{ 0, 0, 0 };
      normal[axis] = side ? 1.0 : -1.0; // outward normal of the face
      std::array<int, 4> corner;
      const int cyclic[4][2] = { { 0, 0 }, { 1, 0 }, { 1, 1 }, { 0, 1 } };
      for (int i = 0; i < 4; ++i)
      {
        corner[i] = (side << axis) | (cyclic[i][0] << u) | (cyclic[i][1] << v);
      }
      // Face edge i joins corner[i] and corner[i+1].
      std::vector<int> cut; // face edges carrying a C-vertex
      for (int i = 0; i < 4; ++i)
      {
        if (IsInner(configuration, corner[i]) != IsInner(configuration, corner[(i + 1) % 4]))
        {
          cut.push_back(i);
        }
      }
      // C-edges as pairs of face edges, each with the corner it cuts off (or -1).
      struct FaceCEdge
      {
        int first, second, cutCorner;
      };
      std::vector<FaceCEdge> cEdges;
      if (cut.size() == 2)
      {
        const int a = cut[0], b = cut[1];
        int shared = -1;
        if ((a + 1) % 4 == b)
        {
          shared = corner[b];
        }
        else if ((b + 1) % 4 == a)
        {
          shared = corner[a];
        }
        cEdges.push_back({ a, b, shared });
      }
      else if (cut.size() == 4)
      {
        // Inner voxels on one diagonal: cut off the outer corners (kappa 18/26) or the inner ones.
        const bool cutInner = !InnerIsFat(pair);
        for (int i = 0; i < 4; ++i)
        {
          if (IsInner(configuration, corner[i]) == cutInner)
          {
            cEdges.push_back({ (i + 3) % 4, i, corner[i] });
          }
        }
      }
      for (const FaceCEdge & ce : cEdges)
      {
        int e1 = EdgeBetweenCorners(corner[ce.first], corner[(ce.first + 1) % 4]);
        int e2 = EdgeBetweenCorners(corner[ce.second], corner[(ce.second + 1) % 4]);
        const int reference = ce.cutCorner >= 0 ? ce.cutCorner : corner[0];
        const Vec m1 = EdgeMidpoint(e1);
        const Vec m2 = EdgeMidpoint(e2);
        // Seen from outside, left of the direction m1 -> m2 is normal x (m2 - m1).
        const bool referenceOnLeft = Dot(Cross(normal, Subtract(m2, m1)), Subtract(CornerPoint(reference), m1)) > 0;
        // Outer side on the left.
        if (referenceOnLeft == IsInner(configuration, reference))
        {
          std::swap(e1, e2);
        }
        if (successor[e1] != -1)
        {
          throw std::logic_error("C-vertex with two outgoing C-edges");
        }
        successor[e1] = e2;
      }
    }
  }

  CubeConfiguration result;
  std::array<bool, 12> visited{};
  for (int start = 0; start < 12; ++start)
  {
    if (successor[start] < 0 || visited[start])
    {
      continue;
    }
    if (result.numberOfLoops == MaximumLoopsPerCube)
    {
      throw std::logic_error("more C-loops than expected in one cube");
    }
    CLoop & loop = result.loops[result.numberOfLoops++];
    for (int e = start; !visited[e]; e = successor[e])
    {
      visited[e] = true;
      loop.edges[loop.size++] = static_cast<std::uint8_t>(e);
    }
    result.numberOfTriangles += loop.size - 2;
    result.largestLoop = std::max(result.largestLoop, loop.size);
  }

  // Figure 1(d): two opposite corners of the 26-connected side, and nothing else on that side.
  const unsigned tubeSide = InnerAdjacency(pair) == 26   ? configuration
                            : OuterAdjacency(pair) == 26 ? (~configuration & 0xFFu)
                                                         : 0u;
  if (std::bitset<8>(tubeSide).count() == 2)
  {
    for (int c = 0; c < 4; ++c)
    {
      if (tubeSide == ((1u << c) | (1u << (7 - c))))
      {
        result.tube = true;
        result.numberOfTriangles = 6;
      }
    }
  }
  return result;
}
} // namespace

bool CubeEdgesShareAFace(int e1, int e2)
{
  const CubeEdge & a = CubeEdges()[e1];
  const CubeEdge & b = CubeEdges()[e2];
  if (a.axis == b.axis)
  {
    return std::bitset<3>(unsigned(a.corner0 ^ b.corner0)).count() == 1;
  }
  const int normal = 3 - a.axis - b.axis; // the axis orthogonal to both
  return ((a.corner0 >> normal) & 1) == ((b.corner0 >> normal) & 1);
}

const std::array<CubeEdge, 12> & CubeEdges()
{
  static const std::array<CubeEdge, 12> edges = MakeCubeEdges();
  return edges;
}

CubeConfigurationTable CubeConfigurationTable::Generate(ConnectednessPair pair)
{
  CubeConfigurationTable table;
  table.m_Pair = pair;
  for (unsigned c = 0; c < 256; ++c)
  {
    table.m_Configurations[c] = GenerateConfiguration(c, pair);
  }
  return table;
}

const CubeConfigurationTable & CubeConfigurationTable::Get(ConnectednessPair pair)
{
  static const std::array<CubeConfigurationTable, 4> tables = { Generate(AllConnectednessPairs[0]),
                                                                Generate(AllConnectednessPairs[1]),
                                                                Generate(AllConnectednessPairs[2]),
                                                                Generate(AllConnectednessPairs[3]) };
  for (std::size_t i = 0; i < 4; ++i)
  {
    if (AllConnectednessPairs[i] == pair)
    {
      return tables[i];
    }
  }
  throw std::invalid_argument("invalid connectedness pair");
}

std::string CubeConfigurationTable::Describe() const
{
  std::ostringstream out;
  out << "# C-loops per configuration, connectedness pair (" << ToString(m_Pair) << ")\n";
  out << "# configuration (inner corners) : loops as cube edge ids; 'tube' joins loops 0 and 1\n";
  for (unsigned c = 0; c < 256; ++c)
  {
    const CubeConfiguration & conf = m_Configurations[c];
    out << std::bitset<8>(c) << " :";
    for (int l = 0; l < conf.numberOfLoops; ++l)
    {
      out << " (";
      for (int i = 0; i < conf.loops[l].size; ++i)
      {
        out << (i ? " " : "") << int(conf.loops[l].edges[i]);
      }
      out << ")";
    }
    if (conf.tube)
    {
      out << " tube";
    }
    out << " triangles=" << int(conf.numberOfTriangles) << "\n";
  }
  return out.str();
}

} // namespace dciso
