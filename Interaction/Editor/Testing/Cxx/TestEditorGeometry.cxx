// The editor's plain geometry (vtkETFEditorGeometry, compiled into this test)
// against closed forms in double: the feature <-> scene map and its inverse,
// zoom about a fixed point, pan, contour points at Mahalanobis distance
// sigma, handles at the axis ends, handle picking within the tolerance only,
// the 2-sigma box of a set, and tick steps. (The covariance from radii is
// Core's etf::CovarianceFromRadii, tested in Core/Testing/TestEllipseAlgebra.)
#include "vtkETFEditorGeometry.h"

#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkNew.h"

#include "etfTestCheck.h"

#include <cmath>

using namespace etf_editor;

int main(int, char*[])
{
  constexpr double Pi = 3.14159265358979323846;
  ViewMapping view;
  const double plot[4] = { 70.0, 50.0, 700.0, 500.0 };
  const double range[4] = { -10.0, 245.0, 2.0, 142.0 };
  std::copy(plot, plot + 4, view.Plot);
  std::copy(range, range + 4, view.Range);
  ETF_CHECK_NEAR(view.UnitsPerPixel(0), 255.0 / 700.0, 1e-15);
  ETF_CHECK_NEAR(view.UnitsPerPixel(1), 140.0 / 500.0, 1e-15);

  // Corners map to corners; the inverse round-trips.
  const double corner[2] = { -10.0, 2.0 }, opposite[2] = { 245.0, 142.0 };
  double scene[2], back[2];
  view.ToScene(corner, scene);
  ETF_CHECK_NEAR(scene[0], 70.0, 1e-12);
  ETF_CHECK_NEAR(scene[1], 50.0, 1e-12);
  view.ToScene(opposite, scene);
  ETF_CHECK_NEAR(scene[0], 770.0, 1e-12);
  ETF_CHECK_NEAR(scene[1], 550.0, 1e-12);
  const double p[2] = { 123.4, 56.7 };
  view.ToScene(p, scene);
  view.ToFeature(scene, back);
  ETF_CHECK_NEAR(back[0], p[0], 1e-12);
  ETF_CHECK_NEAR(back[1], p[1], 1e-12);
  ETF_CHECK(view.InsidePlot(scene));
  const double outside[2] = { 69.0, 300.0 };
  ETF_CHECK(!view.InsidePlot(outside));

  // Zoom x 2 about a scene point: that feature stays put, the window halves.
  ViewMapping zoomed = view;
  const double at[2] = { 300.0, 200.0 };
  double before[2], after[2];
  view.ToFeature(at, before);
  zoomed.ZoomAbout(at, 2.0);
  zoomed.ToFeature(at, after);
  ETF_CHECK_NEAR(after[0], before[0], 1e-12);
  ETF_CHECK_NEAR(after[1], before[1], 1e-12);
  ETF_CHECK_NEAR(zoomed.Range[1] - zoomed.Range[0], 127.5, 1e-12);
  ETF_CHECK_NEAR(zoomed.Range[3] - zoomed.Range[2], 70.0, 1e-12);

  // Pan by (+35, -20) pixels: the content follows the mouse.
  ViewMapping panned = view;
  panned.PanByPixels(35.0, -20.0);
  double moved[2];
  panned.ToScene(p, moved);
  view.ToScene(p, scene);
  ETF_CHECK_NEAR(moved[0] - scene[0], 35.0, 1e-9);
  ETF_CHECK_NEAR(moved[1] - scene[1], -20.0, 1e-9);

  // An ETF's frame from a set: contour points lie at Mahalanobis distance sigma.
  vtkNew<vtkEllipsoidalGaussianTransferFunction> set;
  const double center[2] = { 100.0, 60.0 };
  const double color[3] = { 1.0, 0.0, 0.0 };
  set->AddFunctionFromRadii(center, 20.0, 8.0, 35.0, 0.5, color);
  const EllipseFrame frame = EllipseFrame::FromSet(set, 0);
  ETF_CHECK_NEAR(frame.AngleDegrees, 35.0, 1e-9);
  ETF_CHECK_NEAR(frame.Major[0], std::cos(35.0 * Pi / 180.0), 1e-12);
  ETF_CHECK_NEAR(frame.Minor[0] * frame.Major[0] + frame.Minor[1] * frame.Major[1], 0.0, 1e-15);
  double whitening[4];
  set->GetWhitening(0, whitening);
  for (double sigma : { 1.0, 2.0 })
  {
    for (int i = 0; i < 12; ++i)
    {
      double x[2];
      frame.ContourPoint(2.0 * Pi * i / 12.0, sigma, x);
      const double d[2] = { x[0] - center[0], x[1] - center[1] };
      const double u = whitening[0] * d[0] + whitening[1] * d[1];
      const double v = whitening[2] * d[0] + whitening[3] * d[1];
      ETF_CHECK_NEAR(std::sqrt(u * u + v * v), sigma, 1e-12);
      ETF_CHECK_NEAR(frame.MahalanobisDistance(x), sigma, 1e-12);
    }
  }
  const std::vector<float> polyline = frame.ContourPolyline(view, 1.0, 64);
  ETF_CHECK(polyline.size() == 2 * 65);
  ETF_CHECK(polyline[0] == polyline[128] && polyline[1] == polyline[129]); // closed

  // Handles: 2 major, 2 minor at the 1-sigma axis ends, rotation at 2 sigma.
  const std::vector<Handle> handles = frame.Handles();
  ETF_CHECK(handles.size() == 5);
  for (const Handle& h : handles)
  {
    const double expected = h.Kind == HandleKind::Rotation ? 2.0 : 1.0;
    ETF_CHECK_NEAR(frame.MahalanobisDistance(h.Feature), expected, 1e-12);
  }
  // Picking: within the tolerance the nearest handle, outside none.
  for (const Handle& h : handles)
  {
    double s[2];
    view.ToScene(h.Feature, s);
    const double near[2] = { s[0] + 3.0, s[1] - 2.0 };
    const Handle picked = PickHandle(frame, view, near, 6.0);
    ETF_CHECK(picked.Kind == h.Kind && picked.Sign == h.Sign);
    const double far[2] = { s[0] + 5.0, s[1] + 5.0 }; // 7.07 pixels away
    const Handle missed = PickHandle(frame, view, far, 6.0);
    ETF_CHECK(!(missed.Kind == h.Kind && missed.Sign == h.Sign));
  }
  double centerScene[2];
  view.ToScene(center, centerScene);
  ETF_CHECK(PickHandle(frame, view, centerScene, 6.0).Kind == HandleKind::None);

  // The 2-sigma box of a set (the view without a histogram).
  double box[4] = { 0.0, 0.0, 0.0, 0.0 };
  double sigma[3];
  set->GetCovariance(0, sigma);
  ETF_CHECK(TwoSigmaBounds(set, box));
  ETF_CHECK_NEAR(box[0], center[0] - 2.0 * std::sqrt(sigma[0]), 1e-12);
  ETF_CHECK_NEAR(box[1], center[0] + 2.0 * std::sqrt(sigma[0]), 1e-12);
  ETF_CHECK_NEAR(box[2], center[1] - 2.0 * std::sqrt(sigma[2]), 1e-12);
  ETF_CHECK_NEAR(box[3], center[1] + 2.0 * std::sqrt(sigma[2]), 1e-12);
  vtkNew<vtkEllipsoidalGaussianTransferFunction> empty;
  ETF_CHECK(!TwoSigmaBounds(empty, box));

  // Ticks: 1, 2 or 5 x 10^k.
  ETF_CHECK_NEAR(NiceTickStep(255.0, 8), 20.0, 1e-12); // 31.9 per tick -> 2 x 10
  ETF_CHECK_NEAR(NiceTickStep(255.0, 4), 50.0, 1e-12); // 63.8 -> 5 x 10
  ETF_CHECK_NEAR(NiceTickStep(144.0, 6), 20.0, 1e-12);
  ETF_CHECK_NEAR(NiceTickStep(0.9, 8), 0.1, 1e-15);
  ETF_CHECK_NEAR(NiceTickStep(1e-3, 5), 2e-4, 1e-18);
  ETF_CHECK(NiceTickStep(0.0, 5) == 1.0 && NiceTickStep(-1.0, 5) == 1.0);
  return ETF_TEST_RESULT();
}
