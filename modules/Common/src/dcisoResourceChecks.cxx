#include "dcisoResourceChecks.h"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <unistd.h>

namespace dciso
{
std::uint64_t AvailableMemoryBytes()
{
  std::ifstream meminfo("/proc/meminfo");
  std::string key;
  std::uint64_t kib = 0;
  std::string unit;
  while (meminfo >> key >> kib >> unit)
  {
    if (key == "MemAvailable:")
    {
      return kib * 1024;
    }
  }
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGE_SIZE);
  if (pages > 0 && pageSize > 0)
  {
    return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(pageSize);
  }
  return std::numeric_limits<std::uint64_t>::max();
}

std::uint64_t CheckedByteCount(const std::array<std::uint64_t, 3> & size,
                               std::uint64_t bytesPerElement,
                               const std::string & what)
{
  std::uint64_t total = bytesPerElement;
  for (const std::uint64_t n : size)
  {
    if (n != 0 && total > std::numeric_limits<std::uint64_t>::max() / n)
    {
      throw std::length_error(what + " is too large: its size in bytes does not fit in 64 bits");
    }
    total *= n;
  }
  return total;
}

void CheckAllocationFits(std::uint64_t bytes, const std::string & what)
{
  const std::uint64_t available = AvailableMemoryBytes();
  if (bytes > available)
  {
    std::ostringstream message;
    message << what << " needs " << static_cast<double>(bytes) / (1024.0 * 1024.0 * 1024.0) << " GiB but only "
            << static_cast<double>(available) / (1024.0 * 1024.0 * 1024.0) << " GiB of memory are available";
    throw std::length_error(message.str());
  }
}

double OrthogonalityError(const std::array<std::array<double, 3>, 3> & d)
{
  double worst = 0.0;
  for (int i = 0; i < 3; ++i)
  {
    for (int j = 0; j < 3; ++j)
    {
      double dot = 0.0;
      for (int k = 0; k < 3; ++k)
      {
        dot += d[k][i] * d[k][j];
      }
      const double deviation = std::abs(dot - (i == j ? 1.0 : 0.0));
      worst = std::isnan(deviation) ? std::numeric_limits<double>::infinity() : std::max(worst, deviation);
    }
  }
  return worst;
}

void CheckDirectionIsOrthogonal(const std::array<std::array<double, 3>, 3> & direction)
{
  const double error = OrthogonalityError(direction);
  if (!(error <= 1e-4))
  {
    std::ostringstream message;
    message << "the image direction matrix is not orthogonal (D^T D differs from the identity by " << error
            << "); dciso needs a rotation, possibly with a flip: resample the image or fix its header";
    throw std::invalid_argument(message.str());
  }
}

double Determinant(const std::array<std::array<double, 3>, 3> & m)
{
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
         m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

} // namespace dciso
