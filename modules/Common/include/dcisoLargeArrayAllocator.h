#ifndef dcisoLargeArrayAllocator_h
#define dcisoLargeArrayAllocator_h

#include <cstddef>
#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace dciso
{
/** Memory for an array of at least LargeArrayBytes bytes, on 2 MiB boundaries, asked to be backed
 * by transparent huge pages (Linux: mapped from the kernel, with madvise; elsewhere plain aligned
 * memory). Throws std::bad_alloc.
 *
 * Measured (benchmarks/README.md): the first touch of each 4 KiB page of a fresh array cost more
 * than the pass that fills it on the test machine (a virtual machine, where a page fault is an
 * exit to the host); with huge pages there is one fault per 2 MiB. */
void * AllocateLargeArray(std::size_t bytes);
/** Frees what AllocateLargeArray(bytes) returned, given the same bytes. */
void FreeLargeArray(void * memory, std::size_t bytes) noexcept;
constexpr std::size_t LargeArrayBytes = std::size_t(2) << 20;

/** The allocator of the toolkit's large arrays: new elements are left uninitialised (every
 * element is written before it is read, and zero-filling first would cost a pass over memory),
 * and arrays of LargeArrayBytes or more get huge pages (AllocateLargeArray). */
template<typename T>
struct LargeArrayAllocator : std::allocator<T>
{
  using value_type = T;
  template<typename U>
  struct rebind
  {
    using other = LargeArrayAllocator<U>;
  };
  LargeArrayAllocator() = default;
  template<typename U>
  LargeArrayAllocator(const LargeArrayAllocator<U> &) noexcept
  {
  }
  T * allocate(std::size_t n)
  {
    if (n > std::size_t(-1) / sizeof(T))
    {
      throw std::bad_array_new_length();
    }
    return n * sizeof(T) >= LargeArrayBytes ? static_cast<T *>(AllocateLargeArray(n * sizeof(T)))
                                            : std::allocator<T>::allocate(n);
  }
  void deallocate(T * p, std::size_t n) noexcept
  {
    if (n * sizeof(T) >= LargeArrayBytes)
    {
      FreeLargeArray(p, n * sizeof(T));
    }
    else
    {
      std::allocator<T>::deallocate(p, n);
    }
  }
  template<typename U>
  void construct(U * p) noexcept
  {
    ::new (static_cast<void *>(p)) U;
  }
  template<typename U, typename... Args>
  void construct(U * p, Args &&... args)
  {
    ::new (static_cast<void *>(p)) U(std::forward<Args>(args)...);
  }
};

/** A vector with that allocator. */
template<typename T>
using LargeArray = std::vector<T, LargeArrayAllocator<T>>;

/** Frees a vector's storage now. `v = {}` does not: it assigns an empty list, and the vector keeps
 * its capacity until it is destroyed. */
template<typename V>
void FreeStorage(V & v) noexcept
{
  V().swap(v);
}
} // namespace dciso

#endif
