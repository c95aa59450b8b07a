#include "vtkETFSetState.h"

#include "vtkETFFeatureSpace.h"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace
{
bool AllFinite(const double* values, int n)
{
  return std::all_of(values, values + n, [](double v) { return std::isfinite(v); });
}

bool IsUnitInterval(double v)
{
  return std::isfinite(v) && v >= 0.0 && v <= 1.0;
}

// a*c - b*b without cancellation (Kahan's fma trick), as in Core/EllipseAlgebra.cxx:
// the minor variance of an elongated ellipse lives entirely in this determinant.
double AccurateDeterminant(double a, double b, double c)
{
  const double bb = b * b;
  const double bbError = std::fma(-b, b, bb);
  return std::fma(a, c, -bb) + bbError;
}

// The covariance divided by its largest diagonal entry (so 0 < max(a, c) = 1
// and nothing overflows or underflows below), and that scale.
struct ScaledCovariance
{
  double A, B, C, Scale;
  explicit ScaledCovariance(const double c[3])
    : Scale(std::max(c[0], c[2]))
  {
    this->A = c[0] / this->Scale;
    this->B = c[1] / this->Scale;
    this->C = c[2] / this->Scale;
  }
};
} // namespace

//------------------------------------------------------------------------------
bool vtkETFFunctionState::operator==(const vtkETFFunctionState& o) const
{
  return std::equal(this->Center, this->Center + 2, o.Center) &&
    std::equal(this->Covariance, this->Covariance + 3, o.Covariance) &&
    this->PeakOpacity == o.PeakOpacity && std::equal(this->Color, this->Color + 3, o.Color) &&
    this->Visible == o.Visible && this->Locked == o.Locked && this->Weight == o.Weight;
}

bool vtkETFFunctionState::IsCovarianceValid(const double c[3])
{
  if (!c || !AllFinite(c, 3) || !(c[0] > 0.0) || !(c[2] > 0.0))
  {
    return false;
  }
  const ScaledCovariance s(c);
  // Eigenvalues of [A B; B C]: the largest in closed form (no cancellation),
  // the smallest from the determinant, as etf::EllipseFromCovariance does.
  const double largest = 0.5 * (s.A + s.C) + std::hypot(0.5 * (s.A - s.C), s.B);
  const double smallest = AccurateDeterminant(s.A, s.B, s.C) / largest;
  return smallest > 0.0 && largest <= smallest * GetMaximumConditionNumber();
}

bool vtkETFFunctionState::IsValid(std::string* error) const
{
  auto fail = [error](const std::string& why) {
    if (error)
    {
      *error = why;
    }
    return false;
  };
  if (!AllFinite(this->Center, 2))
  {
    return fail("non-finite center");
  }
  if (!IsCovarianceValid(this->Covariance))
  {
    std::ostringstream message;
    message.precision(17);
    message << "covariance (" << this->Covariance[0] << ", " << this->Covariance[1] << ", "
            << this->Covariance[2]
            << ") is not positive definite with a condition number of at most "
            << GetMaximumConditionNumber();
    return fail(message.str());
  }
  if (!IsUnitInterval(this->PeakOpacity))
  {
    return fail("peak opacity must lie in [0, 1]");
  }
  if (!std::all_of(this->Color, this->Color + 3, IsUnitInterval))
  {
    return fail("colour components must lie in [0, 1]");
  }
  if (!std::isfinite(this->Weight) || this->Weight < 0.0)
  {
    return fail("weight must be finite and non-negative");
  }
  return true;
}

double vtkETFFunctionState::Falloff(const double x[2]) const
{
  const double dx = x[0] - this->Center[0];
  const double dy = x[1] - this->Center[1];
  if (!std::isfinite(dx) || !std::isfinite(dy))
  {
    // |d| > 1.7e308 while every stored variance is finite: the Mahalanobis
    // distance is astronomically large, the falloff exactly 0.
    return 0.0;
  }
  // d^T Sigma^-1 d = dx^2 / a + (a dy - b dx)^2 / (a det): two non-negative
  // terms, so an overflow gives +inf (falloff 0), never inf - inf.
  const ScaledCovariance s(this->Covariance);
  const double det = AccurateDeterminant(s.A, s.B, s.C);
  const double cross = s.A * dy - s.B * dx;
  const double mahalanobis2 = (dx * dx / s.A + cross * cross / (s.A * det)) / s.Scale;
  return std::exp(-0.5 * mahalanobis2);
}

//------------------------------------------------------------------------------
bool vtkETFSetState::operator==(const vtkETFSetState& other) const
{
  if (this->Functions != other.Functions)
  {
    return false;
  }
  if (!this->FeatureSpace || !other.FeatureSpace)
  {
    return !this->FeatureSpace && !other.FeatureSpace;
  }
  return this->FeatureSpace->IsEqual(other.FeatureSpace);
}
