// Tiny helpers for the plain C++ tests: checks that count failures and say
// where and with which numbers they failed.
#ifndef etfTestUtilities_h
#define etfTestUtilities_h

#include "GaussianMixture.h"

#include <cmath>
#include <cstring>
#include <iostream>
#include <map>
#include <utility>

namespace etf_test
{
/// Bitwise equality of components and mixtures (locked components must not
/// change by a single bit).
inline bool SameBits(const etf::GaussianComponent& a, const etf::GaussianComponent& b)
{
  return a.Mean.size() == b.Mean.size() && a.Covariance.size() == b.Covariance.size() &&
    std::memcmp(&a.Weight, &b.Weight, sizeof(double)) == 0 &&
    std::memcmp(a.Mean.data(), b.Mean.data(), sizeof(double) * a.Mean.size()) == 0 &&
    std::memcmp(a.Covariance.data(), b.Covariance.data(), sizeof(double) * a.Covariance.size()) == 0;
}

/// 2D points binned with bin width h: one sample per non-empty bin at the
/// bin centre, weighted by the bin's total weight.
inline etf::WeightedSamples Histogram(const etf::WeightedSamples& points, double h)
{
  std::map<std::pair<long, long>, double> bins;
  for (std::size_t i = 0; i < points.Size(); ++i)
  {
    const double* x = points.Point(i);
    bins[{ std::lround(std::floor(x[0] / h)), std::lround(std::floor(x[1] / h)) }] += points.Weights[i];
  }
  etf::WeightedSamples histogram;
  histogram.Dimension = 2;
  for (const auto& bin : bins)
  {
    const double centre[2] = { (bin.first.first + 0.5) * h, (bin.first.second + 0.5) * h };
    histogram.Add(centre, bin.second);
  }
  return histogram;
}

inline bool SameBits(const etf::GaussianMixture& a, const etf::GaussianMixture& b)
{
  if (a.Size() != b.Size())
  {
    return false;
  }
  for (std::size_t j = 0; j < a.Size(); ++j)
  {
    if (!SameBits(a[j], b[j]))
    {
      return false;
    }
  }
  return true;
}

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
