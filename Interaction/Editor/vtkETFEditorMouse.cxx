#include "vtkETFEditorMouse.h"

#include "vtkETFHistogramEditorItem.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"

#include "vtkCommand.h"
#include "vtkContextMouseEvent.h"
#include "vtkContextScene.h"

#include <algorithm>

namespace etf_editor
{
namespace
{
constexpr double HandleTolerancePixels = 7.0;
}

void MouseGestures::RequestRender()
{
  if (vtkContextScene* scene = this->Item->GetScene())
  {
    scene->SetDirty(true);
  }
}

bool MouseGestures::Press(const vtkContextMouseEvent& mouse)
{
  if (this->Drag.GetMode() != DragMode::None)
  {
    return true;
  }
  vtkEllipsoidalGaussianTransferFunction* set = this->Item->GetTransferFunction();
  const double scene[2] = { mouse.GetPos()[0], mouse.GetPos()[1] };
  std::copy(scene, scene + 2, this->LastScene);
  std::copy(scene, scene + 2, this->MouseScene);
  double press[2];
  this->View.ToFeature(scene, press);
  const bool shift = (mouse.GetModifiers() & vtkContextMouseEvent::SHIFT_MODIFIER) != 0;

  if (mouse.GetButton() == vtkContextMouseEvent::MIDDLE_BUTTON ||
    mouse.GetButton() == vtkContextMouseEvent::RIGHT_BUTTON)
  {
    this->Drag.Begin(DragMode::Pan, press, EllipseFrame(), Handle(), false);
    this->Item->InvokeEvent(vtkCommand::StartInteractionEvent);
    return true;
  }
  if (mouse.GetButton() != vtkContextMouseEvent::LEFT_BUTTON || !set)
  {
    return false;
  }
  EllipseFrame start;
  Handle grabbed;
  int picked = -1;
  const DragMode mode = ChooseLeftDrag(set, this->Item->GetSelectedFunction(), this->View, scene,
    shift, HandleTolerancePixels, picked, start, grabbed);
  if (mode == DragMode::None)
  {
    this->Item->SetSelectedFunction(-1);
    return true;
  }
  if (mode == DragMode::Translate)
  {
    this->Item->SetSelectedFunction(picked);
  }
  const char* labels[] = { "", "Translate", "Scale", "Rotate", "Add", "Pan" };
  set->BeginEdit(labels[static_cast<int>(mode)]);
  this->EditOpen = true;
  if (mode == DragMode::Add)
  {
    this->Item->AddFunctionAt(press[0], press[1]);
  }
  this->Drag.Begin(mode, press, start, grabbed, shift);
  this->Item->InvokeEvent(vtkCommand::StartInteractionEvent);
  return true;
}

bool MouseGestures::Move(const vtkContextMouseEvent& mouse)
{
  const double scene[2] = { mouse.GetPos()[0], mouse.GetPos()[1] };
  std::copy(scene, scene + 2, this->MouseScene);
  const DragMode mode = this->Drag.GetMode();
  if (mode == DragMode::None)
  {
    return false;
  }
  vtkEllipsoidalGaussianTransferFunction* set = this->Item->GetTransferFunction();
  const int selected = this->Item->GetSelectedFunction();
  if (mode == DragMode::Pan)
  {
    this->View.PanByPixels(scene[0] - this->LastScene[0], scene[1] - this->LastScene[1]);
    this->Item->Modified();
    this->RequestRender();
  }
  else if (set && selected >= 0 && selected < set->GetNumberOfFunctions())
  {
    double feature[2];
    this->View.ToFeature(scene, feature);
    // An added ETF is at least two pixels wide on each axis.
    const double minimumSigma[2] = { 2.0 * this->View.UnitsPerPixel(0),
      2.0 * this->View.UnitsPerPixel(1) };
    this->Drag.Move(set, selected, feature, minimumSigma);
  }
  std::copy(scene, scene + 2, this->LastScene);
  this->Item->InvokeEvent(vtkCommand::InteractionEvent);
  return true;
}

bool MouseGestures::Release()
{
  if (this->Drag.GetMode() == DragMode::None)
  {
    return false;
  }
  this->EndDrag();
  return true;
}

void MouseGestures::EndDrag()
{
  this->Drag.End();
  if (this->EditOpen)
  {
    this->EditOpen = false;
    this->Item->GetTransferFunction()->EndEdit();
  }
  this->Item->InvokeEvent(vtkCommand::EndInteractionEvent);
  this->RequestRender();
}
} // namespace etf_editor
