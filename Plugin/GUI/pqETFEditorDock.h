#ifndef pqETFEditorDock_h
#define pqETFEditorDock_h

#include <QDockWidget>

#include <memory>

/**
 * The ETF editor dock panel: vtkETFHistogramEditorItem in a vtkContextView,
 * showing the histogram of the "Gaussian Mixture Histogram" filter that is
 * (or whose input is) the active source, and editing the ETFSet property of
 * that input's representation in the active view.
 *
 * Data path (builtin session only): the histogram is the filter's
 * client-side object's output 0 (in a builtin session that object is the
 * pipeline's own), the set is read from the ETFSet text with
 * vtkETFJSONReader; each edit is written back as JSON (vtkETFJSONWriter) to
 * ETFSet, which re-renders the view. During a drag the property is written
 * at the release (EndInteractionEvent) only.
 *
 * Undo: the editor's own history (Ctrl+Z / Ctrl+Shift+Z / Ctrl+Y with the
 * panel focused; the panel takes these keys before ParaView's Edit menu).
 * Panel edits are kept off ParaView's undo stack (BEGIN_UNDO_EXCLUDE), so the
 * two stacks never hold the same edit; a change of ETFSet from elsewhere
 * (Python, a loaded state, ParaView's undo of a Properties-panel edit) is
 * read into the set as one undoable step of the panel.
 */
class pqETFEditorDock : public QDockWidget
{
  Q_OBJECT
  typedef QDockWidget Superclass;

public:
  pqETFEditorDock(QWidget* parent = nullptr);
  ~pqETFEditorDock() override;

protected:
  bool eventFilter(QObject* watched, QEvent* event) override;

private Q_SLOTS:
  // Finds the filter and representation again from the active objects.
  void updateTarget();
  // Re-reads the histogram after the filter re-executed.
  void updateHistogram();
  // Copies the filter's fitted set (TransferFunctionJSON) into ETFSet.
  void useFittedSet();

private:
  void onSetModified();
  void onInteractionEnd();
  void onPropertyModified();
  void pushToProperty();
  void loadFromProperty(bool asUndoableEdit);

  struct Internals;
  std::unique_ptr<Internals> Internal;

  Q_DISABLE_COPY(pqETFEditorDock)
};

#endif
