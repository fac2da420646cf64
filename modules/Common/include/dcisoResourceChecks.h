#ifndef dcisoResourceChecks_h
#define dcisoResourceChecks_h

#include <array>
#include <cstdint>
#include <string>

namespace dciso
{
/** Bytes of memory this process can still expect to get: MemAvailable of /proc/meminfo, or the
 * physical memory where that is unknown. */
std::uint64_t AvailableMemoryBytes();

/** Multiplies the dimensions and the bytes per element, with overflow checks; throws
 * std::length_error naming `what` if the product overflows 64 bits. */
std::uint64_t CheckedByteCount(const std::array<std::uint64_t, 3> & size,
                               std::uint64_t bytesPerElement,
                               const std::string & what);

/** Throws std::length_error with a clear message when `bytes` would not fit in the memory
 * available now. `what` names the allocation ("image 4096x4096x4096 of float"). */
void CheckAllocationFits(std::uint64_t bytes, const std::string & what);

/** Largest |D^T D - I| entry of a 3x3 matrix given row by row. */
double OrthogonalityError(const std::array<std::array<double, 3>, 3> & direction);

/** Throws std::invalid_argument unless the direction matrix is a rotation, possibly with a flip
 * (tolerance 1e-4 on D^T D = I, which accepts the float round-off of NIfTI headers). */
void CheckDirectionIsOrthogonal(const std::array<std::array<double, 3>, 3> & direction);

/** Determinant of a 3x3 matrix given row by row. */
double Determinant(const std::array<std::array<double, 3>, 3> & m);

} // namespace dciso

#endif
