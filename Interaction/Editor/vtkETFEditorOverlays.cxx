#include "vtkETFEditorOverlays.h"

#include "vtkETFEditorShortcuts.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"

#include <cstdio>

namespace etf_editor
{
Overlays::Overlays()
{
  this->Help->SetText(HelpText());
  this->Help->SetAnchor(vtkETFEditorTextOverlay::CENTER);
  this->Readout->SetAnchor(vtkETFEditorTextOverlay::TOP_RIGHT);
  this->Readout->SetFontSize(12);
  this->Hint->SetText("h: help");
  this->Hint->SetFontSize(11);
}

double Overlays::VoxelFraction(
  vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram, int index)
{
  if (!set || index < 0 || index >= set->GetNumberOfFunctions())
  {
    return 0.0;
  }
  const std::vector<double>& fractions = this->Fractions.Get(set, histogram);
  return index < static_cast<int>(fractions.size()) ? fractions[index] : 0.0;
}

std::string Overlays::ReadoutText(
  vtkEllipsoidalGaussianTransferFunction* set, vtkImageData* histogram, int i, DragMode mode)
{
  if (!set || i < 0 || i >= set->GetNumberOfFunctions())
  {
    return "";
  }
  double center[2], radii[2];
  set->GetCenter(i, center);
  set->GetRadii(i, radii);
  char voxels[32] = "(on release)";
  if (mode == DragMode::None || mode == DragMode::Pan || this->Fractions.IsCurrent(set, histogram))
  {
    std::snprintf(voxels, sizeof voxels, "%.2f %%", 100.0 * this->VoxelFraction(set, histogram, i));
  }
  char text[512];
  std::snprintf(text, sizeof text,
    "ETF %d%s%s\ncentre   (%.4g, %.4g)\nradii    (%.4g, %.4g)\nangle    %.1f deg\n"
    "opacity  %.3f\nweight   %.4f\nvoxels   %s",
    i, set->GetVisibility(i) ? "" : "  hidden", set->GetLocked(i) ? "  locked" : "", center[0],
    center[1], radii[0], radii[1], set->GetAngle(i), set->GetPeakOpacity(i), set->GetWeight(i),
    voxels);
  return text;
}

void Overlays::Paint(vtkContext2D* painter, const double plot[4], const std::string& readout, bool help)
{
  const float right = static_cast<float>(plot[0] + plot[2]) - 6.0f;
  const float top = static_cast<float>(plot[1] + plot[3]) - 6.0f;
  if (!readout.empty())
  {
    this->Readout->SetText(readout.c_str());
    this->Readout->SetPosition(right, top);
    this->Readout->Paint(painter);
  }
  if (help)
  {
    this->Help->SetPosition(
      static_cast<float>(plot[0] + 0.5 * plot[2]), static_cast<float>(plot[1] + 0.5 * plot[3]));
    this->Help->Paint(painter);
  }
  else
  {
    this->Hint->SetPosition(static_cast<float>(plot[0]) + 6.0f, top);
    this->Hint->Paint(painter);
  }
}
} // namespace etf_editor
