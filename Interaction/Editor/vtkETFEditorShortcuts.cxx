#include "vtkETFEditorShortcuts.h"

#include "vtkETFHistogramEditorItem.h"

#include <algorithm>
#include <functional>
#include <vector>

namespace etf_editor
{
const char* HelpText()
{
  return "Mouse\n"
         "  drag inside an ellipse     translate\n"
         "  drag a square handle       scale that axis (Shift: both)\n"
         "  drag the yellow disc       rotate\n"
         "  Shift + drag on empty      add an ETF (drag sets its size)\n"
         "  middle / right drag        pan\n"
         "  wheel                      zoom\n"
         "  Ctrl or Shift + wheel      peak opacity\n"
         "Keys (selected ETF)\n"
         "  d  subdivide along major axis   Del / x  delete\n"
         "  v  hide / show                  l  lock / unlock\n"
         "  c  next palette colour          + / -  peak opacity\n"
         "Keys (set)\n"
         "  a  add at the cursor            C  automatic colours\n"
         "  i  insert one by EM             g  refit unlocked\n"
         "  Ctrl+Z  undo     Ctrl+Shift+Z / Ctrl+Y  redo\n"
         "  Ctrl+S  save     Ctrl+O  load (FileName)\n"
         "  Tab / n  next ETF   Esc  none   Home / 0  reset view\n"
         "  t  readout on/off   h / ?  this help";
}

bool RunShortcut(vtkETFHistogramEditorItem* item, const std::string& keysym, char code, bool ctrl,
  bool shift)
{
  using Self = vtkETFHistogramEditorItem;
  // keysyms (X11 names, as VTK's interactors report them) -> operation.
  struct Shortcut
  {
    bool Control;
    std::vector<std::string> Keys;
    std::function<void(Self*)> Action;
  };
  static const std::vector<Shortcut> shortcuts = {
    { true, { "z", "Z" }, nullptr }, // undo, with Shift redo: decided below
    { true, { "y", "Y" }, [](Self* s) { s->Redo(); } },
    { true, { "s", "S" }, [](Self* s) { s->Save(); } },
    { true, { "o", "O" }, [](Self* s) { s->Load(); } },
    { false, { "h", "question" }, [](Self* s) { s->SetHelpVisible(!s->GetHelpVisible()); } },
    { false, { "t" }, [](Self* s) { s->SetReadoutVisible(!s->GetReadoutVisible()); } },
    { false, { "d" }, [](Self* s) { s->SubdivideSelectedFunction(); } },
    { false, { "Delete", "BackSpace", "x" }, [](Self* s) { s->RemoveSelectedFunction(); } },
    { false, { "a" }, [](Self* s) { s->AddFunctionAtMouse(); } },
    { false, { "v" }, [](Self* s) { s->ToggleSelectedVisibility(); } },
    { false, { "l" }, [](Self* s) { s->ToggleSelectedLock(); } },
    { false, { "C" }, [](Self* s) { s->AssignAutomaticColors(); } },
    { false, { "c" }, [](Self* s) { s->CycleSelectedColor(); } },
    { false, { "plus", "equal", "KP_Add" }, [](Self* s) { s->ChangeSelectedOpacity(1); } },
    { false, { "minus", "KP_Subtract" }, [](Self* s) { s->ChangeSelectedOpacity(-1); } },
    { false, { "i" }, [](Self* s) { s->InsertComponentByEM(); } },
    { false, { "g" }, [](Self* s) { s->RefitUnlockedFunctions(); } },
    { false, { "Tab", "n" }, [](Self* s) { s->SelectNextFunction(); } },
    { false, { "Escape" }, [](Self* s) { s->SetSelectedFunction(-1); } },
    { false, { "Home", "0" }, [](Self* s) { s->ResetView(); } },
  };
  // Shift + c is "C" on a real keyboard, but a synthesized event may say
  // "c"; some interactors give only the character for ?, + and -.
  const std::string name = (keysym == "c" && shift) ? "C"
    : code == '?'                                ? "question"
    : code == '+'                                ? "plus"
    : code == '-'                                ? "minus"
                                                 : keysym;
  for (const Shortcut& shortcut : shortcuts)
  {
    if (shortcut.Control == ctrl &&
      std::find(shortcut.Keys.begin(), shortcut.Keys.end(), name) != shortcut.Keys.end())
    {
      if (!shortcut.Action)
      {
        shift ? item->Redo() : item->Undo();
      }
      else
      {
        shortcut.Action(item);
      }
      return true;
    }
  }
  return false;
}
} // namespace etf_editor
