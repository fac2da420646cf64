#include "dcisoLargeArrayAllocator.h"

#include <cstdlib>

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace dciso
{
void * AllocateLargeArray(std::size_t bytes)
{
  const std::size_t rounded = (bytes + LargeArrayBytes - 1) / LargeArrayBytes * LargeArrayBytes;
  void * memory = std::aligned_alloc(LargeArrayBytes, rounded);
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
  std::free(memory);
}
} // namespace dciso
