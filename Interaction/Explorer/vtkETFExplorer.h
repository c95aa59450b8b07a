/**
 * @class   vtkETFExplorer
 * @brief   the explorer window: the 3D view, the histogram editor and the
 *          preview strip in viewports of one render window, linked
 *
 * Given a volume, its ETF set and the vtkGMMHistogramFilter that fitted it
 * (its histogram, port 0, is what the editor draws), SetRenderWindow lays
 * out three renderers in the window:
 *   top left    the volume rendered by a vtkEllipsoidalGaussianVolumeMapper
 *   top right   a vtkETFHistogramEditorItem (Context2D, in a vtkContextActor)
 *   bottom      a vtkETFPreviewStrip (Context2D): one thumbnail per ETF
 * and links them:
 * - every edit of the set (from the editor or from code) reaches the mapper as
 *   uniforms: the next frame shows it, with no shader rebuild or upload;
 * - while the editor (or the 3D camera) drags, a vtkETFInteractiveSampling
 *   renders the volume coarser; full quality on the frame after the drag;
 * - before each frame that is not part of a drag, the strip re-renders the
 *   thumbnails that are out of date (one after an edit of one ETF, all after a
 *   camera change), in an off-screen window of the main window's kind;
 * - selecting an ETF in the editor selects its thumbnail and back.
 * SetupInteractor gives an interactor the vtkETFExplorerInteractorStyle that
 * sends events over each viewport where they belong.
 */
#ifndef vtkETFExplorer_h
#define vtkETFExplorer_h

#include "vtkObject.h"
#include "vtkSmartPointer.h"                 // For vtkSmartPointer
#include "vtketfInteractionExplorerModule.h" // For export macro

class vtkContextActor;
class vtkETFExplorerInteractorStyle;
class vtkETFHistogramEditorItem;
class vtkETFInteractiveSampling;
class vtkETFPreviewStrip;
class vtkEllipsoidalGaussianTransferFunction;
class vtkEllipsoidalGaussianVolumeMapper;
class vtkGMMHistogramFilter;
class vtkImageData;
class vtkRenderWindow;
class vtkRenderWindowInteractor;
class vtkRenderer;
class vtkVolume;
class vtkVolumeProperty;

class VTKETFINTERACTIONEXPLORER_EXPORT vtkETFExplorer : public vtkObject
{
public:
  static vtkETFExplorer* New();
  vtkTypeMacro(vtkETFExplorer, vtkObject);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  /** The volume explored (point scalars, as the mapper reads them). */
  void SetInputData(vtkImageData* volume);
  /** The ETF set edited and rendered. */
  void SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* functions);
  /** The fit whose histogram the editor draws (and uses for insert / refit). */
  void SetMixtureFilter(vtkGMMHistogramFilter* filter);
  /**
   * The window the explorer occupies (its renderers are added to it); the
   * preview window is made here as an off-screen window of the same class.
   */
  void SetRenderWindow(vtkRenderWindow* window);
  vtkRenderWindow* GetRenderWindow();
  /** Give interactor the explorer's interactor style (and the window). */
  void SetupInteractor(vtkRenderWindowInteractor* interactor);

  /**
   * Height of the preview strip in pixels (at most half the window). Initial
   * value 150. The viewports follow it, and the window's size, at the next
   * frame.
   */
  vtkSetMacro(StripHeight, int);
  vtkGetMacro(StripHeight, int);
  /** Ray sample distance of the still frames, world units. Initial value 0.5. */
  void SetSampleDistance(double distance);
  double GetSampleDistance();

  /** Refresh the out-of-date thumbnails, then render the window. */
  void Render();
  /** Point the 3D camera at the volume (azimuth 30, elevation 20, zoom 1.3). */
  void ResetCamera();

  vtkRenderer* GetVolumeRenderer();
  /** The renderers of the editor's and the strip's viewports. */
  vtkRenderer* GetEditorRenderer();
  vtkRenderer* GetStripRenderer();
  vtkEllipsoidalGaussianVolumeMapper* GetMapper();
  vtkVolume* GetVolume();
  vtkVolumeProperty* GetVolumeProperty();
  vtkETFHistogramEditorItem* GetEditor();
  vtkETFPreviewStrip* GetPreviewStrip();
  vtkETFInteractiveSampling* GetInteractiveSampling();
  vtkETFExplorerInteractorStyle* GetInteractorStyle();
  vtkRenderWindow* GetPreviewWindow();
  /** Frames the main window rendered since SetRenderWindow. */
  vtkGetMacro(NumberOfFrames, int);
  /** Frames rendered while an interaction (drag) was under way. */
  vtkGetMacro(NumberOfInteractiveFrames, int);
  /**
   * How many times the viewports were laid out: once per SetRenderWindow and
   * per change of the window's size or StripHeight, not once per frame.
   */
  vtkGetMacro(NumberOfLayouts, int);

protected:
  vtkETFExplorer();
  ~vtkETFExplorer() override;

  int StripHeight = 150;
  int NumberOfFrames = 0;
  int NumberOfInteractiveFrames = 0;
  int NumberOfLayouts = 0;

private:
  vtkETFExplorer(const vtkETFExplorer&) = delete;
  void operator=(const vtkETFExplorer&) = delete;

  void UpdateLayout();
  void Layout(const int size[2]);
  void WindowStarted();
  void EditorSelectionChanged(vtkObject*, unsigned long, void* callData);
  void StripSelectionChanged(vtkObject*, unsigned long, void* callData);

  struct Internals;
  Internals* Impl;
};

#endif
