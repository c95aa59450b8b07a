#include "vtkETFEditorPainting.h"

#include "vtkBrush.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkNew.h"
#include "vtkTransform2D.h"
#include "vtkContext2D.h"
#include "vtkPen.h"
#include "vtkTextProperty.h"

#include <cmath>
#include <cstdio>
#include <vector>

namespace etf_editor
{
namespace
{
void SetText(vtkContext2D* painter, int size, int horizontal, int vertical, double orientation = 0.0)
{
  vtkTextProperty* text = painter->GetTextProp();
  text->SetFontFamilyToArial();
  text->SetFontSize(size);
  text->SetColor(0.9, 0.9, 0.9);
  text->SetBold(false);
  text->SetItalic(false);
  text->SetJustification(horizontal);
  text->SetVerticalJustification(vertical);
  text->SetOrientation(orientation);
}

std::string TickLabel(double value, double step)
{
  char buffer[32];
  if (std::fabs(value) < 1e-9 * step)
  {
    value = 0.0;
  }
  const int decimals = step >= 1.0 ? 0 : static_cast<int>(std::ceil(-std::log10(step) - 1e-9));
  if (std::fabs(value) >= 1e5 || (value != 0.0 && std::fabs(value) < 1e-3))
  {
    std::snprintf(buffer, sizeof buffer, "%.3g", value);
  }
  else
  {
    std::snprintf(buffer, sizeof buffer, "%.*f", decimals, value);
  }
  return buffer;
}

// A dashed closed polyline: every other segment of groups of `dash` points.
void DrawDashed(vtkContext2D* painter, const std::vector<float>& points, int dash)
{
  std::vector<float> segments;
  const int n = static_cast<int>(points.size() / 2);
  for (int i = 0; i + 1 < n; ++i)
  {
    if ((i / dash) % 2 == 0)
    {
      segments.insert(segments.end(), { points[2 * i], points[2 * i + 1], points[2 * i + 2],
                                        points[2 * i + 3] });
    }
  }
  if (!segments.empty())
  {
    painter->DrawLines(segments.data(), static_cast<int>(segments.size() / 2));
  }
}
} // namespace

void DrawBackground(vtkContext2D* painter, const ViewMapping& view, const double sceneSize[2],
  const double plotColor[3])
{
  const double* plot = view.Plot;
  painter->GetPen()->SetLineType(vtkPen::NO_PEN);
  painter->GetBrush()->SetColorF(0.14, 0.14, 0.16, 1.0);
  painter->DrawRect(0.0f, 0.0f, static_cast<float>(sceneSize[0]), static_cast<float>(sceneSize[1]));
  painter->GetBrush()->SetColorF(plotColor[0], plotColor[1], plotColor[2], 1.0);
  painter->DrawRect(static_cast<float>(plot[0]), static_cast<float>(plot[1]),
    static_cast<float>(plot[2]), static_cast<float>(plot[3]));
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
}

void PushFeatureTransform(vtkContext2D* painter, const ViewMapping& view)
{
  vtkNew<vtkTransform2D> toScene;
  toScene->Translate(view.Plot[0] - view.Range[0] / view.UnitsPerPixel(0),
    view.Plot[1] - view.Range[2] / view.UnitsPerPixel(1));
  toScene->Scale(1.0 / view.UnitsPerPixel(0), 1.0 / view.UnitsPerPixel(1));
  painter->PushMatrix();
  painter->AppendTransform(toScene);
}

void DrawFunctions(vtkContext2D* painter, vtkEllipsoidalGaussianTransferFunction* set,
  const ViewMapping& view, int selected)
{
  for (int pass = 0; pass < 2; ++pass) // the selected ETF last, on top
  {
    for (int i = 0; i < set->GetNumberOfFunctions(); ++i)
    {
      if ((i == selected) != (pass == 1))
      {
        continue;
      }
      FunctionStyle style;
      set->GetColor(i, style.Color);
      style.Visible = set->GetVisibility(i);
      style.Locked = set->GetLocked(i);
      style.Selected = i == selected;
      style.Index = i;
      const EllipseFrame frame = EllipseFrame::FromSet(set, i);
      DrawFunction(painter, frame, view, style);
      if (style.Selected)
      {
        DrawHandles(painter, frame, view);
      }
    }
  }
}

void DrawAxes(vtkContext2D* painter, const ViewMapping& view, const std::string& xLabel,
  const std::string& yLabel)
{
  const float x = static_cast<float>(view.Plot[0]), y = static_cast<float>(view.Plot[1]);
  const float w = static_cast<float>(view.Plot[2]), h = static_cast<float>(view.Plot[3]);
  painter->GetPen()->SetColorF(0.75, 0.75, 0.75, 1.0);
  painter->GetPen()->SetWidth(1.0f);
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  painter->GetBrush()->SetOpacity(0);
  painter->DrawRect(x, y, w, h);
  painter->GetBrush()->SetOpacity(255);
  for (int axis = 0; axis < 2; ++axis)
  {
    const double lo = view.Range[2 * axis], hi = view.Range[2 * axis + 1];
    const double step = NiceTickStep(hi - lo, axis == 0 ? 8 : 6);
    SetText(painter, 11, axis == 0 ? VTK_TEXT_CENTERED : VTK_TEXT_RIGHT,
      axis == 0 ? VTK_TEXT_TOP : VTK_TEXT_CENTERED);
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9 * step; v += step)
    {
      const double feature[2] = { axis == 0 ? v : view.Range[0], axis == 1 ? v : view.Range[2] };
      double scene[2];
      view.ToScene(feature, scene);
      if (axis == 0)
      {
        painter->DrawLine(static_cast<float>(scene[0]), y, static_cast<float>(scene[0]), y - 5.0f);
        painter->DrawString(static_cast<float>(scene[0]), y - 7.0f, TickLabel(v, step).c_str());
      }
      else
      {
        painter->DrawLine(x, static_cast<float>(scene[1]), x - 5.0f, static_cast<float>(scene[1]));
        painter->DrawString(x - 7.0f, static_cast<float>(scene[1]), TickLabel(v, step).c_str());
      }
    }
  }
  SetText(painter, 13, VTK_TEXT_CENTERED, VTK_TEXT_BOTTOM);
  painter->DrawString(x + 0.5f * w, 6.0f, xLabel.c_str());
  SetText(painter, 13, VTK_TEXT_CENTERED, VTK_TEXT_TOP, 90.0);
  painter->DrawString(6.0f, y + 0.5f * h, yLabel.c_str());
  painter->GetTextProp()->SetOrientation(0.0);
}

void DrawFunction(
  vtkContext2D* painter, const EllipseFrame& frame, const ViewMapping& view, const FunctionStyle& style)
{
  const double alpha = style.Visible ? 1.0 : 0.5;
  painter->GetPen()->SetColorF(style.Color[0], style.Color[1], style.Color[2], alpha);
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  for (double sigma : { 1.0, 2.0 })
  {
    const std::vector<float> points = frame.ContourPolyline(view, sigma, 96);
    painter->GetPen()->SetWidth(static_cast<float>((sigma == 1.0 ? 2.0 : 1.0) * (style.Selected ? 1.75 : 1.0)));
    if (style.Visible)
    {
      painter->DrawPoly(const_cast<float*>(points.data()), static_cast<int>(points.size() / 2));
    }
    else
    {
      DrawDashed(painter, points, 4);
    }
  }
  double center[2];
  view.ToScene(frame.Center, center);
  const float cx = static_cast<float>(center[0]), cy = static_cast<float>(center[1]);
  painter->GetPen()->SetWidth(1.5f);
  if (style.Locked)
  {
    // A filled square with a white rim: fixed for the fitters.
    painter->GetBrush()->SetColorF(style.Color[0], style.Color[1], style.Color[2], alpha);
    painter->GetPen()->SetColorF(1.0, 1.0, 1.0, alpha);
    painter->DrawRect(cx - 4.0f, cy - 4.0f, 8.0f, 8.0f);
  }
  else
  {
    painter->DrawLine(cx - 4.0f, cy, cx + 4.0f, cy);
    painter->DrawLine(cx, cy - 4.0f, cx, cy + 4.0f);
  }
  SetText(painter, 11, VTK_TEXT_LEFT, VTK_TEXT_BOTTOM);
  painter->GetTextProp()->SetColor(style.Color[0], style.Color[1], style.Color[2]);
  painter->GetTextProp()->SetOpacity(alpha);
  painter->DrawString(cx + 5.0f, cy + 4.0f, std::to_string(style.Index).c_str());
  painter->GetTextProp()->SetOpacity(1.0);
}

void DrawHandles(vtkContext2D* painter, const EllipseFrame& frame, const ViewMapping& view)
{
  double center[2];
  view.ToScene(frame.Center, center);
  painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
  painter->GetPen()->SetWidth(1.0f);
  painter->GetPen()->SetColorF(1.0, 1.0, 1.0, 0.8);
  for (const Handle& h : frame.Handles())
  {
    double at[2];
    view.ToScene(h.Feature, at);
    const float x = static_cast<float>(at[0]), y = static_cast<float>(at[1]);
    painter->DrawLine(static_cast<float>(center[0]), static_cast<float>(center[1]), x, y);
  }
  for (const Handle& h : frame.Handles())
  {
    double at[2];
    view.ToScene(h.Feature, at);
    const float x = static_cast<float>(at[0]), y = static_cast<float>(at[1]);
    painter->GetPen()->SetColorF(0.0, 0.0, 0.0, 1.0);
    if (h.Kind == HandleKind::Rotation)
    {
      painter->GetBrush()->SetColorF(1.0, 0.85, 0.2, 1.0);
      painter->DrawEllipse(x, y, 6.0f, 6.0f);
    }
    else
    {
      painter->GetBrush()->SetColorF(1.0, 1.0, 1.0, 1.0);
      painter->DrawRect(x - 4.5f, y - 4.5f, 9.0f, 9.0f);
    }
  }
}
} // namespace etf_editor
