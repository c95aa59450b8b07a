#include "vtkETFSetState.h"

#include "vtkETFFeatureSpace.h"

#include "EllipseAlgebra.h"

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

Eigen::Matrix2d ToMatrix(const double c[3])
{
  Eigen::Matrix2d m;
  m << c[0], c[1], c[1], c[2];
  return m;
}

void FromMatrix(const Eigen::Matrix2d& m, double c[3])
{
  c[0] = m(0, 0);
  // Average the off-diagonal so the stored covariance is exactly symmetric.
  c[1] = 0.5 * (m(0, 1) + m(1, 0));
  c[2] = m(1, 1);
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

void vtkETFFunctionState::GetEllipse(double radii[2], double& angle) const
{
  const etf::Ellipse e = etf::EllipseFromCovariance(Eigen::Vector2d::Zero(), ToMatrix(this->Covariance));
  radii[0] = e.Radii[0];
  radii[1] = e.Radii[1];
  angle = e.Angle;
}

bool vtkETFFunctionState::GetWhitening(double whitening[4]) const
{
  Eigen::Matrix2d w;
  if (!IsCovarianceValid(this->Covariance) || !etf::WhiteningMatrix(ToMatrix(this->Covariance), w))
  {
    std::fill_n(whitening, 4, 0.0);
    return false;
  }
  whitening[0] = w(0, 0);
  whitening[1] = w(0, 1);
  whitening[2] = w(1, 0);
  whitening[3] = w(1, 1);
  return true;
}

bool vtkETFFunctionState::SetCovarianceFromRadii(double r0, double r1, double angle, bool clampToLimit)
{
  if (!(r0 > 0.0) || !(r1 > 0.0) || !std::isfinite(r0) || !std::isfinite(r1) ||
    !std::isfinite(angle))
  {
    return false;
  }
  const double limit = GetMaximumConditionNumber();
  const double ratio = std::max(r0, r1) / std::min(r0, r1);
  if (!(ratio * ratio <= limit) && !(clampToLimit && ratio * ratio <= 1.01 * limit))
  {
    return false;
  }
  double c[3];
  FromMatrix(etf::CovarianceFromRadii(Eigen::Vector2d(r0, r1), angle), c);
  if (!IsCovarianceValid(c))
  {
    const double smallest = 1.001 * std::max(r0, r1) / std::sqrt(limit);
    (r0 < r1 ? r0 : r1) = std::max(std::min(r0, r1), smallest);
    FromMatrix(etf::CovarianceFromRadii(Eigen::Vector2d(r0, r1), angle), c);
    if (!IsCovarianceValid(c))
    {
      return false; // squares that overflow or underflow
    }
  }
  std::copy_n(c, 3, this->Covariance);
  return true;
}

bool vtkETFFunctionState::Rotate(double angle)
{
  double radii[2], current;
  this->GetEllipse(radii, current);
  return this->SetCovarianceFromRadii(radii[0], radii[1], current + angle, true);
}

bool vtkETFFunctionState::Scale(double majorFactor, double minorFactor)
{
  if (!(majorFactor > 0.0) || !(minorFactor > 0.0))
  {
    return false;
  }
  double radii[2], angle;
  this->GetEllipse(radii, angle);
  // A scaling that makes the ellipse no thinner is kept within the limit, as Rotate.
  return this->SetCovarianceFromRadii(
    radii[0] * majorFactor, radii[1] * minorFactor, angle, minorFactor >= majorFactor);
}

bool vtkETFFunctionState::Subdivide(vtkETFFunctionState& first, vtkETFFunctionState& second) const
{
  const auto children = etf::SubdivideAlongMajorAxis(
    Eigen::Vector2d(this->Center[0], this->Center[1]), ToMatrix(this->Covariance));
  // Children inherit opacity, colour, visibility and locked; they share the weight.
  first = second = *this;
  first.Weight = second.Weight = 0.5 * this->Weight;
  for (int i = 0; i < 2; ++i)
  {
    first.Center[i] = children.first.first[i];
    second.Center[i] = children.second.first[i];
  }
  FromMatrix(children.first.second, first.Covariance);
  FromMatrix(children.second.second, second.Covariance);
  return first.IsValid() && second.IsValid();
}

double vtkETFFunctionState::GetPeakExtinction() const
{
  const double alpha = std::min(std::max(this->PeakOpacity, 0.0), 1.0 - 1e-6);
  return -std::log1p(-alpha);
}

double vtkETFFunctionState::Evaluate(
  const std::vector<vtkETFFunctionState>& functions, const double x[2], double color[3])
{
  double tau = 0.0;
  double sum[3] = { 0.0, 0.0, 0.0 };
  if (std::isfinite(x[0]) && std::isfinite(x[1]))
  {
    for (const vtkETFFunctionState& f : functions)
    {
      if (f.Visible)
      {
        const double tauJ = f.GetPeakExtinction() * f.Falloff(x);
        tau += tauJ;
        for (int c = 0; c < 3; ++c)
        {
          sum[c] += tauJ * f.Color[c];
        }
      }
    }
  }
  // Where no ETF contributes (tau underflows to 0) the colour is black; it is
  // invisible there anyway.
  for (int c = 0; color && c < 3; ++c)
  {
    color[c] = tau > 0.0 ? sum[c] / tau : 0.0;
  }
  return tau;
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
