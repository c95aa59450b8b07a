// Tiny helpers for the plain C++ tests: checks that count failures and say
// where and with which numbers they failed.
#ifndef etfTestUtilities_h
#define etfTestUtilities_h

#include <cmath>
#include <iostream>

namespace etf_test
{
inline int& FailureCount()
{
  static int failures = 0;
  return failures;
}
} // namespace etf_test

#define ETF_CHECK(condition)                                                                       \
  do                                                                                               \
  {                                                                                                \
    if (!(condition))                                                                              \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": check failed: " #condition "\n";              \
      ++etf_test::FailureCount();                                                                  \
    }                                                                                              \
  } while (0)

/// |actual - expected| <= tolerance; NaN fails.
#define ETF_CHECK_NEAR(actual, expected, tolerance)                                                \
  do                                                                                               \
  {                                                                                                \
    const double etfActual_ = (actual);                                                            \
    const double etfExpected_ = (expected);                                                        \
    if (!(std::abs(etfActual_ - etfExpected_) <= (tolerance)))                                     \
    {                                                                                              \
      std::cerr << __FILE__ << ":" << __LINE__ << ": " #actual " = " << etfActual_                 \
                << ", expected " << etfExpected_ << " +- " << (tolerance) << "\n";                \
      ++etf_test::FailureCount();                                                                  \
    }                                                                                              \
  } while (0)

/// Returns the process exit code: 0 when every check passed.
#define ETF_TEST_RESULT()                                                                          \
  (etf_test::FailureCount() == 0                                                                   \
      ? (std::cout << "all checks passed\n", 0)                                                    \
      : (std::cerr << etf_test::FailureCount() << " check(s) failed\n", 1))

#endif
