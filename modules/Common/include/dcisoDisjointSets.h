#ifndef dcisoDisjointSets_h
#define dcisoDisjointSets_h

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

namespace dciso
{
/** Union-find over 0 .. n-1 with path halving. Join makes the smaller root the root, so that a
 * set's representative is its smallest element: what is numbered after it does not depend on the
 * order of the joins. */
class DisjointSets
{
public:
  explicit DisjointSets(std::size_t n)
    : m_Parent(n)
  {
    std::iota(m_Parent.begin(), m_Parent.end(), 0u);
  }

  std::uint32_t Find(std::uint32_t x)
  {
    while (m_Parent[x] != x)
    {
      m_Parent[x] = m_Parent[m_Parent[x]];
      x = m_Parent[x];
    }
    return x;
  }

  /** Joins the sets of a and b; false if they were one already. */
  bool Join(std::uint32_t a, std::uint32_t b)
  {
    a = Find(a);
    b = Find(b);
    if (a == b)
    {
      return false;
    }
    m_Parent[std::max(a, b)] = std::min(a, b);
    return true;
  }

private:
  std::vector<std::uint32_t> m_Parent;
};
} // namespace dciso

#endif
