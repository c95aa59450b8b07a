// Private helper of the histogram editor (not wrapped, not installed): the
// keyboard. One table maps each key (X11 keysym names, as VTK's interactors
// report them, with Ctrl) to the item's public operation it runs; the help
// overlay's text lists the same keys.
#ifndef vtkETFEditorShortcuts_h
#define vtkETFEditorShortcuts_h

#include <string>

class vtkETFHistogramEditorItem;

namespace etf_editor
{
/// The shortcut list shown on the help overlay (and the mouse operations).
const char* HelpText();

/// Runs the operation of the key on item; false when the key is no shortcut.
/// keysym is the interactor's key name, code its character (some
/// interactors give only the character for ?, + and -).
bool RunShortcut(vtkETFHistogramEditorItem* item, const std::string& keysym, char code, bool ctrl,
  bool shift);
} // namespace etf_editor

#endif
