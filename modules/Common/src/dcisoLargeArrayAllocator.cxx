#include "dcisoLargeArrayAllocator.h"

#include <cstdlib>
#include <limits>

#if defined(__linux__)
#include <sys/mman.h>
#elif defined(_WIN32)
#include <malloc.h>
#endif

namespace dciso
{
void * AllocateLargeArray(std::size_t bytes)
{
  if (bytes > std::numeric_limits<std::size_t>::max() - LargeArrayBytes)
  {
    throw std::bad_alloc();
  }
  const std::size_t rounded = (bytes + LargeArrayBytes - 1) / LargeArrayBytes * LargeArrayBytes;
#if defined(_WIN32)
  void * memory = _aligned_malloc(rounded, LargeArrayBytes);
#else
  void * memory = std::aligned_alloc(LargeArrayBytes, rounded);
#endif
  if (memory == nullptr)
  {
    throw std::bad_alloc();
  }
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  // Advice only: without transparent huge pages (or with them set to "never") nothing changes.
  madvise(memory, rounded, MADV_HUGEPAGE);
#endif
  return memory;
}

void FreeLargeArray(void * memory) noexcept
{
#if defined(_WIN32)
  _aligned_free(memory);
#else
  std::free(memory);
#endif
}
} // namespace dciso
