#include "dcisoDigitalTopology.h"

#include <gtest/gtest.h>

using dciso::ConnectednessPair;

namespace
{
long long Chi(const std::vector<std::uint8_t> & v, std::array<std::size_t, 3> s, ConnectednessPair p)
{
  return dciso::DigitalEulerCharacteristic(v, s, p);
}
} // namespace

TEST(DigitalTopology, SingleVoxelAndBlockAreBalls)
{
  for (auto pair : dciso::AllConnectednessPairs)
  {
    EXPECT_EQ(Chi({ 1 }, { 1, 1, 1 }, pair), 1);
    EXPECT_EQ(Chi(std::vector<std::uint8_t>(27, 1), { 3, 3, 3 }, pair), 1);
    EXPECT_EQ(Chi(std::vector<std::uint8_t>(8, 0), { 2, 2, 2 }, pair), 0);
  }
}

TEST(DigitalTopology, DiagonalPairsFollowTheAdjacency)
{
  // Two voxels touching by a vertex: one component for 26, two for 18 and 6.
  std::vector<std::uint8_t> v(8, 0);
  v[0] = v[7] = 1;
  EXPECT_EQ(Chi(v, { 2, 2, 2 }, ConnectednessPair::Pair26_6), 1);
  EXPECT_EQ(Chi(v, { 2, 2, 2 }, ConnectednessPair::Pair18_6), 2);
  EXPECT_EQ(Chi(v, { 2, 2, 2 }, ConnectednessPair::Pair6_26), 2);
  EXPECT_EQ(Chi(v, { 2, 2, 2 }, ConnectednessPair::Pair6_18), 2);
  // Two voxels touching by an edge: one component for 18 and 26, two for 6.
  std::vector<std::uint8_t> e(4, 0);
  e[0] = e[3] = 1;
  EXPECT_EQ(Chi(e, { 2, 2, 1 }, ConnectednessPair::Pair26_6), 1);
  EXPECT_EQ(Chi(e, { 2, 2, 1 }, ConnectednessPair::Pair18_6), 1);
  EXPECT_EQ(Chi(e, { 2, 2, 1 }, ConnectednessPair::Pair6_18), 2);
}

TEST(DigitalTopology, RingHasEulerZeroAndHollowCubeTwo)
{
  // A 3x3x1 ring (hole in the middle): a solid torus for every pair.
  std::vector<std::uint8_t> ring(9, 1);
  ring[4] = 0;
  for (auto pair : dciso::AllConnectednessPairs)
  {
    EXPECT_EQ(Chi(ring, { 3, 3, 1 }, pair), 0) << dciso::ToString(pair);
  }
  // A 3x3x3 hollow cube encloses a cavity: chi = 2 (sphere shell) for every pair.
  std::vector<std::uint8_t> shell(27, 1);
  shell[13] = 0;
  for (auto pair : dciso::AllConnectednessPairs)
  {
    EXPECT_EQ(Chi(shell, { 3, 3, 3 }, pair), 2) << dciso::ToString(pair);
  }
}
