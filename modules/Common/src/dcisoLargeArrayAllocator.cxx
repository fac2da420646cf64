#include "dcisoLargeArrayAllocator.h"

#include <cstdint>
#include <cstdlib>
#include <limits>

#if defined(__linux__)
#include <sys/mman.h>
#elif defined(_WIN32)
#include <malloc.h>
#endif

namespace dciso
{
namespace
{
std::size_t Rounded(std::size_t bytes)
{
  return (bytes + LargeArrayBytes - 1) / LargeArrayBytes * LargeArrayBytes;
}
} // namespace

void * AllocateLargeArray(std::size_t bytes)
{
  if (bytes > std::numeric_limits<std::size_t>::max() - 2 * LargeArrayBytes)
  {
    throw std::bad_alloc();
  }
  const std::size_t rounded = Rounded(bytes);
#if defined(__linux__)
  // Straight from the kernel, not from malloc's heap: below malloc's mmap threshold (which grows
  // up to 32 MiB as arrays are freed) an array would come from the heap, and once freed it would
  // stay resident there (measured: 7 % more peak memory on the 256^3 ellipsoid). An unmapped
  // array is given back at once. One huge page more is mapped, and the part before the first
  // 2 MiB boundary and after the array is unmapped again.
  const std::size_t mapped = rounded + LargeArrayBytes;
  void * region = mmap(nullptr, mapped, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
  if (region == MAP_FAILED)
  {
    throw std::bad_alloc();
  }
  const auto start = reinterpret_cast<std::uintptr_t>(region);
  const std::uintptr_t aligned = (start + LargeArrayBytes - 1) / LargeArrayBytes * LargeArrayBytes;
  if (aligned > start)
  {
    munmap(region, aligned - start);
  }
  const std::uintptr_t end = start + mapped;
  if (end > aligned + rounded)
  {
    munmap(reinterpret_cast<void *>(aligned + rounded), end - (aligned + rounded));
  }
  void * memory = reinterpret_cast<void *>(aligned);
#if defined(MADV_HUGEPAGE)
  // Advice only: without transparent huge pages (or with them set to "never") nothing changes.
  madvise(memory, rounded, MADV_HUGEPAGE);
#endif
  return memory;
#else
#if defined(_WIN32)
  void * memory = _aligned_malloc(rounded, LargeArrayBytes);
#else
  void * memory = std::aligned_alloc(LargeArrayBytes, rounded);
#endif
  if (memory == nullptr)
  {
    throw std::bad_alloc();
  }
  return memory;
#endif
}

void FreeLargeArray(void * memory, std::size_t bytes) noexcept
{
#if defined(__linux__)
  munmap(memory, Rounded(bytes));
#elif defined(_WIN32)
  (void)bytes;
  _aligned_free(memory);
#else
  (void)bytes;
  std::free(memory);
#endif
}
} // namespace dciso
