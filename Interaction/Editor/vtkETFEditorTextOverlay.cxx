#include "vtkETFEditorTextOverlay.h"

#include "vtkBrush.h"
#include "vtkContext2D.h"
#include "vtkObjectFactory.h"
#include "vtkPen.h"
#include "vtkTextProperty.h"

#include <algorithm>
#include <sstream>
#include <vector>

vtkStandardNewMacro(vtkETFEditorTextOverlay);

vtkETFEditorTextOverlay::vtkETFEditorTextOverlay() = default;
vtkETFEditorTextOverlay::~vtkETFEditorTextOverlay() = default;

void vtkETFEditorTextOverlay::SetText(const char* text)
{
  const std::string value = text ? text : "";
  if (value != this->Text)
  {
    this->Text = value;
    this->Modified();
  }
}

bool vtkETFEditorTextOverlay::Paint(vtkContext2D* painter)
{
  if (!this->GetVisible() || this->Text.empty())
  {
    return true;
  }
  std::vector<std::string> lines;
  std::istringstream stream(this->Text);
  for (std::string line; std::getline(stream, line);)
  {
    lines.push_back(line.empty() ? " " : line);
  }
  vtkTextProperty* text = painter->GetTextProp();
  text->SetFontFamilyToCourier();
  text->SetFontSize(this->FontSize);
  text->SetColor(0.95, 0.95, 0.95);
  text->SetBold(false);
  text->SetItalic(false);
  text->SetJustificationToLeft();
  text->SetVerticalJustificationToBottom();
  float width = 0.0f, lineHeight = 0.0f;
  for (const std::string& line : lines)
  {
    float bounds[4];
    painter->ComputeStringBounds(line.c_str(), bounds);
    width = std::max(width, bounds[2]);
    lineHeight = std::max(lineHeight, bounds[3]);
  }
  lineHeight += 3.0f;
  const float margin = 8.0f;
  this->BoxSize[0] = width + 2.0f * margin;
  this->BoxSize[1] = lineHeight * lines.size() + 2.0f * margin;
  float left = this->Position[0], top = this->Position[1];
  if (this->Anchor == TOP_RIGHT)
  {
    left -= this->BoxSize[0];
  }
  else if (this->Anchor == CENTER)
  {
    left -= 0.5f * this->BoxSize[0];
    top += 0.5f * this->BoxSize[1];
  }
  painter->GetBrush()->SetColorF(0.0, 0.0, 0.0, 0.72);
  painter->GetPen()->SetColorF(0.8, 0.8, 0.8, 0.9);
  painter->GetPen()->SetWidth(1.0f);
  painter->DrawRect(left, top - this->BoxSize[1], this->BoxSize[0], this->BoxSize[1]);
  for (std::size_t i = 0; i < lines.size(); ++i)
  {
    painter->DrawString(left + margin, top - margin - lineHeight * (i + 1) + 3.0f, lines[i].c_str());
  }
  return true;
}

void vtkETFEditorTextOverlay::PrintSelf(ostream& os, vtkIndent indent)
{
  this->Superclass::PrintSelf(os, indent);
  os << indent << "Text: " << this->Text << "\n";
  os << indent << "Position: " << this->Position[0] << " " << this->Position[1] << "\n";
  os << indent << "Anchor: " << this->Anchor << "\n";
  os << indent << "FontSize: " << this->FontSize << "\n";
}
