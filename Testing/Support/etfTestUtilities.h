// Helpers for the tests of the maths: bitwise mixture comparison and 2D
// binning; the checks themselves are in etfTestCheck.h.
#ifndef etfTestUtilities_h
#define etfTestUtilities_h

#include "GaussianMixture.h"
#include "etfTestCheck.h"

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

} // namespace etf_test

#endif
