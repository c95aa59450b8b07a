/**
 * @class   vtkETFPreviewStrip
 * @brief   a Context2D item: a row of thumbnails, each ETF of a set rendered
 *          alone with the main camera (the paper's per-component previews)
 *
 * The thumbnails are rendered by a vtkETFComponentPreviews into a render
 * window of their own (SetPreviewWindow: an off-screen window of the same
 * kind as the main one) and drawn as images in the rectangle given by
 * SetRectangle (scene coordinates), left to right in ETF index order, each
 * with its ETF's colour as a bar and its index; the selected ETF is framed,
 * hidden ETFs are dimmed (their thumbnail still shows what showing them
 * would add). UpdatePreviews() renders only the thumbnails that are out of
 * date (after one edit, the edited ETF's; after a camera change, all): call
 * it outside of any render of the main window (vtkETFExplorer does, before
 * each frame that is not part of a drag). Paint() only draws.
 *
 * A left click on a thumbnail selects its ETF: SetSelectedFunction, which
 * fires vtkCommand::SelectionChangedEvent with the index (int*) as call data,
 * the convention of vtkETFHistogramEditorItem (-1: none selected).
 */
#ifndef vtkETFPreviewStrip_h
#define vtkETFPreviewStrip_h

#include "vtkContextItem.h"
#include "vtkSmartPointer.h"                 // For vtkSmartPointer
#include "vtkWrappingHints.h"                // For VTK_SIZEHINT
#include "vtketfInteractionExplorerModule.h" // For export macro

#include <vector> // For std::vector

class vtkCamera;
class vtkETFComponentPreviews;
class vtkEllipsoidalGaussianTransferFunction;
class vtkImageData;
class vtkRenderWindow;
class vtkVolumeProperty;

class VTKETFINTERACTIONEXPLORER_EXPORT vtkETFPreviewStrip : public vtkContextItem
{
public:
  static vtkETFPreviewStrip* New();
  vtkTypeMacro(vtkETFPreviewStrip, vtkContextItem);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The ETF set shown; its ModifiedEvent makes the strip's scene repaint. */
  void SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* functions);
  vtkEllipsoidalGaussianTransferFunction* GetTransferFunction();
  /** The volume rendered in the thumbnails. */
  void SetInputData(vtkImageData* volume);
  /** The main view's camera (copied at every UpdatePreviews). */
  void SetCamera(vtkCamera* camera);
  /** The main view's volume property (opacity unit distance, interpolation). */
  void SetVolumeProperty(vtkVolumeProperty* property);
  /** The window the thumbnails are rendered in (resized to one thumbnail). */
  void SetPreviewWindow(vtkRenderWindow* window);
  /** Ray sample distance of the thumbnails, world units. */
  void SetSampleDistance(double distance);

  /** Where the strip is drawn: x, y, width, height in scene coordinates. */
  vtkSetVector4Macro(Rectangle, float);
  /** Where the strip is drawn: x, y, width, height in scene coordinates. */
  vtkGetVector4Macro(Rectangle, float);
  /**
   * Thumbnail size in pixels; 0 (the initial value) makes them square and as
   * tall as the rectangle less the label band.
   */
  vtkSetMacro(ThumbnailSize, int);
  vtkGetMacro(ThumbnailSize, int);
  /** The thumbnail size UpdatePreviews uses (ThumbnailSize or the automatic one). */
  int GetEffectiveThumbnailSize();

  /**
   * Render the out-of-date thumbnails; returns how many were rendered (-1 and
   * an error when the input, set or preview window is missing).
   */
  int UpdatePreviews();
  /** The previews object (its counters say how many thumbnails were rendered). */
  vtkETFComponentPreviews* GetPreviews();

  /** Selected ETF (-1: none); a change fires SelectionChangedEvent. */
  void SetSelectedFunction(int index);
  vtkGetMacro(SelectedFunction, int);
  /**
   * The ETF whose thumbnail covers the scene point (x, y), or -1. Thumbnail j
   * occupies [x0 + j (s + gap), x0 + j (s + gap) + s] horizontally.
   */
  int FindThumbnail(float x, float y);
  /** Lower-left corner of thumbnail index in scene coordinates. */
  void GetThumbnailOrigin(int index, float origin[2]);

  bool Paint(vtkContext2D* painter) override;
  bool Hit(const vtkContextMouseEvent& mouse) override;
  bool MouseButtonPressEvent(const vtkContextMouseEvent& mouse) override;

protected:
  vtkETFPreviewStrip();
  ~vtkETFPreviewStrip() override;

  float Rectangle[4] = { 0.0f, 0.0f, 640.0f, 160.0f };
  int ThumbnailSize = 0;
  int SelectedFunction = -1;

private:
  vtkETFPreviewStrip(const vtkETFPreviewStrip&) = delete;
  void operator=(const vtkETFPreviewStrip&) = delete;

  void FunctionsModified();

  vtkSmartPointer<vtkEllipsoidalGaussianTransferFunction> Functions;
  vtkSmartPointer<vtkETFComponentPreviews> Previews;
  unsigned long FunctionsObserver = 0;
};

#endif
