// The main job's contact sheet (<prefix>-components.png): the histogram with
// numbered ellipses and the full render on top, then one labelled thumbnail
// per ETF (its number, colour, mean, radii, weight, the fraction of voxels it
// owns, hidden or not): the paper's Fig. 1(a), as a picture a user can read.
#ifndef etfContactSheet_h
#define etfContactSheet_h

#include "vtkSmartPointer.h"

#include <string>
#include <vector>

class vtkImageData;

struct ContactSheetEntry
{
  vtkImageData* Thumbnail = nullptr; // RGB
  double Color[3] = { 1.0, 1.0, 1.0 };
  std::vector<std::string> Lines;   // label text, one entry per line
  bool Hidden = false;              // drawn dimmed
};

/// Lays out plot | render (both RGB, same height) over a grid of entries.
vtkSmartPointer<vtkImageData> ComposeContactSheet(vtkImageData* plot, vtkImageData* render,
  const std::vector<ContactSheetEntry>& entries);

/// Writes text into an RGB image, lower-left corner at (x, y) pixels (y up).
void DrawText(vtkImageData* rgb, int x, int y, const std::string& text, const double color[3],
  int fontSize);

#endif
