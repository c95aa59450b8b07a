// Plain C++ (no VTK): Gauss-Legendre quadrature on [0, 1].
#ifndef etf_GaussLegendre_h
#define etf_GaussLegendre_h

#include <cmath>
#include <vector>

namespace etf
{

/// The n-point rule on [0, 1] (weights sum to 1), by Newton's method on the
/// Legendre polynomial P_n; double precision for n up to a few dozen.
struct GaussLegendreRule
{
  std::vector<double> Nodes;
  std::vector<double> Weights;

  explicit GaussLegendreRule(int n = 0)
  {
    const double pi = 3.14159265358979323846;
    for (int i = 0; i < n; ++i)
    {
      double x = n == 1 ? 0.0 : std::cos(pi * (i + 0.75) / (n + 0.5));
      double derivative = 1.0;
      for (int iteration = 0; n > 1 && iteration < 100; ++iteration)
      {
        double p0 = 1.0, p1 = x; // P_{k-1}, P_k
        for (int k = 2; k <= n; ++k)
        {
          const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
          p0 = p1;
          p1 = p2;
        }
        derivative = n * (x * p1 - p0) / (x * x - 1.0);
        const double step = p1 / derivative;
        x -= step;
        if (std::fabs(step) < 1e-17)
        {
          break;
        }
      }
      this->Nodes.push_back(0.5 * (1.0 - x));
      this->Weights.push_back(n == 1 ? 1.0 : 1.0 / ((1.0 - x * x) * derivative * derivative));
    }
  }

  int Size() const { return static_cast<int>(this->Nodes.size()); }
};

} // namespace etf

#endif
