#include "vtkETFEditorGeometry.h"

#include "vtkMath.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace etf_editor
{
double ViewMapping::UnitsPerPixel(int axis) const
{
  return (this->Range[2 * axis + 1] - this->Range[2 * axis]) / this->Plot[2 + axis];
}

void ViewMapping::ToScene(const double feature[2], double scene[2]) const
{
  for (int a = 0; a < 2; ++a)
  {
    scene[a] = this->Plot[a] + (feature[a] - this->Range[2 * a]) / this->UnitsPerPixel(a);
  }
}

void ViewMapping::ToFeature(const double scene[2], double feature[2]) const
{
  for (int a = 0; a < 2; ++a)
  {
    feature[a] = this->Range[2 * a] + (scene[a] - this->Plot[a]) * this->UnitsPerPixel(a);
  }
}

bool ViewMapping::InsidePlot(const double scene[2]) const
{
  return scene[0] >= this->Plot[0] && scene[0] <= this->Plot[0] + this->Plot[2] &&
    scene[1] >= this->Plot[1] && scene[1] <= this->Plot[1] + this->Plot[3];
}

void ViewMapping::ZoomAbout(const double scene[2], double factor)
{
  double fixed[2];
  this->ToFeature(scene, fixed);
  for (int a = 0; a < 2; ++a)
  {
    this->Range[2 * a] = fixed[a] + (this->Range[2 * a] - fixed[a]) / factor;
    this->Range[2 * a + 1] = fixed[a] + (this->Range[2 * a + 1] - fixed[a]) / factor;
  }
}

void ViewMapping::PanByPixels(double dx, double dy)
{
  const double shift[2] = { -dx * this->UnitsPerPixel(0), -dy * this->UnitsPerPixel(1) };
  for (int a = 0; a < 2; ++a)
  {
    this->Range[2 * a] += shift[a];
    this->Range[2 * a + 1] += shift[a];
  }
}

EllipseFrame EllipseFrame::FromSet(vtkEllipsoidalGaussianTransferFunction* set, int index)
{
  EllipseFrame frame;
  set->GetCenter(index, frame.Center);
  set->GetRadii(index, frame.Radii);
  frame.AngleDegrees = set->GetAngle(index);
  const double angle = vtkMath::RadiansFromDegrees(frame.AngleDegrees);
  frame.Major[0] = std::cos(angle);
  frame.Major[1] = std::sin(angle);
  frame.Minor[0] = -frame.Major[1];
  frame.Minor[1] = frame.Major[0];
  return frame;
}

void EllipseFrame::ContourPoint(double t, double sigma, double feature[2]) const
{
  const double a = sigma * this->Radii[0] * std::cos(t);
  const double b = sigma * this->Radii[1] * std::sin(t);
  for (int k = 0; k < 2; ++k)
  {
    feature[k] = this->Center[k] + a * this->Major[k] + b * this->Minor[k];
  }
}

std::vector<float> EllipseFrame::ContourPolyline(const ViewMapping& view, double sigma, int n) const
{
  std::vector<float> points;
  points.reserve(2 * (n + 1));
  for (int i = 0; i <= n; ++i)
  {
    double feature[2], scene[2];
    this->ContourPoint(2.0 * vtkMath::Pi() * i / n, sigma, feature);
    view.ToScene(feature, scene);
    points.push_back(static_cast<float>(scene[0]));
    points.push_back(static_cast<float>(scene[1]));
  }
  return points;
}

double EllipseFrame::MahalanobisDistance(const double feature[2]) const
{
  const double d[2] = { feature[0] - this->Center[0], feature[1] - this->Center[1] };
  const double a = (d[0] * this->Major[0] + d[1] * this->Major[1]) / this->Radii[0];
  const double b = (d[0] * this->Minor[0] + d[1] * this->Minor[1]) / this->Radii[1];
  return std::sqrt(a * a + b * b);
}

std::vector<Handle> EllipseFrame::Handles() const
{
  std::vector<Handle> handles;
  for (int sign : { 1, -1 })
  {
    for (HandleKind kind : { HandleKind::MajorAxis, HandleKind::MinorAxis })
    {
      Handle h;
      h.Kind = kind;
      h.Sign = sign;
      const double* axis = kind == HandleKind::MajorAxis ? this->Major : this->Minor;
      const double radius = kind == HandleKind::MajorAxis ? this->Radii[0] : this->Radii[1];
      for (int k = 0; k < 2; ++k)
      {
        h.Feature[k] = this->Center[k] + sign * radius * axis[k];
      }
      handles.push_back(h);
    }
  }
  Handle rotation;
  rotation.Kind = HandleKind::Rotation;
  for (int k = 0; k < 2; ++k)
  {
    rotation.Feature[k] = this->Center[k] + 2.0 * this->Radii[0] * this->Major[k];
  }
  handles.push_back(rotation);
  return handles;
}

Handle PickHandle(const EllipseFrame& frame, const ViewMapping& view, const double scene[2],
  double tolerancePixels)
{
  Handle best;
  double bestDistance = tolerancePixels;
  for (const Handle& h : frame.Handles())
  {
    double at[2];
    view.ToScene(h.Feature, at);
    const double distance = std::hypot(at[0] - scene[0], at[1] - scene[1]);
    if (distance <= bestDistance)
    {
      bestDistance = distance;
      best = h;
    }
  }
  return best;
}

int PickFunction(vtkEllipsoidalGaussianTransferFunction* set, const double feature[2])
{
  int best = -1;
  double bestDistance = 1.0; // inside the 1-sigma ellipse
  for (int i = 0; set && i < set->GetNumberOfFunctions(); ++i)
  {
    const double distance = EllipseFrame::FromSet(set, i).MahalanobisDistance(feature);
    if (distance <= bestDistance)
    {
      bestDistance = distance;
      best = i;
    }
  }
  return best;
}

bool TwoSigmaBounds(vtkEllipsoidalGaussianTransferFunction* set, double bounds[4])
{
  if (!set || set->GetNumberOfFunctions() == 0)
  {
    return false;
  }
  double box[4] = { std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
    std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest() };
  for (int i = 0; i < set->GetNumberOfFunctions(); ++i)
  {
    double center[2], cov[3];
    set->GetCenter(i, center);
    set->GetCovariance(i, cov);
    const double extent[2] = { 2.0 * std::sqrt(cov[0]), 2.0 * std::sqrt(cov[2]) };
    for (int a = 0; a < 2; ++a)
    {
      box[2 * a] = std::min(box[2 * a], center[a] - extent[a]);
      box[2 * a + 1] = std::max(box[2 * a + 1], center[a] + extent[a]);
    }
  }
  std::copy(box, box + 4, bounds);
  return true;
}

double NiceTickStep(double range, int n)
{
  if (!(range > 0.0) || n < 1)
  {
    return 1.0;
  }
  const double raw = range / n;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  const double scaled = raw / magnitude;
  const double nice = scaled < 1.5 ? 1.0 : (scaled < 3.5 ? 2.0 : (scaled < 7.5 ? 5.0 : 10.0));
  return nice * magnitude;
}
} // namespace etf_editor
