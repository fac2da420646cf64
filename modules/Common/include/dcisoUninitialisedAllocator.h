#ifndef dcisoUninitialisedAllocator_h
#define dcisoUninitialisedAllocator_h

#include <memory>
#include <new>
#include <utility>

namespace dciso
{
/** An allocator that leaves new elements uninitialised: for large arrays whose every element is
 * written before it is read, where zero-filling them first would cost a pass over memory (and its
 * page faults, on one thread). */
template<typename T>
struct UninitialisedAllocator : std::allocator<T>
{
  template<typename U>
  struct rebind
  {
    using other = UninitialisedAllocator<U>;
  };
  UninitialisedAllocator() = default;
  template<typename U>
  UninitialisedAllocator(const UninitialisedAllocator<U> &) noexcept
  {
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
} // namespace dciso

#endif
