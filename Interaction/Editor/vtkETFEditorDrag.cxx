#include "vtkETFEditorDrag.h"

#include "vtkMath.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"

#include "EllipseAlgebra.h"

#include <algorithm>
#include <cmath>

namespace etf_editor
{
namespace
{
// Scaling below this fraction of the radius at the press is clamped (the
// mouse crossing the centre would otherwise flip or collapse the axis).
constexpr double SmallestScale = 0.02;

double AngleOf(const double v[2])
{
  return vtkMath::DegreesFromRadians(std::atan2(v[1], v[0]));
}

double WrapDegrees(double a)
{
  a = std::fmod(a, 360.0);
  if (a > 180.0)
  {
    a -= 360.0;
  }
  if (a <= -180.0)
  {
    a += 360.0;
  }
  return a;
}
} // namespace

DragMode ChooseLeftDrag(vtkEllipsoidalGaussianTransferFunction* set, int selected,
  const ViewMapping& view, const double scene[2], bool shift, double tolerancePixels, int& picked,
  EllipseFrame& start, Handle& grabbed)
{
  picked = -1;
  if (selected >= 0)
  {
    start = EllipseFrame::FromSet(set, selected);
    grabbed = PickHandle(start, view, scene, tolerancePixels);
    if (grabbed.Kind != HandleKind::None)
    {
      return grabbed.Kind == HandleKind::Rotation ? DragMode::Rotate : DragMode::Scale;
    }
  }
  if (!shift)
  {
    double feature[2];
    view.ToFeature(scene, feature);
    picked = PickFunction(set, feature);
    if (picked >= 0)
    {
      start = EllipseFrame::FromSet(set, picked);
      return DragMode::Translate;
    }
  }
  return shift && view.InsidePlot(scene) ? DragMode::Add : DragMode::None;
}

void DragEdit::Begin(DragMode mode, const double press[2], const EllipseFrame& start,
  const Handle& grabbed, bool scaleBoth)
{
  this->Mode = mode;
  std::copy(press, press + 2, this->Press);
  std::copy(press, press + 2, this->Last);
  this->Start = start;
  this->Grabbed = grabbed;
  this->ScaleBoth = scaleBoth;
  const double v[2] = { press[0] - start.Center[0], press[1] - start.Center[1] };
  this->LastAngle = AngleOf(v);
}

void DragEdit::Move(vtkEllipsoidalGaussianTransferFunction* set, int index, const double feature[2],
  const double minimumSigma[2])
{
  const EllipseFrame& s = this->Start;
  switch (this->Mode)
  {
    case DragMode::Translate:
      set->Translate(index, feature[0] - this->Last[0], feature[1] - this->Last[1]);
      break;
    case DragMode::Scale:
    {
      // The factor is the mouse's projection on the grabbed axis over that
      // radius at the press: the handle follows the mouse along its axis.
      const bool major = this->Grabbed.Kind == HandleKind::MajorAxis;
      const double* axis = major ? s.Major : s.Minor;
      const double radius = major ? s.Radii[0] : s.Radii[1];
      const double along = this->Grabbed.Sign *
        ((feature[0] - s.Center[0]) * axis[0] + (feature[1] - s.Center[1]) * axis[1]);
      const double factor = std::max(along / radius, SmallestScale);
      const double r0 = (this->ScaleBoth || major) ? s.Radii[0] * factor : s.Radii[0];
      const double r1 = (this->ScaleBoth || !major) ? s.Radii[1] * factor : s.Radii[1];
      // The set's own radii -> covariance (Core), about the axis at the press.
      const Eigen::Matrix2d sigma = etf::CovarianceFromRadii(
        Eigen::Vector2d(r0, r1), vtkMath::RadiansFromDegrees(s.AngleDegrees));
      const double covariance[3] = { sigma(0, 0), sigma(0, 1), sigma(1, 1) };
      set->SetCovariance(index, covariance);
      break;
    }
    case DragMode::Rotate:
    {
      const double v[2] = { feature[0] - s.Center[0], feature[1] - s.Center[1] };
      const double angle = AngleOf(v);
      set->Rotate(index, WrapDegrees(angle - this->LastAngle));
      this->LastAngle = angle;
      break;
    }
    case DragMode::Add:
    {
      const double sx = std::max(std::fabs(feature[0] - this->Press[0]), minimumSigma[0]);
      const double sy = std::max(std::fabs(feature[1] - this->Press[1]), minimumSigma[1]);
      const double covariance[3] = { sx * sx, 0.0, sy * sy };
      set->SetCovariance(index, covariance);
      break;
    }
    default:
      break;
  }
  std::copy(feature, feature + 2, this->Last);
}
} // namespace etf_editor
