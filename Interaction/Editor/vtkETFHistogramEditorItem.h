/**
 * @class   vtkETFHistogramEditorItem
 * @brief   the histogram ETF editor: a Context2D item that shows the feature
 *          histogram with every ETF's ellipses and edits the ETF set with the
 *          mouse, the wheel and the keyboard
 *
 * Put it in a vtkContextView's scene (or any vtkContextScene: a chart, a
 * ParaView view). It fills the scene: a plot rectangle inside Margins shows
 * the log-count histogram (SetHistogram: output port 0 of
 * vtkGMMHistogramFilter) with labelled feature axes (labels from the set's
 * vtkETFFeatureSpace), each ETF as its 1- and 2-sigma ellipses in its colour
 * (hidden ones dashed and dimmed, locked ones with a square centre mark), the
 * selected one thicker with its handles: the ends of both 1-sigma axes
 * (squares) and the rotation handle (a disc at the end of the 2-sigma major
 * axis).
 *
 * Mouse (left button):
 * - press inside an ETF's 1-sigma ellipse: select it (the innermost, by
 *   Mahalanobis distance); drag: translate it;
 * - drag an axis handle: scale that axis (Shift: both axes by the same
 *   factor); drag the rotation handle: rotate;
 * - Shift + press on empty space: add an ETF there; dragging sets its
 *   1-sigma extents (axis-aligned) to the drag's offsets;
 * - press on empty space: clear the selection.
 * Middle or right drag pans; the wheel zooms about the cursor; Ctrl or Shift
 * + wheel changes the selected ETF's peak opacity.
 *
 * Keys (all listed on the help overlay, h or ?): Ctrl+Z undo, Ctrl+Shift+Z or
 * Ctrl+Y redo, d subdivide, Delete / BackSpace / x delete, a add at the
 * cursor, v hide/show, l lock/unlock, c next palette colour, C (Shift+c)
 * automatic colours for all, + / - peak opacity, i insert one component by
 * EM, g refit the unlocked ETFs, Ctrl+S save, Ctrl+O load (FileName), Tab /
 * n next ETF, Escape clear the selection, Home / 0 reset the view, t the
 * readout on/off. (q, e and 3 are left alone: vtkInteractorStyle's OnChar
 * exits or toggles stereo on them in a plain vtkContextView.)
 *
 * Every edit is made through the set's own operations (Translate,
 * SetCovariance, Rotate, Subdivide, RemoveFunction, AddFunctionFromRadii,
 * SetVisibility, SetLocked, SetColor, SetPeakOpacity, AssignAutomaticColors,
 * CopyFunctions, Undo, Redo) and is ONE undo step: a drag is bracketed by
 * BeginEdit at the press and EndEdit at the release. Drags (edits and pans)
 * fire vtkCommand::StartInteractionEvent at the press, InteractionEvent per
 * move and EndInteractionEvent at the release, so that a linked 3D view can
 * render coarsely in between. A change of the selection fires
 * vtkCommand::SelectionChangedEvent (call data: the new index, an int*).
 *
 * Insert and refit need SetMixtureFilter: a vtkGMMHistogramFilter whose input
 * is the volume. The editor gives it a copy of the set as input model, runs
 * it in MULTI_ROUND (insert: one more component; refit: as many as the set
 * has, which refits the unlocked ETFs only) and copies the result into the
 * set with CopyFunctions: one undo step, locked ETFs bit-identical (the
 * filter keeps them). The filter's fit settings are restored afterwards. The
 * set must not be the filter's own output (give the editor a DeepCopy).
 *
 * The readout shows the selected ETF's centre, radii, angle, peak opacity,
 * weight and the fraction of the histogram's voxels it owns: the voxels of
 * the bins where weight_j N(bin centre; mu_j, Sigma_j) is largest over all
 * ETFs (what vtkGMMHistogramFilter's VoxelFraction column says right after a
 * fit, but kept up to date with the edits; evaluated at bin centres). While
 * a drag edits the set it shows "on release": the fractions are a pass over
 * the whole histogram, computed once the drag ends rather than per move.
 *
 * Each operation is also a public method, for Python / Qt callers.
 */
#ifndef vtkETFHistogramEditorItem_h
#define vtkETFHistogramEditorItem_h

#include "vtkContextItem.h"
#include "vtkSmartPointer.h"               // For the members
#include "vtkWrappingHints.h"              // For VTK_SIZEHINT
#include "vtketfInteractionEditorModule.h" // For export macro

#include <memory> // For std::unique_ptr
#include <string> // For GetReadoutText

class vtkEllipsoidalGaussianTransferFunction;
class vtkETFHistogramImageItem;
class vtkGMMHistogramFilter;
class vtkImageData;

class VTKETFINTERACTIONEDITOR_EXPORT vtkETFHistogramEditorItem : public vtkContextItem
{
public:
  static vtkETFHistogramEditorItem* New();
  vtkTypeMacro(vtkETFHistogramEditorItem, vtkContextItem);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  ///@{
  /** The ETF set edited (observed: its edits redraw the item). */
  void SetTransferFunction(vtkEllipsoidalGaussianTransferFunction* set);
  vtkEllipsoidalGaussianTransferFunction* GetTransferFunction();
  ///@}

  ///@{
  /** The histogram image (vtkGMMHistogramFilter port 0); it also sets the initial view. */
  void SetHistogram(vtkImageData* histogram);
  vtkImageData* GetHistogram();
  ///@}

  ///@{
  /** The filter used by InsertComponentByEM and RefitUnlockedFunctions. */
  void SetMixtureFilter(vtkGMMHistogramFilter* filter);
  vtkGMMHistogramFilter* GetMixtureFilter();
  ///@}

  ///@{
  /**
   * The selected ETF (-1: none). Out-of-range values select none. A change
   * fires SelectionChangedEvent.
   */
  void SetSelectedFunction(int index);
  int GetSelectedFunction() { return this->SelectedFunction; }
  /** Select the next ETF (wrapping; the first when none is selected). */
  void SelectNextFunction();
  ///@}

  /** True between a drag's StartInteractionEvent and its EndInteractionEvent. */
  bool IsInteracting();

  ///@{
  /** The JSON file of Save and Load (Ctrl+S, Ctrl+O). */
  vtkSetStringMacro(FileName);
  vtkGetStringMacro(FileName);
  ///@}

  ///@{
  /** Scene pixels between the scene border and the plot (left, bottom, right, top). */
  vtkSetVector4Macro(Margins, int);
  vtkGetVector4Macro(Margins, int);
  ///@}

  ///@{
  /** The help overlay (h, ?) and the readout of the selected ETF (t). */
  vtkSetMacro(HelpVisible, bool);
  vtkGetMacro(HelpVisible, bool);
  vtkBooleanMacro(HelpVisible, bool);
  vtkSetMacro(ReadoutVisible, bool);
  vtkGetMacro(ReadoutVisible, bool);
  vtkBooleanMacro(ReadoutVisible, bool);
  ///@}

  /** The shortcut list shown on the help overlay. */
  static const char* GetHelpText();
  /** The readout text of the selected ETF ("" when none is selected). */
  std::string GetReadoutText();

  ///@{
  /**
   * The feature-space window shown (x0, x1, y0, y1). ResetView shows the
   * histogram's bins (or, without a histogram, every ETF's 2-sigma box).
   */
  void SetViewRange(double x0, double x1, double y0, double y1);
  double* GetViewRange() VTK_SIZEHINT(4);
  void ResetView();
  /** Zoom by factor (> 1 zooms in) about the scene point (x, y). */
  void Zoom(double factor, double x, double y);
  /** Shift the view so that the content moves by (dx, dy) scene pixels. */
  void Pan(double dx, double dy);
  ///@}

  ///@{
  /** The plot rectangle (x, y, width, height) in scene pixels. */
  void GetPlotRectangle(double rectangle[4]);
  /** Scene pixels -> feature units and back, with the current view. */
  void SceneToFeature(const double scene[2], double feature[2]);
  void FeatureToScene(const double feature[2], double scene[2]);
  /** Scene position of a handle of the selected ETF: kind 0 major, 1 minor, 2 rotation; sign +-1. */
  bool GetHandlePosition(int kind, int sign, double scene[2]);
  ///@}

  ///@{
  /** Operations on the selected ETF (each one undo step; no-ops without a selection). */
  void SubdivideSelectedFunction();
  void RemoveSelectedFunction();
  void ToggleSelectedVisibility();
  void ToggleSelectedLock();
  /** Next colour of GetPaletteColor for the selected ETF. */
  void CycleSelectedColor();
  /** Multiply the selected peak opacity by 1.25^steps (from 0: 0.01), clamped to [0, 1]. */
  void ChangeSelectedOpacity(int steps);
  ///@}

  ///@{
  /** Operations on the set. */
  /** Add an ETF at a feature point (radii: 1/20 of the view); selects and returns it. */
  int AddFunctionAt(double x, double y);
  /** AddFunctionAt the last mouse position over the item (the plot's centre before any). */
  void AddFunctionAtMouse();
  /** The paper's automatic colours for every ETF. */
  void AssignAutomaticColors();
  /** One more component by greedy EM around the locked ETFs; false without a filter or on failure. */
  bool InsertComponentByEM();
  /** Refit every unlocked ETF (locked kept); false without a filter or on failure. */
  bool RefitUnlockedFunctions();
  bool Undo();
  bool Redo();
  /** Write / read FileName (JSON); false (and a vtkErrorMacro) on failure. */
  bool Save();
  bool Load();
  ///@}

  /** The 8 colours CycleSelectedColor steps through. */
  static void GetPaletteColor(int index, double rgb[3]) VTK_SIZEHINT(rgb, 3);
  static int GetNumberOfPaletteColors() { return 8; }

  /**
   * The fraction of the histogram's voxels ETF index owns (0 without a
   * histogram). Computed (for every ETF at once) when asked for after the set
   * or the histogram changed; during a drag that edits the set the readout
   * shows "on release" instead of asking on every move.
   */
  double GetVoxelFraction(int index);
  /** How many times the voxel fractions were computed (tests, benchmarks). */
  int GetNumberOfVoxelFractionComputations();

  ///@{
  /** Context2D item interface. */
  bool Paint(vtkContext2D* painter) override;
  bool Hit(const vtkContextMouseEvent& mouse) override;
  bool MouseButtonPressEvent(const vtkContextMouseEvent& mouse) override;
  bool MouseMoveEvent(const vtkContextMouseEvent& mouse) override;
  bool MouseButtonReleaseEvent(const vtkContextMouseEvent& mouse) override;
  bool MouseWheelEvent(const vtkContextMouseEvent& mouse, int delta) override;
  bool KeyPressEvent(const vtkContextKeyEvent& key) override;
  ///@}

protected:
  vtkETFHistogramEditorItem();
  ~vtkETFHistogramEditorItem() override;

private:
  vtkETFHistogramEditorItem(const vtkETFHistogramEditorItem&) = delete;
  void operator=(const vtkETFHistogramEditorItem&) = delete;

  void SetModified(vtkObject*, unsigned long, void*);
  void RequestRender();
  void UpdatePlotRectangle();
  bool FitWithFilter(int insert, const char* label);

  struct Internals;
  std::unique_ptr<Internals> Impl;
  int SelectedFunction = -1;
  char* FileName = nullptr;
  int Margins[4] = { 72, 52, 16, 12 };
  bool HelpVisible = false;
  bool ReadoutVisible = true;
};

#endif
