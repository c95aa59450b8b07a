// parallelFor variants for the histogram kernel's tests: the slabs in order,
// in reverse order, and one std::thread per slab (each racing the others).
// The kernel's sums must come out the same under all three.
#ifndef etfSlabOrders_h
#define etfSlabOrders_h

#include <functional>
#include <thread>
#include <vector>

namespace etf_test
{
inline void InOrder(int first, int last, const std::function<void(int, int)>& body)
{
  body(first, last);
}

inline void Reversed(int first, int last, const std::function<void(int, int)>& body)
{
  for (int s = last - 1; s >= first; --s)
  {
    body(s, s + 1);
  }
}

inline void Threaded(int first, int last, const std::function<void(int, int)>& body)
{
  std::vector<std::thread> threads;
  for (int s = first; s < last; ++s)
  {
    threads.emplace_back([&body, s] { body(s, s + 1); });
  }
  for (std::thread& t : threads)
  {
    t.join();
  }
}
} // namespace etf_test

#endif
