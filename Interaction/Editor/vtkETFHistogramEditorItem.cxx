#include "vtkETFHistogramEditorItem.h"

#include "vtkETFEditorGeometry.h"
#include "vtkETFEditorMixtureActions.h"
#include "vtkETFEditorMouse.h"
#include "vtkETFEditorOverlays.h"
#include "vtkETFEditorPainting.h"
#include "vtkETFEditorShortcuts.h"
#include "vtkETFFeatureSpace.h"
#include "vtkETFHistogramImageItem.h"
#include "vtkETFJSONReader.h"
#include "vtkETFJSONWriter.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkGMMHistogramFilter.h"

#include "vtkCommand.h"
#include "vtkContext2D.h"
#include "vtkContextDevice2D.h"
#include "vtkContextKeyEvent.h"
#include "vtkContextMouseEvent.h"
#include "vtkContextScene.h"
#include "vtkDataArray.h"
#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkObjectFactory.h"
#include "vtkPointData.h"
#include "vtkRenderWindowInteractor.h"

#include <algorithm>
#include <cmath>
#include <vector>

using etf_editor::DragMode;
using etf_editor::EllipseFrame;
using etf_editor::Handle;
using etf_editor::HandleKind;

namespace
{
constexpr double OpacityStep = 1.25;

const double Palette[8][3] = { { 0.902, 0.294, 0.208 }, { 0.302, 0.733, 0.835 },
  { 0.000, 0.627, 0.529 }, { 0.953, 0.608, 0.498 }, { 0.569, 0.820, 0.761 },
  { 0.941, 0.894, 0.259 }, { 0.800, 0.475, 0.655 }, { 0.337, 0.706, 0.914 } };
} // namespace

struct vtkETFHistogramEditorItem::Internals
{
  explicit Internals(vtkETFHistogramEditorItem* item)
    : Mouse(item, View)
  {
  }

  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> Set;
  unsigned long SetObserver = 0;
  vtkSmartPointer<vtkGMMHistogramFilter> Filter;
  vtkNew<vtkETFHistogramImageItem> Image;
  etf_editor::Overlays Overlays; // readout (and its voxel fractions), help, hint
  etf_editor::ViewMapping View;
  bool ViewInitialized = false;

  // The mouse: the drag in progress, the last position (for "a").
  etf_editor::MouseGestures Mouse;

};

vtkStandardNewMacro(vtkETFHistogramEditorItem);

vtkETFHistogramEditorItem::vtkETFHistogramEditorItem()
  : Impl(new Internals(this))
{
}

vtkETFHistogramEditorItem::~vtkETFHistogramEditorItem()
{
  if (this->Impl->Set)
  {
    this->Impl->Set->RemoveObserver(this->Impl->SetObserver);
  }
  this->SetFileName(nullptr);
}

const char* vtkETFHistogramEditorItem::GetHelpText()
{
  return etf_editor::HelpText();
}

//------------------------------------------------------------------------------
void vtkETFHistogramEditorItem::SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* set)
{
  Internals& d = *this->Impl;
  if (d.Set == set)
  {
    return;
  }
  if (d.Mouse.GetMode() != DragMode::None)
  {
    d.Mouse.EndDrag(); // close the old set's edit before letting it go
  }
  this->SetSelectedFunction(-1);
  if (d.Set)
  {
    d.Set->RemoveObserver(d.SetObserver);
  }
  d.Set = set;
  if (set)
  {
    d.SetObserver =
      set->AddObserver(vtkCommand::ModifiedEvent, this, &vtkETFHistogramEditorItem::SetModified);
  }
  if (!d.Image->GetHistogram())
  {
    d.ViewInitialized = false;
  }
  d.Overlays.InvalidateFractions();
  this->Modified();
  this->RequestRender();
}

vtkEllipsoidalGaussianTransferFunction* vtkETFHistogramEditorItem::GetTransferFunction()
{
  return this->Impl->Set;
}

void vtkETFHistogramEditorItem::SetHistogram(vtkImageData* histogram)
{
  if (this->Impl->Image->GetHistogram() == histogram)
  {
    return;
  }
  if (histogram)
  {
    int dims[3];
    double spacing[3];
    histogram->GetDimensions(dims);
    histogram->GetSpacing(spacing);
    vtkDataArray* counts = histogram->GetPointData()->GetScalars();
    if (!counts || dims[2] != 1 || dims[0] < 1 || dims[1] < 1 || !(spacing[0] > 0.0) ||
      !(spacing[1] > 0.0) || counts->GetNumberOfTuples() != histogram->GetNumberOfPoints())
    {
      vtkErrorMacro("SetHistogram needs a 2D image (n0 x n1 x 1 points, positive spacing) with "
                    "one count per point in its scalars, as output port 0 of "
                    "vtkGMMHistogramFilter gives; got "
        << dims[0] << " x " << dims[1] << " x " << dims[2] << " points"
        << (counts ? "" : " and no scalars") << ": ignored");
      return;
    }
  }
  this->Impl->Image->SetHistogram(histogram);
  this->Impl->ViewInitialized = false;
  this->Impl->Overlays.InvalidateFractions();
  this->Modified();
  this->RequestRender();
}

vtkImageData* vtkETFHistogramEditorItem::GetHistogram()
{
  return this->Impl->Image->GetHistogram();
}

void vtkETFHistogramEditorItem::SetMixtureFilter(vtkGMMHistogramFilter* filter)
{
  if (this->Impl->Filter != filter)
  {
    this->Impl->Filter = filter;
    this->Modified();
  }
}

vtkGMMHistogramFilter* vtkETFHistogramEditorItem::GetMixtureFilter()
{
  return this->Impl->Filter;
}

void vtkETFHistogramEditorItem::SetModified(vtkObject*, unsigned long, void*)
{
  // The set changed (an edit, an undo, a load): keep the selection valid.
  const int n = this->Impl->Set ? this->Impl->Set->GetNumberOfFunctions() : 0;
  if (this->SelectedFunction >= n)
  {
    this->SetSelectedFunction(n > 0 ? n - 1 : -1);
  }
  this->RequestRender();
}

void vtkETFHistogramEditorItem::RequestRender()
{
  if (this->Scene)
  {
    this->Scene->SetDirty(true);
  }
}

//------------------------------------------------------------------------------
void vtkETFHistogramEditorItem::SetSelectedFunction(int index)
{
  const int n = this->Impl->Set ? this->Impl->Set->GetNumberOfFunctions() : 0;
  if (index < 0 || index >= n)
  {
    index = -1;
  }
  if (index != this->SelectedFunction)
  {
    this->SelectedFunction = index;
    this->Modified();
    this->InvokeEvent(vtkCommand::SelectionChangedEvent, &index);
    this->RequestRender();
  }
}

bool vtkETFHistogramEditorItem::IsInteracting()
{
  return this->Impl->Mouse.GetMode() != DragMode::None;
}

void vtkETFHistogramEditorItem::SelectNextFunction()
{
  const int n = this->Impl->Set ? this->Impl->Set->GetNumberOfFunctions() : 0;
  if (n > 0)
  {
    this->SetSelectedFunction((this->SelectedFunction + 1) % n);
  }
}

//------------------------------------------------------------------------------
void vtkETFHistogramEditorItem::UpdatePlotRectangle()
{
  double width = 640.0, height = 480.0;
  if (this->Scene && this->Scene->GetSceneWidth() > 0 && this->Scene->GetSceneHeight() > 0)
  {
    width = this->Scene->GetSceneWidth();
    height = this->Scene->GetSceneHeight();
  }
  double* plot = this->Impl->View.Plot;
  plot[0] = this->Margins[0];
  plot[1] = this->Margins[1];
  plot[2] = std::max(10.0, width - this->Margins[0] - this->Margins[2]);
  plot[3] = std::max(10.0, height - this->Margins[1] - this->Margins[3]);
  if (!this->Impl->ViewInitialized)
  {
    this->ResetView();
  }
}

void vtkETFHistogramEditorItem::ResetView()
{
  Internals& d = *this->Impl;
  double bounds[4] = { 0.0, 1.0, 0.0, 1.0 };
  if (!d.Image->GetFeatureBounds(bounds) && d.Set)
  {
    etf_editor::TwoSigmaBounds(d.Set, bounds);
  }
  this->SetViewRange(bounds[0], bounds[1], bounds[2], bounds[3]);
}

void vtkETFHistogramEditorItem::SetViewRange(double x0, double x1, double y0, double y1)
{
  if (!(std::isfinite(x0) && std::isfinite(x1) && std::isfinite(y0) && std::isfinite(y1) &&
        x1 > x0 && y1 > y0))
  {
    vtkErrorMacro("SetViewRange needs finite x0 < x1 and y0 < y1, got (" << x0 << ", " << x1
                                                                       << ", " << y0 << ", " << y1 << ")");
    return;
  }
  double* range = this->Impl->View.Range;
  range[0] = x0;
  range[1] = x1;
  range[2] = y0;
  range[3] = y1;
  this->Impl->ViewInitialized = true;
  this->Modified();
  this->RequestRender();
}

double* vtkETFHistogramEditorItem::GetViewRange()
{
  this->UpdatePlotRectangle();
  return this->Impl->View.Range;
}

void vtkETFHistogramEditorItem::Zoom(double factor, double x, double y)
{
  if (!(factor > 0.0) || !std::isfinite(factor))
  {
    vtkErrorMacro("Zoom needs a positive factor, got " << factor);
    return;
  }
  this->UpdatePlotRectangle();
  const double scene[2] = { x, y };
  this->Impl->View.ZoomAbout(scene, factor);
  this->Modified();
  this->RequestRender();
}

void vtkETFHistogramEditorItem::Pan(double dx, double dy)
{
  this->UpdatePlotRectangle();
  this->Impl->View.PanByPixels(dx, dy);
  this->Modified();
  this->RequestRender();
}

void vtkETFHistogramEditorItem::GetPlotRectangle(double rectangle[4])
{
  this->UpdatePlotRectangle();
  std::copy(this->Impl->View.Plot, this->Impl->View.Plot + 4, rectangle);
}

void vtkETFHistogramEditorItem::SceneToFeature(const double scene[2], double feature[2])
{
  this->UpdatePlotRectangle();
  this->Impl->View.ToFeature(scene, feature);
}

void vtkETFHistogramEditorItem::FeatureToScene(const double feature[2], double scene[2])
{
  this->UpdatePlotRectangle();
  this->Impl->View.ToScene(feature, scene);
}

bool vtkETFHistogramEditorItem::GetHandlePosition(int kind, int sign, double scene[2])
{
  if (this->SelectedFunction < 0 || kind < 0 || kind > 2)
  {
    return false;
  }
  this->UpdatePlotRectangle();
  const HandleKind kinds[3] = { HandleKind::MajorAxis, HandleKind::MinorAxis, HandleKind::Rotation };
  const EllipseFrame frame = EllipseFrame::FromSet(this->Impl->Set, this->SelectedFunction);
  for (const Handle& h : frame.Handles())
  {
    if (h.Kind == kinds[kind] && (h.Sign == sign || kind == 2))
    {
      this->Impl->View.ToScene(h.Feature, scene);
      return true;
    }
  }
  return false;
}

//------------------------------------------------------------------------------
// Operations
void vtkETFHistogramEditorItem::SubdivideSelectedFunction()
{
  if (this->SelectedFunction >= 0)
  {
    this->Impl->Set->Subdivide(this->SelectedFunction);
  }
}

void vtkETFHistogramEditorItem::RemoveSelectedFunction()
{
  if (this->SelectedFunction >= 0)
  {
    const int index = this->SelectedFunction;
    this->SetSelectedFunction(-1);
    this->Impl->Set->RemoveFunction(index);
  }
}

void vtkETFHistogramEditorItem::ToggleSelectedVisibility()
{
  if (this->SelectedFunction >= 0)
  {
    vtkEllipsoidalGaussianTransferFunction* set = this->Impl->Set;
    set->SetVisibility(this->SelectedFunction, !set->GetVisibility(this->SelectedFunction));
  }
}

void vtkETFHistogramEditorItem::ToggleSelectedLock()
{
  if (this->SelectedFunction >= 0)
  {
    vtkEllipsoidalGaussianTransferFunction* set = this->Impl->Set;
    set->SetLocked(this->SelectedFunction, !set->GetLocked(this->SelectedFunction));
  }
}

void vtkETFHistogramEditorItem::GetPaletteColor(int index, double rgb[3])
{
  const int n = GetNumberOfPaletteColors();
  const int i = ((index % n) + n) % n;
  std::copy(Palette[i], Palette[i] + 3, rgb);
}

void vtkETFHistogramEditorItem::CycleSelectedColor()
{
  if (this->SelectedFunction < 0)
  {
    return;
  }
  // The palette entry after the current colour (the first one when the
  // current colour is not from the palette, e.g. an automatic colour).
  double color[3];
  this->Impl->Set->GetColor(this->SelectedFunction, color);
  int next = 0;
  for (int i = 0; i < GetNumberOfPaletteColors(); ++i)
  {
    if (color[0] == Palette[i][0] && color[1] == Palette[i][1] && color[2] == Palette[i][2])
    {
      next = i + 1;
    }
  }
  GetPaletteColor(next, color);
  this->Impl->Set->SetColor(this->SelectedFunction, color[0], color[1], color[2]);
}

void vtkETFHistogramEditorItem::ChangeSelectedOpacity(int steps)
{
  if (this->SelectedFunction < 0 || steps == 0)
  {
    return;
  }
  const double opacity = this->Impl->Set->GetPeakOpacity(this->SelectedFunction);
  const double base = (opacity <= 0.0 && steps > 0) ? 0.01 / OpacityStep : opacity;
  const double value = std::min(1.0, base * std::pow(OpacityStep, steps));
  this->Impl->Set->SetPeakOpacity(this->SelectedFunction, value);
}

int vtkETFHistogramEditorItem::AddFunctionAt(double x, double y)
{
  Internals& d = *this->Impl;
  if (!d.Set)
  {
    vtkErrorMacro("AddFunctionAt needs a transfer function (SetTransferFunction)");
    return -1;
  }
  this->UpdatePlotRectangle();
  const double center[2] = { x, y };
  const double rx = (d.View.Range[1] - d.View.Range[0]) / 20.0;
  const double ry = (d.View.Range[3] - d.View.Range[2]) / 20.0;
  double color[3];
  GetPaletteColor(d.Set->GetNumberOfFunctions(), color);
  const int index = d.Set->AddFunctionFromRadii(
    center, std::max(rx, ry), std::min(rx, ry), rx >= ry ? 0.0 : 90.0, 0.2, color);
  this->SetSelectedFunction(index);
  return index;
}

void vtkETFHistogramEditorItem::AssignAutomaticColors()
{
  if (this->Impl->Set)
  {
    this->Impl->Set->AssignAutomaticColors();
  }
}

bool vtkETFHistogramEditorItem::Undo()
{
  return this->Impl->Set && this->Impl->Mouse.GetMode() == DragMode::None && this->Impl->Set->Undo();
}

bool vtkETFHistogramEditorItem::Redo()
{
  return this->Impl->Set && this->Impl->Mouse.GetMode() == DragMode::None && this->Impl->Set->Redo();
}

bool vtkETFHistogramEditorItem::Save()
{
  if (!this->Impl->Set || !this->FileName || !*this->FileName)
  {
    vtkErrorMacro("Save needs a transfer function and a FileName");
    return false;
  }
  vtkNew<vtkETFJSONWriter> writer;
  writer->SetFileName(this->FileName);
  return writer->WriteSet(this->Impl->Set);
}

bool vtkETFHistogramEditorItem::Load()
{
  if (!this->Impl->Set || !this->FileName || !*this->FileName)
  {
    vtkErrorMacro("Load needs a transfer function and a FileName");
    return false;
  }
  vtkNew<vtkETFJSONReader> reader;
  reader->SetFileName(this->FileName);
  return reader->ReadInto(this->Impl->Set);
}

bool vtkETFHistogramEditorItem::InsertComponentByEM()
{
  return this->FitWithFilter(1, "Insert by EM");
}

bool vtkETFHistogramEditorItem::RefitUnlockedFunctions()
{
  return this->FitWithFilter(0, "Refit unlocked");
}

bool vtkETFHistogramEditorItem::FitWithFilter(int insert, const char* label)
{
  std::string error;
  const bool ok = etf_editor::FitWithFilter(this->Impl->Filter, this->Impl->Set, insert, label, error);
  if (!ok)
  {
    vtkErrorMacro(<< error);
  }
  else if (insert > 0)
  {
    this->SetSelectedFunction(this->Impl->Set->GetNumberOfFunctions() - 1);
  }
  return ok;
}

//------------------------------------------------------------------------------
double vtkETFHistogramEditorItem::GetVoxelFraction(int index)
{
  return this->Impl->Overlays.VoxelFraction(this->Impl->Set, this->Impl->Image->GetHistogram(), index);
}

int vtkETFHistogramEditorItem::GetNumberOfVoxelFractionComputations()
{
  return this->Impl->Overlays.GetNumberOfVoxelFractionComputations();
}

std::string vtkETFHistogramEditorItem::GetReadoutText()
{
  Internals& d = *this->Impl;
  return d.Overlays.ReadoutText(d.Set, d.Image->GetHistogram(), this->SelectedFunction, d.Mouse.GetMode());
}

//------------------------------------------------------------------------------
bool vtkETFHistogramEditorItem::Paint(vtkContext2D* painter)
{
  Internals& d = *this->Impl;
  this->UpdatePlotRectangle();
  const etf_editor::ViewMapping& view = d.View;
  const double* plot = view.Plot;
  const double sceneSize[2] = { plot[0] + plot[2] + this->Margins[2], plot[1] + plot[3] + this->Margins[3] };
  etf_editor::DrawBackground(painter, view, sceneSize, d.Image->GetBackgroundColor());
  int clip[4] = { static_cast<int>(plot[0]), static_cast<int>(plot[1]), static_cast<int>(plot[2]),
    static_cast<int>(plot[3]) };
  painter->GetDevice()->SetClipping(clip);
  painter->GetDevice()->EnableClipping(true);
  // The histogram in feature units, under the feature -> scene transform.
  etf_editor::PushFeatureTransform(painter, view);
  d.Image->Paint(painter);
  painter->PopMatrix();
  if (d.Set)
  {
    etf_editor::DrawFunctions(painter, d.Set, view, this->SelectedFunction);
  }
  painter->GetDevice()->EnableClipping(false);

  std::string labels[2] = { "feature 0", "feature 1" };
  if (d.Set)
  {
    labels[0] = d.Set->GetFeatureSpace()->GetAxisLabel(0);
    labels[1] = d.Set->GetFeatureSpace()->GetAxisLabel(1);
  }
  etf_editor::DrawAxes(painter, view, labels[0], labels[1]);

  const bool readout = this->ReadoutVisible && this->SelectedFunction >= 0;
  d.Overlays.Paint(painter, plot, readout ? this->GetReadoutText() : std::string(), this->HelpVisible);
  return true;
}

//------------------------------------------------------------------------------
// Events
bool vtkETFHistogramEditorItem::Hit(const vtkContextMouseEvent&)
{
  // The item fills its scene: every press, wheel and key is ours.
  return this->GetVisible();
}

bool vtkETFHistogramEditorItem::MouseButtonPressEvent(const vtkContextMouseEvent& mouse)
{
  this->UpdatePlotRectangle();
  return this->Impl->Mouse.Press(mouse);
}

bool vtkETFHistogramEditorItem::MouseMoveEvent(const vtkContextMouseEvent& mouse)
{
  return this->Impl->Mouse.Move(mouse);
}

bool vtkETFHistogramEditorItem::MouseButtonReleaseEvent(const vtkContextMouseEvent&)
{
  return this->Impl->Mouse.Release();
}

bool vtkETFHistogramEditorItem::MouseWheelEvent(const vtkContextMouseEvent& mouse, int delta)
{
  const int modifiers = mouse.GetModifiers();
  if ((modifiers & (vtkContextMouseEvent::CONTROL_MODIFIER | vtkContextMouseEvent::SHIFT_MODIFIER)) &&
    this->SelectedFunction >= 0)
  {
    this->ChangeSelectedOpacity(delta > 0 ? 1 : -1);
    return true;
  }
  this->Zoom(std::pow(1.2, delta), mouse.GetPos()[0], mouse.GetPos()[1]);
  return true;
}

bool vtkETFHistogramEditorItem::KeyPressEvent(const vtkContextKeyEvent& key)
{
  vtkRenderWindowInteractor* interactor = key.GetInteractor();
  if (!interactor || !interactor->GetKeySym() ||
    !etf_editor::RunShortcut(this, interactor->GetKeySym(), key.GetKeyCode(),
      interactor->GetControlKey() != 0, interactor->GetShiftKey() != 0))
  {
    return false;
  }
  this->RequestRender();
  return true;
}

void vtkETFHistogramEditorItem::AddFunctionAtMouse()
{
  this->UpdatePlotRectangle();
  const double* plot = this->Impl->View.Plot;
  const double middle[2] = { plot[0] + 0.5 * plot[2], plot[1] + 0.5 * plot[3] };
  const double* mouse = this->Impl->Mouse.GetMouseScene();
  const double* at = mouse[0] < 0.0 ? middle : mouse;
  double feature[2];
  this->Impl->View.ToFeature(at, feature);
  this->AddFunctionAt(feature[0], feature[1]);
}

//------------------------------------------------------------------------------
void vtkETFHistogramEditorItem::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  const double* range = this->Impl->View.Range;
  os << indent << "TransferFunction: " << this->Impl->Set.GetPointer() << "\n";
  os << indent << "Histogram: " << this->GetHistogram() << "\n";
  os << indent << "MixtureFilter: " << this->Impl->Filter.GetPointer() << "\n";
  os << indent << "SelectedFunction: " << this->SelectedFunction << "\n";
  os << indent << "FileName: " << (this->FileName ? this->FileName : "(none)") << "\n";
  os << indent << "ViewRange: " << range[0] << " " << range[1] << " " << range[2] << " " << range[3] << "\n";
  os << indent << "Margins: " << this->Margins[0] << " " << this->Margins[1] << " " << this->Margins[2]
     << " " << this->Margins[3] << "\n";
  os << indent << "HelpVisible: " << this->HelpVisible << "\n";
  os << indent << "ReadoutVisible: " << this->ReadoutVisible << "\n";
}
