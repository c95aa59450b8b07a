// Test helper: every stored value of every ETF of a set, for bitwise
// comparisons (undo must restore a set exactly, JSON must round-trip exactly).
#ifndef etfTransferFunctionSnapshot_h
#define etfTransferFunctionSnapshot_h

#include "vtkEllipsoidalGaussianTransferFunction.h"

#include <cstring>
#include <vector>

inline std::vector<double> Snapshot(vtkEllipsoidalGaussianTransferFunction* tf)
{
  std::vector<double> values;
  for (int j = 0; j < tf->GetNumberOfFunctions(); ++j)
  {
    double c[2], s[3], rgb[3];
    tf->GetCenter(j, c);
    tf->GetCovariance(j, s);
    tf->GetColor(j, rgb);
    values.insert(values.end(), { c[0], c[1], s[0], s[1], s[2], tf->GetPeakOpacity(j), rgb[0],
                                  rgb[1], rgb[2], tf->GetVisibility(j) ? 1.0 : 0.0,
                                  tf->GetLocked(j) ? 1.0 : 0.0, tf->GetWeight(j) });
  }
  return values;
}

inline bool BitwiseEqual(const std::vector<double>& a, const std::vector<double>& b)
{
  return a.size() == b.size() &&
    (a.empty() || std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0);
}

#endif
