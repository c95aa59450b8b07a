#include "etfContactSheet.h"

#include "vtkImageData.h"
#include "vtkNew.h"
#include "vtkStdString.h"
#include "vtkTextProperty.h"
#include "vtkTextRenderer.h"

#include <algorithm>
#include <cmath>

namespace
{
constexpr int Padding = 8;
constexpr int FontSize = 11;
constexpr int LineHeight = 15;

void Blit(vtkImageData* source, vtkImageData* target, int x0, int y0, double gain)
{
  int s[3], t[3];
  source->GetDimensions(s);
  target->GetDimensions(t);
  const int sc = source->GetNumberOfScalarComponents();
  auto* src = static_cast<unsigned char*>(source->GetScalarPointer());
  auto* dst = static_cast<unsigned char*>(target->GetScalarPointer());
  for (int j = 0; j < s[1] && y0 + j < t[1]; ++j)
  {
    for (int i = 0; i < s[0] && x0 + i < t[0]; ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        const double v = gain * src[sc * (i + j * s[0]) + c];
        dst[3 * ((x0 + i) + (y0 + j) * t[0]) + c] = static_cast<unsigned char>(std::min(255.0, v));
      }
    }
  }
}

void FillRect(vtkImageData* target, int x0, int y0, int w, int h, const double color[3])
{
  int t[3];
  target->GetDimensions(t);
  auto* dst = static_cast<unsigned char*>(target->GetScalarPointer());
  for (int j = std::max(0, y0); j < std::min(t[1], y0 + h); ++j)
  {
    for (int i = std::max(0, x0); i < std::min(t[0], x0 + w); ++i)
    {
      for (int c = 0; c < 3; ++c)
      {
        dst[3 * (i + j * t[0]) + c] =
          static_cast<unsigned char>(std::lround(255.0 * std::clamp(color[c], 0.0, 1.0)));
      }
    }
  }
}
} // namespace

void DrawText(vtkImageData* rgb, int x, int y, const std::string& text, const double color[3],
  int fontSize)
{
  vtkTextRenderer* renderer = vtkTextRenderer::GetInstance();
  if (!renderer || text.empty())
  {
    return;
  }
  vtkNew<vtkTextProperty> property;
  property->SetFontSize(fontSize);
  property->SetFontFamilyToCourier();
  property->SetColor(color[0], color[1], color[2]);
  vtkNew<vtkImageData> glyphs;
  int size[2] = { 0, 0 };
  if (!renderer->RenderString(property, vtkStdString(text), glyphs, size, 72))
  {
    return;
  }
  int g[3], t[3];
  glyphs->GetDimensions(g);
  rgb->GetDimensions(t);
  auto* src = static_cast<unsigned char*>(glyphs->GetScalarPointer());
  auto* dst = static_cast<unsigned char*>(rgb->GetScalarPointer());
  const int gc = glyphs->GetNumberOfScalarComponents();
  for (int j = 0; j < std::min(size[1], g[1]); ++j)
  {
    for (int i = 0; i < std::min(size[0], g[0]); ++i)
    {
      const int px = x + i, py = y + j;
      if (px < 0 || py < 0 || px >= t[0] || py >= t[1])
      {
        continue;
      }
      const unsigned char* s = src + gc * (i + j * g[0]);
      const double alpha = gc == 4 ? s[3] / 255.0 : 1.0;
      unsigned char* d = dst + 3 * (px + py * t[0]);
      for (int c = 0; c < 3; ++c)
      {
        d[c] = static_cast<unsigned char>(std::lround((1.0 - alpha) * d[c] + alpha * s[c]));
      }
    }
  }
}

vtkSmartPointer<vtkImageData> ComposeContactSheet(vtkImageData* plot, vtkImageData* render,
  const std::vector<ContactSheetEntry>& entries)
{
  int p[3], r[3];
  plot->GetDimensions(p);
  render->GetDimensions(r);
  int thumb[3] = { 128, 128, 1 };
  if (!entries.empty() && entries[0].Thumbnail)
  {
    entries[0].Thumbnail->GetDimensions(thumb);
  }
  std::size_t lines = 0;
  for (const ContactSheetEntry& e : entries)
  {
    lines = std::max(lines, e.Lines.size());
  }
  const int width = p[0] + r[0];
  const int cellWidth = std::max(thumb[0], 150) + Padding;
  const int cellHeight = thumb[1] + static_cast<int>(lines) * LineHeight + 2 * Padding;
  const int columns = std::max(1, width / cellWidth);
  const int rows = (static_cast<int>(entries.size()) + columns - 1) / columns;
  const int height = std::max(p[1], r[1]) + rows * cellHeight + Padding;

  auto sheet = vtkSmartPointer<vtkImageData>::New();
  sheet->SetDimensions(width, height, 1);
  sheet->AllocateScalars(VTK_UNSIGNED_CHAR, 3);
  auto* pixels = static_cast<unsigned char*>(sheet->GetScalarPointer());
  std::fill(pixels, pixels + 3 * width * height, 24);
  const int top = height - std::max(p[1], r[1]);
  Blit(plot, sheet, 0, top, 1.0);
  Blit(render, sheet, p[0], top, 1.0);

  const double grey[3] = { 0.85, 0.85, 0.85 };
  for (std::size_t n = 0; n < entries.size(); ++n)
  {
    const ContactSheetEntry& e = entries[n];
    const int col = static_cast<int>(n) % columns, row = static_cast<int>(n) / columns;
    const int x = col * cellWidth + Padding / 2;
    const int cellTop = top - row * cellHeight - Padding;
    if (e.Thumbnail)
    {
      Blit(e.Thumbnail, sheet, x, cellTop - thumb[1], e.Hidden ? 0.45 : 1.0);
    }
    // A swatch of the ETF's colour in the thumbnail's corner.
    FillRect(sheet, x + 2, cellTop - 12, 10, 10, e.Color);
    for (std::size_t l = 0; l < e.Lines.size(); ++l)
    {
      const int y = cellTop - thumb[1] - static_cast<int>(l + 1) * LineHeight;
      DrawText(sheet, x, y, e.Lines[l], l == 0 ? e.Color : grey, FontSize);
    }
  }
  return sheet;
}
