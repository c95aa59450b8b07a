// Private helper of the histogram editor (not wrapped, not installed): the
// mouse gestures. A press decides what a drag is (a handle, an ETF, empty
// space with Shift, a pan with the middle or right button), opens the set's
// edit so that the whole drag is one undo step and fires
// StartInteractionEvent; each move applies the drag (DragEdit) and fires
// InteractionEvent; the release closes the edit and fires
// EndInteractionEvent. It works through the item's public operations
// (selection, AddFunctionAt, events) and the item's view mapping.
#ifndef vtkETFEditorMouse_h
#define vtkETFEditorMouse_h

#include "vtkETFEditorDrag.h"

class vtkContextMouseEvent;
class vtkETFHistogramEditorItem;

namespace etf_editor
{
class MouseGestures
{
public:
  MouseGestures(vtkETFHistogramEditorItem* item, ViewMapping& view)
    : Item(item)
    , View(view)
  {
  }
  /// A button press (the view's plot rectangle up to date); true when taken.
  bool Press(const vtkContextMouseEvent& mouse);
  /// A move: the drag's edit or pan; false when no drag is under way.
  bool Move(const vtkContextMouseEvent& mouse);
  /// The release: ends the drag; false when none was under way.
  bool Release();
  /// Ends the drag under way (closing its edit), e.g. before the set goes.
  void EndDrag();
  DragMode GetMode() const { return this->Drag.GetMode(); }
  /// The last mouse position over the item in scene pixels (x < 0 before any).
  const double* GetMouseScene() const { return this->MouseScene; }

private:
  void RequestRender();

  vtkETFHistogramEditorItem* Item;
  ViewMapping& View;
  DragEdit Drag;
  bool EditOpen = false;
  double LastScene[2] = { 0.0, 0.0 };
  double MouseScene[2] = { -1.0, -1.0 };
};
} // namespace etf_editor

#endif
