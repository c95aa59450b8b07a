#include "vtkETFPreviewStrip.h"

#include "vtkBrush.h"
#include "vtkCommand.h"
#include "vtkContext2D.h"
#include "vtkContextMouseEvent.h"
#include "vtkContextScene.h"
#include "vtkETFComponentPreviews.h"
#include "vtkEllipsoidalGaussianTransferFunction.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkStdString.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <string>

vtkStandardNewMacro(vtkETFPreviewStrip);

namespace
{
// Layout, in scene pixels: the label band under the thumbnails, the gap
// between thumbnails.
constexpr float LabelBand = 18.0f;
constexpr float Gap = 6.0f;
}

vtkETFPreviewStrip::vtkETFPreviewStrip()
  : Previews(vtkSmartPointer<vtkETFComponentPreviews>::New())
{
}

vtkETFPreviewStrip::~vtkETFPreviewStrip()
{
  this->SetTransferFunction(nullptr);
}

void vtkETFPreviewStrip::SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* functions)
{
  if (this->Functions == functions)
  {
    return;
  }
  if (this->Functions && this->FunctionsObserver)
  {
    this->Functions->RemoveObserver(this->FunctionsObserver);
    this->FunctionsObserver = 0;
  }
  this->Functions = functions;
  if (functions)
  {
    this->FunctionsObserver = functions->AddObserver(
      vtkCommand::ModifiedEvent, this, &vtkETFPreviewStrip::FunctionsModified);
  }
  this->Previews->SetTransferFunction(functions);
  this->Modified();
}

vtkEllipsoidalGaussianTransferFunction* vtkETFPreviewStrip::GetTransferFunction()
{
  return this->Functions;
}

void vtkETFPreviewStrip::FunctionsModified()
{
  // Dimming and labels follow the set at once; thumbnails at the next UpdatePreviews.
  if (this->Functions && this->SelectedFunction >= this->Functions->GetNumberOfFunctions())
  {
    this->SetSelectedFunction(-1);
  }
  if (vtkContextScene* scene = this->GetScene())
  {
    scene->SetDirty(true);
  }
}

void vtkETFPreviewStrip::SetInputData(vtkImageData* volume)
{
  this->Previews->SetInputData(volume);
  this->Modified();
}

void vtkETFPreviewStrip::SetCamera(vtkCamera* camera)
{
  this->Previews->SetCamera(camera);
  this->Modified();
}

void vtkETFPreviewStrip::SetVolumeProperty(vtkVolumeProperty* property)
{
  this->Previews->SetVolumeProperty(property);
  this->Modified();
}

void vtkETFPreviewStrip::SetPreviewWindow(vtkRenderWindow* window)
{
  this->Previews->SetRenderWindow(window);
  this->Modified();
}

void vtkETFPreviewStrip::SetSampleDistance(double distance)
{
  this->Previews->SetSampleDistance(distance);
  this->Modified();
}

vtkETFComponentPreviews* vtkETFPreviewStrip::GetPreviews()
{
  return this->Previews;
}

int vtkETFPreviewStrip::GetEffectiveThumbnailSize()
{
  if (this->ThumbnailSize > 0)
  {
    return this->ThumbnailSize;
  }
  return std::max(16, static_cast<int>(this->Rectangle[3] - LabelBand - 4.0f));
}

int vtkETFPreviewStrip::UpdatePreviews()
{
  const int size = this->GetEffectiveThumbnailSize();
  this->Previews->SetSize(size, size);
  const int rendered = this->Previews->Update();
  if (rendered > 0)
  {
    if (vtkContextScene* scene = this->GetScene())
    {
      scene->SetDirty(true);
    }
  }
  return rendered;
}

void vtkETFPreviewStrip::SetSelectedFunction(int index)
{
  const int count = this->Functions ? this->Functions->GetNumberOfFunctions() : 0;
  if (index < -1 || index >= count)
  {
    index = -1;
  }
  if (index == this->SelectedFunction)
  {
    return;
  }
  this->SelectedFunction = index;
  this->Modified();
  if (vtkContextScene* scene = this->GetScene())
  {
    scene->SetDirty(true);
  }
  this->InvokeEvent(vtkCommand::SelectionChangedEvent, &index);
}

void vtkETFPreviewStrip::GetThumbnailOrigin(int index, float origin[2])
{
  const float size = static_cast<float>(this->GetEffectiveThumbnailSize());
  origin[0] = this->Rectangle[0] + Gap + index * (size + Gap);
  origin[1] = this->Rectangle[1] + LabelBand;
}

int vtkETFPreviewStrip::FindThumbnail(float x, float y)
{
  const int count = this->Functions ? this->Functions->GetNumberOfFunctions() : 0;
  const float size = static_cast<float>(this->GetEffectiveThumbnailSize());
  for (int j = 0; j < count; ++j)
  {
    float o[2];
    this->GetThumbnailOrigin(j, o);
    // The label band under a thumbnail belongs to it too.
    if (x >= o[0] && x <= o[0] + size && y >= o[1] - LabelBand && y <= o[1] + size)
    {
      return j;
    }
  }
  return -1;
}

bool vtkETFPreviewStrip::Hit(const vtkContextMouseEvent& mouse)
{
  const vtkVector2f p = mouse.GetScenePos();
  return this->GetVisible() && p.GetX() >= this->Rectangle[0] &&
    p.GetX() <= this->Rectangle[0] + this->Rectangle[2] && p.GetY() >= this->Rectangle[1] &&
    p.GetY() <= this->Rectangle[1] + this->Rectangle[3];
}

bool vtkETFPreviewStrip::MouseButtonPressEvent(const vtkContextMouseEvent& mouse)
{
  if (mouse.GetButton() != vtkContextMouseEvent::LEFT_BUTTON)
  {
    return false;
  }
  const vtkVector2f p = mouse.GetScenePos();
  const int index = this->FindThumbnail(p.GetX(), p.GetY());
  if (index >= 0)
  {
    this->SetSelectedFunction(index);
  }
  return true;
}

bool vtkETFPreviewStrip::Paint(vtkContext2D* painter)
{
  // Background of the strip.
  painter->GetPen()->SetLineType(vtkPen::NO_PEN);
  painter->GetBrush()->SetColorF(0.12, 0.12, 0.14, 1.0);
  painter->DrawRect(this->Rectangle[0], this->Rectangle[1], this->Rectangle[2], this->Rectangle[3]);
  if (!this->Functions)
  {
    return true;
  }
  const int count = std::min(this->Functions->GetNumberOfFunctions(),
    this->Previews->GetNumberOfPreviews());
  const float size = static_cast<float>(this->GetEffectiveThumbnailSize());
  vtkTextProperty* text = painter->GetTextProp();
  text->SetFontSize(12);
  text->SetJustificationToLeft();
  text->SetVerticalJustificationToBottom();
  for (int j = 0; j < count; ++j)
  {
    float o[2];
    this->GetThumbnailOrigin(j, o);
    if (o[0] + size > this->Rectangle[0] + this->Rectangle[2])
    {
      break; // no room for more (the strip is as wide as its rectangle)
    }
    if (vtkImageData* image = this->Previews->GetPreview(j))
    {
      painter->DrawImage(o[0], o[1], image);
    }
    const bool hidden = !this->Functions->GetVisibility(j);
    if (hidden)
    {
      // Dimmed: two thirds black over the thumbnail.
      painter->GetPen()->SetLineType(vtkPen::NO_PEN);
      painter->GetBrush()->SetColorF(0.0, 0.0, 0.0, 0.67);
      painter->DrawRect(o[0], o[1], size, size);
    }
    double color[3];
    this->Functions->GetColor(j, color);
    painter->GetPen()->SetLineType(vtkPen::NO_PEN);
    painter->GetBrush()->SetColorF(color[0], color[1], color[2], hidden ? 0.35 : 1.0);
    painter->DrawRect(o[0], o[1] - 5.0f, size, 4.0f);
    text->SetColor(hidden ? 0.5 : 0.9, hidden ? 0.5 : 0.9, hidden ? 0.5 : 0.9);
    painter->DrawString(o[0] + 2.0f, this->Rectangle[1] + 1.0f,
      vtkStdString("#" + std::to_string(j) + (hidden ? " hidden" : "")));
    if (j == this->SelectedFunction)
    {
      painter->GetBrush()->SetColorF(0.0, 0.0, 0.0, 0.0);
      painter->GetPen()->SetLineType(vtkPen::SOLID_LINE);
      painter->GetPen()->SetColorF(1.0, 1.0, 1.0);
      painter->GetPen()->SetWidth(3.0f);
      painter->DrawRect(o[0] - 2.0f, o[1] - 6.0f, size + 4.0f, size + 8.0f);
      painter->GetPen()->SetWidth(1.0f);
    }
  }
  return true;
}

void vtkETFPreviewStrip::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Rectangle: " << this->Rectangle[0] << ", " << this->Rectangle[1] << ", "
     << this->Rectangle[2] << ", " << this->Rectangle[3] << "\n";
  os << indent << "ThumbnailSize: " << this->ThumbnailSize << "\n";
  os << indent << "SelectedFunction: " << this->SelectedFunction << "\n";
  os << indent << "TransferFunction: " << this->Functions.Get() << "\n";
}
