// The one set of test checks, shared by every test program (plain C++ and
// VTK): each failed check says where and with which numbers it failed and is
// counted; ETF_TEST_RESULT() turns the count into the exit code.
#ifndef etfTestCheck_h
#define etfTestCheck_h

#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

namespace etf_test
{
inline int& FailureCount()
{
  static int failures = 0;
  return failures;
}


/// A named check; the optional numbers are printed when it fails.
inline bool Check(bool ok, const std::string& what)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << "\n";
    ++FailureCount();
  }
  return ok;
}

inline bool Check(bool ok, const std::string& what, double value)
{
  if (!ok)
  {
    std::cerr << "FAILED: " << what << " (value " << value << ")\n";
    ++FailureCount();
  }
  return ok;
}

inline bool Check(bool ok, const std::string& what, double got, double expected)
{
  if (!ok)
  {
    std::fprintf(stderr, "FAILED: %s: got %.17g expected %.17g\n", what.c_str(), got, expected);
    ++FailureCount();
  }
  return ok;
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
