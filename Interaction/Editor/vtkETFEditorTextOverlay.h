/**
 * @class   vtkETFEditorTextOverlay
 * @brief   a box of text lines drawn over the histogram editor (the readout of
 *          the selected ETF, the help overlay)
 *
 * Text holds the lines, separated by '\n'. Paint draws a translucent dark box
 * that fits them, anchored with its Anchor corner at Position (scene pixels),
 * and the lines inside it in FontSize-point monospace text.
 */
#ifndef vtkETFEditorTextOverlay_h
#define vtkETFEditorTextOverlay_h

#include "vtkContextItem.h"
#include "vtketfInteractionEditorModule.h" // For export macro

#include <string> // For the text

class VTKETFINTERACTIONEDITOR_EXPORT vtkETFEditorTextOverlay : public vtkContextItem
{
public:
  static vtkETFEditorTextOverlay* New();
  vtkTypeMacro(vtkETFEditorTextOverlay, vtkContextItem);
  void PrintSelf(ostream& os, vtkIndent indent) override;

  enum Anchors
  {
    TOP_LEFT = 0,
    TOP_RIGHT = 1,
    CENTER = 2
  };

  /** The lines to show, separated by '\n' ("" draws nothing). */
  void SetText(const char* text);
  const char* GetText() { return this->Text.c_str(); }

  /** Where the box goes (scene pixels) and which of its corners sits there. */
  vtkSetVector2Macro(Position, float);
  vtkGetVector2Macro(Position, float);
  vtkSetClampMacro(Anchor, int, TOP_LEFT, CENTER);
  vtkGetMacro(Anchor, int);
  /** Font size in points (initially 13). */
  vtkSetClampMacro(FontSize, int, 6, 72);
  vtkGetMacro(FontSize, int);

  /** The size (width, height) of the box the last Paint drew. */
  vtkGetVector2Macro(BoxSize, float);

  bool Paint(vtkContext2D* painter) override;

protected:
  vtkETFEditorTextOverlay();
  ~vtkETFEditorTextOverlay() override;

private:
  vtkETFEditorTextOverlay(const vtkETFEditorTextOverlay&) = delete;
  void operator=(const vtkETFEditorTextOverlay&) = delete;

  std::string Text;
  float Position[2] = { 0.0f, 0.0f };
  float BoxSize[2] = { 0.0f, 0.0f };
  int Anchor = TOP_LEFT;
  int FontSize = 13;
};

#endif
