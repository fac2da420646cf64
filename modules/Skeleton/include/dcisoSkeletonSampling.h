#ifndef dcisoSkeletonSampling_h
#define dcisoSkeletonSampling_h

#include "dcisoVoronoiSkeleton.h"

#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace dciso
{
/** Points on the skeleton, no farther than `spacing` from any point of it: its vertices, points
 * along its edges, and a barycentric grid on each polygon (fanned from its first vertex). For
 * distances to the skeleton as a set, not only to its vertices. A side longer than 256 spacings
 * gets 256 steps only (the far polygons of sliver cells). */
std::vector<std::array<double, 3>> SampleSkeleton(const VoronoiSkeleton & skeleton, double spacing);

/** \brief Distances to a point set, through a uniform grid of buckets of size `cell`. */
class PointSetDistance
{
public:
  PointSetDistance(const std::vector<std::array<double, 3>> & points, double cell);
  /** The distance from p to the nearest point of the set (infinity for an empty set). */
  double Distance(const std::array<double, 3> & p) const;

private:
  std::int64_t Key(std::int64_t i, std::int64_t j, std::int64_t k) const;
  const std::vector<std::array<double, 3>> & m_Points;
  double m_Cell;
  std::array<std::int64_t, 3> m_Low{}, m_High{};
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> m_Buckets;
};
} // namespace dciso

#endif
