/**
 * @class   vtkETFHistogramImageItem
 * @brief   draws a 2D feature histogram (vtkGMMHistogramFilter port 0) as a
 *          log-count image in feature coordinates
 *
 * The histogram is the image vtkETFFeatureHistogram / vtkGMMHistogramFilter
 * write on port 0: NumberOfBins[0] x NumberOfBins[1] x 1 points at the bin
 * centres (origin = first bin centre, spacing = bin widths, in feature
 * units) with the voxel counts in the point scalars ("Count"). Paint draws
 * bin (i, j) as the cell [origin + (i - 1/2) w, origin + (i + 1/2) w] in the
 * painter's current coordinates, so the caller pushes the feature-to-scene
 * transform first (vtkETFHistogramEditorItem does).
 *
 * Colour: log(1 + count) / log(1 + max count) through a dark-blue-to-white
 * ramp; empty bins are BackgroundColor. The log is what makes the small
 * materials visible next to air, whose bins hold most voxels.
 *
 * A histogram without scalars, with more than one slice or a non-positive
 * spacing is reported once per change (vtkErrorMacro) and not drawn.
 */
#ifndef vtkETFHistogramImageItem_h
#define vtkETFHistogramImageItem_h

#include "vtkContextItem.h"
#include "vtkSmartPointer.h"                  // For the image members
#include "vtketfInteractionEditorModule.h"    // For export macro

class vtkImageData;

class VTKETFINTERACTIONEDITOR_EXPORT vtkETFHistogramImageItem : public vtkContextItem
{
public:
  static vtkETFHistogramImageItem* New();
  vtkTypeMacro(vtkETFHistogramImageItem, vtkContextItem);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The histogram image (port 0 of vtkGMMHistogramFilter); nullptr draws nothing. */
  void SetHistogram(vtkImageData* histogram);
  vtkImageData* GetHistogram();

  /**
   * The feature-space rectangle the bins cover (x0, x1, y0, y1: outer bin
   * edges); false (and bounds untouched) without a usable histogram.
   */
  bool GetFeatureBounds(double bounds[4]);

  /** The colour of empty bins (initially dark grey-blue). */
  vtkSetVector3Macro(BackgroundColor, double);
  vtkGetVector3Macro(BackgroundColor, double);

  /** The RGBA image Paint draws (rebuilt when the histogram changes); nullptr without one. */
  vtkImageData* GetColorImage();

  /** Draw the histogram in the painter's current (feature-unit) coordinates. */
  bool Paint(vtkContext2D* painter) override;

protected:
  vtkETFHistogramImageItem();
  ~vtkETFHistogramImageItem() override;

private:
  vtkETFHistogramImageItem(const vtkETFHistogramImageItem&) = delete;
  void operator=(const vtkETFHistogramImageItem&) = delete;

  bool UpdateColorImage();

  vtkSmartPointer<vtkImageData> Histogram;
  vtkSmartPointer<vtkImageData> ColorImage;
  vtkMTimeType ColorImageTime = 0;
  bool Usable = false;
  double BackgroundColor[3] = { 0.08, 0.09, 0.12 };
};

#endif
